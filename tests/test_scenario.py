"""Scenario files: the shared YAML reader's rules (duplicate keys, size bound,
typed values), the typed section records, and the harness configuration
they turn into. The harness runs themselves are in test_harness.py."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from generator.describe.reader import MAX_FILE_BYTES
from generator.errors import DescriptionError
from generator.simulate.config import harness_config
from generator.simulate.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
ROBOT = ROOT / "robots" / "enp3dof.yaml"
THESIS = ROOT / "scenarios" / "thesis"
FREE = ("trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [0.4, 0.2, 1], duration: 1, delta: 0.1}\n"
        "duration: 1\n")


def write(tmp_path: Path, body: str, name: str = "s") -> Path:
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"name: {name}\nrobot: {ROBOT}\n" + body)
    return path


@pytest.mark.parametrize(("body", "key", "fragment"), [
    (FREE + "controller: {kind: pid}\nduration: 2\n", "duration", "duplicate key (line 6)"),
    (FREE + "controller: {kind: pid, kp: [1, 2, 3], kp: [4, 5, 6]}\n", "kp", "duplicate key"),
    (FREE + "controller: {kind: pid}\ndrive: 3\n", "drive", "expected a mapping"),
    (FREE + "controller: {kind: pid, predictive: 'yes'}\n", "controller.predictive", "true or false"),
    (FREE + "controller: {kind: pid}\nlog_every: 2.5\n", "log_every", "whole number"),
    (FREE + "controller: {kind: pid}\nsolver: {step: abc}\n", "solver.step", "unknown name"),
    (FREE + "controller: {kind: pid}\nperturbations: {kind: torque}\n", "perturbations", "expected a list"),
    (FREE + "controller: {kind: pid}\nperturbations: [{kind: torque, joint: true, value: 1}]\n",
     "perturbations[0].joint", "joint number"),
    (FREE.replace("delta: 0.1}", "delta: 0.1, branch: 7}") + "controller: {kind: pid}\n",
     "trajectory.start", "branch 7 does not exist"),
    ("trajectory: {kind: free, start: [0.2, 0.4], goal: [0.4, 0.2, 1], duration: 1, delta: 0.1}\n"
     "duration: 1\ncontroller: {kind: pid}\n", "trajectory.start", "list of 3 entries"),
])
def test_bad_scenarios_name_file_and_key(tmp_path, body, key, fragment):
    path = write(tmp_path, body)
    with pytest.raises(DescriptionError) as info:
        load_scenario(path)
    assert info.value.key == key
    assert str(path) in str(info.value) and fragment in str(info.value)


def test_oversized_files_are_refused_before_parsing(tmp_path):
    path = write(tmp_path, FREE + "controller: {kind: pid}\nnotes: '" + "x" * MAX_FILE_BYTES + "'\n")
    with pytest.raises(DescriptionError, match="larger than"):
        load_scenario(path)
    robot = tmp_path / "huge.yaml"
    robot.write_text(ROBOT.read_text() + "#" * MAX_FILE_BYTES)
    cli = subprocess.run([sys.executable, "-m", "generator", "describe", str(robot)],
                         capture_output=True, text=True, cwd=ROOT)
    assert cli.returncode == 2 and "larger than" in cli.stderr and "Traceback" not in cli.stderr


def test_constant_expressions_are_numbers_in_scenarios(tmp_path):
    path = write(tmp_path, FREE + "controller: {kind: pd, sample_time: 1e-3}\n"
                 "initial: {q: [pi/4, -pi/8, 0.1]}\n")
    scenario = load_scenario(path)
    assert scenario.initial.q == pytest.approx((0.7853981633974483, -0.39269908169872414, 0.1), abs=0)
    assert scenario.controller.sample_time == 1e-3


def test_sections_become_typed_records_and_the_harness_config():
    scenario = load_scenario(THESIS / "cascade_voltage_pulse.yaml")
    assert scenario.drive.mode == "voltage" and scenario.drive.pwm.frequency == 10000.0
    assert scenario.controller.cascade.ki_i == 1000.0 and scenario.controller.derivative_form == "difference"
    (event,) = scenario.joint_events
    assert (event.kind, event.start, event.end, event.joint, event.value) == ("voltage", 1.5, 2.5, -1, 3.0)
    config = harness_config(scenario)
    keys = [line.split()[0] for line in config]
    assert len(keys) == len(set(keys))  # one line per setting
    assert "drive 2" in config and "pwm 10000.0 18.0" in config and "voltage_event 1.5 2.5 -1 3.0" in config
    assert f"kp {' '.join(repr(k) for k in scenario.controller.kp)}" in config
    # numbers survive the text round trip exactly
    q0 = next(line for line in config if line.startswith("q0 ")).split()[1:]
    assert tuple(float(v) for v in q0) == scenario.initial.q


def test_every_thesis_scenario_loads_and_configures():
    for path in sorted(THESIS.glob("*.yaml")):
        scenario = load_scenario(path)
        config = harness_config(scenario)
        assert config[0] == f"dt {scenario.step!r}"
        assert f"controller {scenario.controller.kind}" in config
