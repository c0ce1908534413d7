"""Identification end to end on the harness (issue 13): the thesis arm's
excitation and validation scenarios run on their "true" plant (inertial
parameters off by up to 20 %, friction the robot file lacks, an encoder and
a noisy current sensor), then ``identify`` on the measured columns only.

The truth side is the scenarios' own statement: their plant parameters and
friction, mapped to base parameters. The noise level after the pipeline's
filter is computed here with SciPy from the filter's own impulse response."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy import signal

from generator import cli
from generator.derive.dynamics.regressor import derive_regressor
from generator.derive.model import derive_model
from generator.derive.numeric import lambdify_matrix
from generator.identify.base import Symbols, base_parameters
from generator.simulate.runner import run_scenario
from generator.simulate.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios" / "identification"
ROBOT = ROOT / "robots" / "enp3dof.yaml"
pytestmark = pytest.mark.xdist_group("identify_rig")


@pytest.fixture(scope="module")
def identified(tmp_path_factory):
    folder = tmp_path_factory.mktemp("rig")
    logs = {}
    for name in ("excitation", "validation"):
        scenario = load_scenario(SCENARIOS / f"enp3dof_{name}.yaml")
        result = run_scenario(scenario, folder / name, plots=False)
        assert result.returncode == 0, result.message
        logs[name] = (scenario, result.log)
    out = folder / "identified"
    assert cli.main(["identify", str(ROBOT), "--log", str(logs["excitation"][1]), "--validation",
                     str(logs["validation"][1]), "--out", str(out)]) == 0
    return logs, out, json.loads((out / "identified.json").read_text())


def base_values(scenario, names, p, friction=None):
    """Base parameters of the robot with parameters ``p``: its standard
    parameters through the regressor's values and the base grouping, with a
    plant's ``friction`` added to the viscous and Coulomb columns (the
    viscous one holds the rotor's Gr^2 Bm too)."""
    model = derive_model(scenario.robot)
    reg = derive_regressor(scenario.robot, model.kin, friction="all")
    y_of = lambdify_matrix([model.q, model.dq, model.ddq, model.p], reg.matrix)
    pi = np.asarray(lambdify_matrix([model.p], reg.values)(np.asarray(p, float)), float).ravel()
    for j in range(scenario.robot.dof if friction is not None else 0):
        pi[reg.names.index(f"fv{j + 1}")] += friction.viscous[j]
        pi[reg.names.index(f"fc{j + 1}")] += friction.coulomb[j]
    base = base_parameters(reg, y_of, np.array(scenario.controller_parameters),
                           Symbols(model.q, model.dq, model.ddq, model.p), symbolic=False)
    assert list(base.base_names) == list(names)
    return base.values(pi)


def estimate_of(record):
    names = [row["name"] for row in record["base"]]
    estimate = record[record["chosen"]]
    values = np.array([estimate["values"][n] for n in names])
    sigma = np.array([estimate["sigma_percent"][n] for n in names])
    return names, values, sigma


def test_well_excited_base_parameters_are_within_5_percent_of_the_plant(identified):
    logs, _, record = identified
    scenario = logs["excitation"][0]
    names, values, sigma = estimate_of(record)
    truth = base_values(scenario, names, scenario.plant_parameters, scenario.plant_friction)
    well = sigma < 5.0
    assert well.sum() >= 14, sigma  # measured: 15 of 22
    error = np.abs(values[well] - truth[well]) / np.abs(truth[well])
    assert error.max() < 0.05, dict(zip(np.array(names)[well], error))
    # the unmodelled Coulomb friction is found: within 3 % of the plant's
    for j, c in enumerate(scenario.plant_friction.coulomb):
        assert values[names.index(f"fc{j + 1}")] == pytest.approx(c, rel=0.03)


def test_validation_torque_is_predicted_to_the_filtered_noise_level(identified):
    """On the validation run (another trajectory, another noise seed), the
    per joint RMS of filtered measured minus predicted torque is within twice
    the current sensor's noise after the same filter: 5 mA (and the 1 mA
    quantum's uniform error) times Kt Gr, through the zero-phase Butterworth
    whose noise gain is the norm of its impulse response."""
    logs, _, record = identified
    scenario = logs["validation"][0]
    f = record["filter"]
    sos = signal.butter(f["order"], f["cutoff_hz"], fs=f["rate_hz"], output="sos")
    impulse = np.zeros(20001)
    impulse[10000] = 1.0
    gain = math.sqrt(float(np.sum(signal.sosfiltfilt(sos, impulse) ** 2)))
    sensor = scenario.sensor
    amps = math.sqrt(sensor.noise**2 + sensor.quantum**2 / 12.0)
    level = amps * 0.0458 * 65.5 * gain  # Kt Gr of the thesis drive (Table 4.2)
    rms = np.array(record["validation"]["rms"])
    assert np.all(rms < 2.0 * level), (rms, level)
    assert np.all(np.array(record["validation"]["moving_samples"]) > 30)


def test_overlay_reproduces_the_plants_inertial_base_parameters(identified):
    """The robot file's parameters in params.yaml give the well-excited
    inertial base parameters of the plant within 5 % (the physical
    parameters themselves are not all identifiable, only these
    combinations); the friction the file cannot hold is reported as such."""
    logs, out, record = identified
    scenario = logs["excitation"][0]
    names, _, sigma = estimate_of(record)
    overlay = yaml.safe_load((out / "params.yaml").read_text())["parameters"]
    fitted = [overlay[p.name] for p in scenario.robot.parameters]
    truth = base_values(scenario, names, scenario.plant_parameters, scenario.plant_friction)
    got = base_values(scenario, names, fitted)
    inertial = [k for k, n in enumerate(names) if sigma[k] < 5.0 and not n.startswith(("fv", "fc", "ia"))]
    assert len(inertial) >= 8
    error = np.abs(got[inertial] - truth[inertial]) / np.abs(truth[inertial])
    assert error.max() < 0.05, dict(zip(np.array(names)[inertial], error))
    assert {"fc1", "fc2", "fc3"} <= set(record["overlay"]["unrepresented"])


def test_physical_consistency_is_checked_and_a_consistent_estimate_offered(identified):
    """The unconstrained standard parameters of the thesis arm break the
    pseudo-inertia condition on its rod-like links 2 and 3 (their nominal J
    is singular, and noise pushes it across); the log-Cholesky estimate is
    consistent on every link at a torque residual within 1 % of the
    unconstrained one. Each J is rebuilt here from the reported parameters."""
    _, _, record = identified
    physical = record["physical"]
    names = list(physical["consistent"])

    def min_eig(values, link):
        m, mx, my, mz, xx, xy, xz, yy, yz, zz = (values[f"{k}{link}"] for k in
                                                   ("m", "mx", "my", "mz", "xx", "xy", "xz", "yy", "yz", "zz"))
        inertia = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
        sigma = np.trace(inertia) / 2 * np.eye(3) - inertia
        h = np.array([mx, my, mz])
        return float(np.linalg.eigvalsh(np.block([[sigma, h[:, None]], [h[None, :], np.array([[m]])]])).min())

    assert "m1" in names
    for link in (1, 2, 3):
        assert min_eig(physical["consistent"], link) > -1e-12
        assert not physical["consistent_links"][link - 1]["violations"]
        assert min_eig(physical["unconstrained"], link) == pytest.approx(
            physical["unconstrained_links"][link - 1]["min_eigenvalue_J"], abs=1e-9)
    assert any(r["violations"] for r in physical["unconstrained_links"])
    assert 1.0 <= physical["residual_ratio"] < 1.01


def test_the_identified_model_improves_computed_torque_on_the_plant(identified, tmp_path):
    """Closing the loop: computed torque on the same plant along the
    validation trajectory, with the nominal model and with the identified
    one (sim --params): the largest tracking error falls by more than 3
    times (measured: 2.0 mrad to 0.40 mrad; what remains is mostly the
    Coulomb friction, which the robot file has no parameter for)."""
    _, out, _ = identified
    scenario = SCENARIOS / "enp3dof_ctc_check.yaml"
    worst = {}
    for name, extra in (("nominal", []), ("identified", ["--params", str(out / "params.yaml")])):
        assert cli.main(["sim", str(scenario), "--out", str(tmp_path / name), "--no-plots", *extra]) == 0
        summary = json.loads((tmp_path / name / "summary.json").read_text())
        worst[name] = max(j["max_abs_error"] for j in summary["joints"])
    assert worst["identified"] < worst["nominal"] / 3.0, worst
