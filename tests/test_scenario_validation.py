"""Scenario validation of issue 12 section 5: rates against the step, the
bounds of a run (steps, log size), trajectories that cannot be followed, and
the joint position limits watched by the harness."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from generator.errors import DescriptionError
from generator.simulate.config import harness_config
from generator.simulate.runner import EXIT_JOINT_LIMIT, run_scenario
from generator.simulate.scenario import MAX_LOG_BYTES, MAX_STEPS, load_scenario, log_bytes

ROOT = Path(__file__).resolve().parents[1]
ROBOT = ROOT / "robots" / "enp3dof.yaml"
FREE = "trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [0.4, 0.2, 1], duration: 1, delta: 0.1}\n"
LINE = "trajectory: {kind: line, start: [0.2, 0.4, 0.7], goal: [0.4, 0.2, 1], duration: 1, delta: 0.1}\n"
CIRCLE = ("trajectory: {kind: circle, center: [0.25, 0.3, 0.8], axis: [0, 0, 1], start: [0.35, 0.3, 0.8], "
          "sweep: 3.14, duration: 1, delta: 0.1}\n")
PID = "controller: {kind: pid}\n"


def write(tmp_path: Path, body: str, name: str = "s") -> Path:
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"name: {name}\nrobot: {ROBOT}\n" + body)
    return path


def error_of(tmp_path: Path, body: str) -> DescriptionError:
    path = write(tmp_path, body)
    with pytest.raises(DescriptionError) as info:
        load_scenario(path)
    assert str(info.value).startswith(f"{path}: ") and "\n" not in str(info.value)
    return info.value


@pytest.mark.parametrize(("body", "key", "fragment"), [
    # rates: an integer multiple of solver.step within 1e-9
    (FREE + PID + "duration: 1\nsolver: {step: 3.0e-4}\n", "trajectory.sample_time", "not an integer multiple"),
    (FREE + "controller: {kind: pid, sample_time: 1.5e-4}\nduration: 1\n", "controller.sample_time",
     "not an integer multiple"),
    (FREE + "controller: {kind: pid, sample_time: 1.0e-5}\nduration: 1\n", "controller.sample_time",
     "not an integer multiple"),
    (FREE + "controller: {kind: pid, sample_time: 1.0e-3}\ndrive: {mode: voltage, pwm: {frequency: 3000, "
     "voltage: 18}}\nduration: 1\n", "drive.pwm.frequency", "PWM period"),
    (FREE + "controller: {kind: cascade, inner_sample_time: 1.5e-4}\ndrive: {mode: voltage}\nduration: 1\n",
     "controller.inner_sample_time", "not an integer multiple"),
    # the bounds of a run
    (FREE + PID + "duration: 1e300\n", "duration", "limits.max_steps"),
    (FREE + PID + "duration: 1e9\n", "duration", "more than limits.max_steps = 1e+08"),
    (FREE + PID + "duration: 2\nlimits: {max_steps: 1000}\n", "duration", "limits.max_steps = 1000"),
    (FREE + PID + "duration: 1\nsolver: {step: 1e-3}\nlog_every: 5000\n", "log_every", "more than the whole run"),
    (FREE + PID + "duration: 1\nlog_every: 1e30\n", "log_every", "whole number"),
    (FREE + PID + "duration: 1\nlog_every: 0.5\n", "log_every", "whole number"),
    (FREE + PID + "duration: 1\nlog_every: 1\nlimits: {max_log_bytes: 1000000}\n", "log_every",
     "more than limits.max_log_bytes"),
    (FREE + PID + "duration: 1\nlimits: {max_step: 5}\n", "limits.max_step", "unknown key"),
    (FREE + PID + "duration: 1\nlimits: {stop_at_joint_limits: 1}\n", "limits.stop_at_joint_limits",
     "true or false"),
    # trajectories that cannot be followed
    (FREE.replace("goal: [0.4, 0.2, 1]", "goal: [3, 0, 1]") + PID + "duration: 1\n", "trajectory.goal",
     "not reachable"),
    (LINE.replace("goal: [0.4, 0.2, 1]", "goal: [3, 0, 1]") + PID + "duration: 1\n", "trajectory.goal",
     "leaves the workspace"),
    (CIRCLE.replace("axis: [0, 0, 1]", "axis: [0, 0, 0]") + PID + "duration: 1\n", "trajectory.axis",
     "zero vector"),
    (CIRCLE.replace("center: [0.25, 0.3, 0.8]", "center: [0.35, 0.3, 0.5]") + PID + "duration: 1\n",
     "trajectory.start", "on the circle's axis"),
    (CIRCLE.replace("center: [0.25, 0.3, 0.8]", "center: [1.0, 0.3, 0.8]") + PID + "duration: 1\n",
     "trajectory.sweep", "leaves the workspace"),
    (FREE.replace("delta: 0.1}", "delta: 0.1, branch: 1e300}") + PID + "duration: 1\n", "trajectory.branch",
     "whole number"),
])
def test_bad_scenarios_fail_at_load(tmp_path, body, key, fragment):
    error = error_of(tmp_path, body)
    assert error.key == key, error
    assert fragment in error.message, error


def test_via_points_outside_the_joint_limits(tmp_path):
    body = ("trajectory: {kind: via, times: [0, 1], points: [[0.9, -0.8, 1.4], [0.9, -0.8, 4.0]]}\n"
            + PID + "duration: 1\n")
    error = error_of(tmp_path, body)
    assert error.key == "trajectory.points[1]" and "outside its position limits" in error.message


def test_exact_rates_and_the_defaults_pass(tmp_path):
    scenario = load_scenario(write(tmp_path, CIRCLE + "controller: {kind: pid, sample_time: 3.0e-3}\n"
                                   "duration: 1\nsolver: {step: 1.0e-4}\n"))
    assert scenario.limits.max_steps == MAX_STEPS == 10**8
    assert scenario.limits.max_log_bytes == MAX_LOG_BYTES == 1 << 30
    assert not scenario.limits.stop_at_joint_limits
    lines = harness_config(scenario)
    assert f"max_steps {MAX_STEPS}" in lines and "stop_at_limits 0" in lines
    assert any(line.startswith("q_lower -3.14159") for line in lines)


def test_log_size_bound_covers_a_real_log(tmp_path):
    """The bound is an upper bound of a real log, and not far above it."""
    scenario = load_scenario(write(tmp_path, FREE + PID + "duration: 0.2\nlog_every: 1\n"))
    result = run_scenario(scenario, tmp_path / "run", plots=False)
    real = result.log.stat().st_size
    assert real <= scenario.expected_log_bytes <= 2 * real
    assert log_bytes(3, 2000, 1) == scenario.expected_log_bytes


def test_a_large_log_is_announced(tmp_path):
    """sim prints the expected log size on stderr before it runs."""
    path = write(tmp_path, FREE + PID + "duration: 40\nsolver: {step: 1.0e-5}\nlog_every: 10\n"
                 "limits: {max_steps: 5000000}\n")
    # only the first line matters: the run is cut short once it is read
    process = subprocess.Popen([sys.executable, "-m", "generator", "sim", str(path), "--out", str(tmp_path / "o"),
                                "--no-plots"], stderr=subprocess.PIPE, text=True, cwd=ROOT)
    try:
        first = process.stderr.readline()
    finally:
        process.kill()
        process.wait()
    assert first.startswith("s: expected log size up to ") and first.rstrip().endswith(" MB")


def stop_scenario(tmp_path: Path, stop: bool) -> Path:
    # the unactuated arm with joint 3 spinning at 15 rad/s passes its limit pi at about 0.15 s
    path = tmp_path / f"stop{int(stop)}.yaml"
    path.write_text(f"name: stop{int(stop)}\nrobot: {ROBOT}\n"
                    "trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [0.2, 0.4, 0.7], duration: 1, "
                    "delta: 0.1}\ncontroller: {kind: none}\nduration: 0.5\n"
                    "initial: {q: [0.3, -0.4, 0.9], dq: [0, 0, 15]}\n"
                    f"limits: {{stop_at_joint_limits: {str(stop).lower()}}}\n")
    return path


def test_joint_limits_are_reported(tmp_path):
    result = run_scenario(load_scenario(stop_scenario(tmp_path, False)), tmp_path / "report", plots=False)
    assert result.returncode == 0 and result.summary["completed"]
    hit = result.summary["joint_limit"]
    assert hit["joint"] == 3 and hit["value"] > math.pi and 0.1 < hit["t"] < 0.3
    saved = json.loads((tmp_path / "report" / "summary.json").read_text())
    assert saved["joint_limit"] == hit


def test_joint_limits_can_stop_the_run(tmp_path):
    path = stop_scenario(tmp_path, True)
    cli = subprocess.run([sys.executable, "-m", "generator", "sim", str(path), "--out", str(tmp_path / "o"),
                          "--no-plots"], capture_output=True, text=True, cwd=ROOT)
    assert cli.returncode == EXIT_JOINT_LIMIT == 6, cli.stderr
    assert "STOPPED: harness: joint 3 left its position limits [-3.14159, 3.14159]" in cli.stdout
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert not summary["completed"] and summary["joint_limit"]["joint"] == 3
    assert summary["simulated_s"] < 0.3


def test_no_limit_is_reported_in_range(tmp_path):
    scenario = load_scenario(write(tmp_path, FREE + PID + "duration: 0.2\n"))
    result = run_scenario(scenario, tmp_path / "run", plots=False)
    assert result.summary["joint_limit"] is None


def test_log_size_bound_covers_the_optional_columns(tmp_path):
    """With the measured columns and an estimate (the RLS rig scenario), the
    bound still covers the real log and stays within twice it."""
    scenario = load_scenario(ROOT / "scenarios" / "adaptive" / "ctc_payload_rls_rig.yaml")
    assert scenario.log_columns.measured and scenario.log_columns.estimates == 1
    result = run_scenario(scenario, tmp_path / "run", plots=False)
    real = result.log.stat().st_size
    assert real <= scenario.expected_log_bytes <= 2 * real
    assert scenario.expected_log_bytes > log_bytes(3, scenario.steps, scenario.solver.log_every)
