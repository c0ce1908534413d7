"""The FMU export (``python -m generator fmu``), checked by FMPy, an FMI tool
this project did not write: the FMU validates, runs like the harness (the
``sim`` path's log.csv) to 1e-9, follows a gain set through FMPy as the
harness follows the same gain in the scenario, and its torque input acts as
the harness' torque event of the same size."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import zipfile
from dataclasses import replace
from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy.validation import validate_fmu

from generator.emit.toolchain import STRICT_FLAGS, c_compiler
from generator.export.fmu import write_fmu
from generator.simulate.runner import read_log, run_scenario
from generator.simulate.scenario import JointEvent, ParameterEvent, load_scenario, payload_parameters

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "thesis" / "pid_long_free.yaml"
STOP = 0.8  #: s of FMU run compared (the scenario runs 3.5 s)
COLUMNS = ("q", "dq", "qd", "u")

pytestmark = pytest.mark.xdist_group("fmu")


@pytest.fixture(scope="module")
def scenario():
    return load_scenario(SCENARIO)


@pytest.fixture(scope="module")
def fmu(scenario, tmp_path_factory) -> Path:
    return write_fmu(scenario, tmp_path_factory.mktemp("fmu") / "pid_long_free.fmu").path


def harness_log(scenario, folder: Path) -> dict[str, np.ndarray]:
    """The log of the ``sim`` path (run_scenario) of a scenario."""
    return read_log(run_scenario(scenario, folder, plots=False).log)


def simulate(fmu: Path, scenario, **options) -> np.ndarray:
    """FMPy's co-simulation to STOP, one communication step per log row."""
    n = scenario.robot.dof
    outputs = [f"{c}{i}" for c in COLUMNS for i in range(1, n + 1)]
    interval = scenario.step * scenario.solver.log_every
    return fmpy.simulate_fmu(str(fmu), stop_time=STOP, output_interval=interval, output=outputs, **options)


def max_difference(result: np.ndarray, log: dict[str, np.ndarray], n: int) -> float:
    rows = len(result)
    assert np.max(np.abs(result["time"] - log["t"][:rows])) < 1e-12
    return max(float(np.max(np.abs(result[f"{c}{i}"] - log[f"{c}{i}"][:rows])))
               for c in COLUMNS for i in range(1, n + 1))


def test_fmpy_validates_the_fmu(fmu):
    assert validate_fmu(str(fmu)) == []
    with zipfile.ZipFile(fmu) as archive:
        names = set(archive.namelist())
    assert {"modelDescription.xml", "resources/harness.cfg", "sources/fmu_fmi2.c", "sources/harness.c",
            "sources/sfun_enp3dof_pid.c", "sources/enp3dof_model.c",
            "binaries/linux64/robogen_pid_long_free.so"} <= names


def test_one_table_for_the_xml_and_the_c(fmu):
    """modelDescription.xml and fmu_variables.h give every value reference the same variable."""
    with zipfile.ZipFile(fmu) as archive:
        xml = ElementTree.fromstring(archive.read("modelDescription.xml"))
        table = archive.read("sources/fmu_variables.h").decode()
    described = {int(v.get("valueReference")): v.get("name") for v in xml.iter("ScalarVariable")}
    cases = {int(vr): name for vr, name in re.findall(r"case (\d+): /\* (\w+) \(", table)}
    assert described == cases
    assert {"dt", "payload", "kp2", "ki2", "kd2", "tau2", "q2", "dq2", "qd2", "u2"} <= set(described.values())


def test_fmu_equals_the_harness_log(fmu, scenario, tmp_path):
    log = harness_log(scenario, tmp_path / "sim")
    result = simulate(fmu, scenario)
    assert len(result) == round(STOP / (scenario.step * scenario.solver.log_every)) + 1
    # the log holds 12 significant digits: the FMU's doubles are within its rounding
    assert max_difference(result, log, scenario.robot.dof) < 1e-9


def test_a_gain_set_through_fmpy_acts_as_in_the_scenario(fmu, scenario, tmp_path):
    kp = np.array(scenario.controller.kp, dtype=float)
    kp[1] *= 1.5
    changed = replace(scenario, controller=replace(scenario.controller, kp=tuple(kp)))
    log = harness_log(changed, tmp_path / "sim")
    result = simulate(fmu, scenario, start_values={"kp2": float(kp[1])})
    assert max_difference(result, log, scenario.robot.dof) < 1e-9
    nominal = simulate(fmu, scenario)
    assert np.max(np.abs(result["q2"] - nominal["q2"])) > 1e-4  # the gain did change the run


def test_the_payload_parameter_acts_as_a_payload_at_t0(fmu, scenario, tmp_path):
    """payload = 0.4 kg through FMPy equals the harness with the scenario's
    payload perturbation of 0.4 kg at t = 0 (the plant's parameters only)."""
    changes = payload_parameters(scenario.robot, 0.4, scenario.plant_parameters)
    loaded = replace(scenario, parameter_events=tuple(ParameterEvent(0.0, k, v) for k, v in sorted(changes.items())))
    log = harness_log(loaded, tmp_path / "sim")
    result = simulate(fmu, scenario, start_values={"payload": 0.4})
    assert max_difference(result, log, scenario.robot.dof) < 1e-9
    assert np.max(np.abs(result["u2"] - simulate(fmu, scenario)["u2"])) > 1e-3  # the payload did change the run


def test_a_torque_input_acts_as_the_harness_torque_event(fmu, scenario, tmp_path):
    """A 5 N m pulse on joint 2 on [0.3 s, 0.6 s) through FMPy's input
    signal (FMPy steps to its breakpoints and applies the value after the
    jump) equals the harness' torque event; a zero input is no input."""
    t_on, t_off, value = 0.3, 0.6, 5.0
    signal = np.array([(0.0, 0.0), (t_on, 0.0), (t_on, value), (t_off, value), (t_off, 0.0), (STOP, 0.0)],
                      dtype=[("time", float), ("tau2", float)])
    pulsed = replace(scenario, joint_events=(JointEvent("torque", t_on, t_off, 1, value),))
    log = harness_log(pulsed, tmp_path / "sim")
    result = simulate(fmu, scenario, input=signal, step_size=scenario.step)
    assert max_difference(result, log, scenario.robot.dof) < 1e-9
    nominal = simulate(fmu, scenario, step_size=scenario.step)
    zero = simulate(fmu, scenario, input=np.array([(0.0, 0.0), (STOP, 0.0)], dtype=signal.dtype),
                    step_size=scenario.step)
    for c in COLUMNS:
        assert np.array_equal(zero[f"{c}2"], nominal[f"{c}2"])
    # a positive torque on joint 2 pushes q2 up until the PID takes it back
    after = (result["time"] > t_on) & (result["time"] < t_on + 0.05)
    assert np.all(result["q2"][after] - nominal["q2"][after] > 0.0)


def test_wrapper_compiles_strict_with_gcc_and_clang(fmu, tmp_path):
    with zipfile.ZipFile(fmu) as archive:
        archive.extractall(tmp_path)
    sources = tmp_path / "sources"
    compilers = [c for c in (c_compiler(), "clang") if c and shutil.which(c)]
    assert compilers
    for compiler in compilers:
        result = subprocess.run([compiler, *STRICT_FLAGS, "-fsyntax-only", "-DSL_LITE",
                                 '-DH_BINDING="enp3dof_harness.h"', '-DFMU_VARIABLES="fmu_variables.h"',
                                 f"-I{sources}", str(sources / "fmu_fmi2.c")],
                                capture_output=True, text=True, check=False)
        assert result.returncode == 0, (compiler, result.stderr)


@pytest.mark.parametrize("arguments, message", [
    (["scenarios/thesis/no_such.yaml", "--out", "{tmp}/x.fmu"], "no_such.yaml"),
    ([str(SCENARIO), "--out", "{tmp}"], "is a folder"),
    ([str(SCENARIO), "--out", "{tmp}/x.zip"], "ends in .fmu"),
], ids=["bad-scenario", "out-folder", "out-suffix"])
def test_bad_input_is_one_line_exit_2(arguments, message, tmp_path):
    command = [sys.executable, "-m", "generator", "fmu", *(a.format(tmp=tmp_path) for a in arguments)]
    result = subprocess.run(command, capture_output=True, text=True, cwd=ROOT, check=False)
    assert result.returncode == 2, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and message in result.stderr
    assert not list(tmp_path.glob("*.fmu")) and not list(tmp_path.glob(".*"))


def test_file_names_reach_the_c_only_escaped(tmp_path):
    """A scenario's file name is the only input text in the FMU's C (a comment): it goes through
    generator.emit.ctext's one escaping function, so no quote, trigraph or comment end survives."""
    from generator.export.fmu import fmu_guid, fmu_variables, variable_table
    from generator.simulate.config import harness_config

    text = SCENARIO.read_text().replace("../../robots/enp3dof.yaml", str(ROOT / "robots" / "enp3dof.yaml"))
    odd = tmp_path / 'pid "x" ??= *\\ \u00e9.yaml'
    odd.write_text(text)
    loaded = load_scenario(odd)
    variables = fmu_variables(loaded)
    table = variable_table(loaded, variables, fmu_guid("\n".join(harness_config(loaded)), variables))
    first = table.splitlines()[0]
    assert "pid" in first and '"' not in first and "??" not in first and "\\" not in first
    assert all(ord(c) < 128 for c in table)
