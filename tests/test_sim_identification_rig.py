"""The identification rig in the harness (issue 13): the excitation
trajectory block against the Fourier series evaluated here, the current
sensor's noise and quantisation, the plant-only friction against SciPy
integrating Pinocchio's ABA with the friction law written here, the
``excitation`` command and bad scenario input."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml
from scipy.integrate import solve_ivp

from generator.errors import DescriptionError
from generator.simulate.runner import read_log, run_scenario
from generator.simulate.scenario import load_scenario

from . import pinocchio_oracle as oracle

ROOT = Path(__file__).resolve().parents[1]
ROBOT = ROOT / "robots" / "enp3dof.yaml"
EXCITATION = ROOT / "scenarios" / "identification" / "enp3dof_excitation.yaml"
#: a small series of 2 harmonics (it does not start at rest: the plant starts on it, moving)
PERIOD = 0.8
Q0 = [0.1, 0.9, -0.4]
A = [[0.3, -0.3], [0.2, -0.2], [-0.4, 0.4]]
B = [[0.2, -0.1], [-0.3, 0.15], [0.1, -0.05]]


def series(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The test's own evaluation of q0 + sum a/(wl) sin(wlt) - b/(wl) cos(wlt) and its derivatives."""
    w = 2 * math.pi / PERIOD
    q = np.tile(np.array(Q0, float), (len(t), 1))
    dq = np.zeros_like(q)
    ddq = np.zeros_like(q)
    for j in range(3):
        for l in range(2):
            wl = w * (l + 1)
            s, c = np.sin(wl * t), np.cos(wl * t)
            q[:, j] += A[j][l] / wl * s - B[j][l] / wl * c
            dq[:, j] += A[j][l] * c + B[j][l] * s
            ddq[:, j] += wl * (B[j][l] * c - A[j][l] * s)
    return q, dq, ddq


def scenario_file(tmp_path: Path, name: str, body: str) -> Path:
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"name: {name}\nrobot: {ROBOT}\n" + body)
    return path


TRAJECTORY = f"trajectory: {{kind: excitation, period: {PERIOD}, q0: {Q0}, a: {A}, b: {B}, sample_time: 1.0e-3}}\n"


def run(tmp_path: Path, name: str, body: str) -> dict[str, np.ndarray]:
    scenario = load_scenario(scenario_file(tmp_path, name, body))
    result = run_scenario(scenario, tmp_path / name, plots=False)
    assert result.returncode == 0, result.message
    return read_log(result.log)


def test_excitation_block_is_the_fourier_series(tmp_path):
    """qd, dqd of the C block at every row of 2.5 periods (t modulo T in C)
    equal the series evaluated here; the plant starts on it, at q(0)."""
    log = run(tmp_path, "series", TRAJECTORY + """controller: {kind: pid, omega: 50, sample_time: 1.0e-3}
solver: {method: ode1, step: 1.0e-4}
duration: 2.0
log_every: 10
""")
    q, dq, _ = series(log["t"])
    for j in range(3):
        np.testing.assert_allclose(log[f"qd{j + 1}"], q[:, j], rtol=0, atol=2e-11)
        np.testing.assert_allclose(log[f"dqd{j + 1}"], dq[:, j], rtol=0, atol=2e-11)
        assert log[f"q{j + 1}"][0] == pytest.approx(q[0, j], abs=1e-12)
    assert np.all(log["traj_status"] == 0)
    assert max(np.max(np.abs(log[f"qd{j}"] - log[f"q{j}"])) for j in (1, 2, 3)) < 0.01


def test_excitation_accelerations_reach_the_computed_torque(tmp_path):
    """ddqd (port 2) feeds the computed torque: with a perfect model the arm
    follows the series to the discretisation error only."""
    log = run(tmp_path, "ctc", TRAJECTORY + """controller: {kind: ctc, omega: 50, sample_time: 1.0e-3}
solver: {method: ode4, step: 1.0e-3}
duration: 1.0
log_every: 1
""")
    worst = max(np.max(np.abs(log[f"qd{j}"] - log[f"q{j}"])) for j in (1, 2, 3))
    assert worst < 2e-4, worst


SENSOR = """controller: {kind: pid, omega: 50, sample_time: 1.0e-3}
solver: {method: ode1, step: 1.0e-4}
duration: 4.0
log_every: 10
encoder: {counts: 4096, gear: 65.5}
"""


def test_current_sensor_noise_quantum_and_seed(tmp_path):
    """im - i: zero mean, standard deviation the configured 5 mA, on the
    1 mA grid; qm within half an encoder count of q; the same seed gives the
    same log, another seed another noise."""
    body = TRAJECTORY + SENSOR
    logs = [run(tmp_path, f"sensor{k}", body + f"sensor: {{current_noise: 0.005, current_quantum: 0.001, seed: {seed}}}\n")
            for k, seed in enumerate((3, 3, 4))]
    log = logs[0]
    noise = np.concatenate([log[f"im{j}"] - log[f"i{j}"] for j in (1, 2, 3)])
    assert len(noise) == 3 * 4001
    assert np.std(noise) == pytest.approx(0.005 * math.sqrt(1 + 1 / (12 * 25)), rel=0.03)  # + quantisation
    assert abs(np.mean(noise)) < 3 * 0.005 / math.sqrt(len(noise))
    steps = np.concatenate([log[f"im{j}"] for j in (1, 2, 3)]) / 0.001
    np.testing.assert_allclose(steps, np.round(steps), atol=1e-6)
    quantum = 2 * math.pi / (4096 * 65.5)
    for j in (1, 2, 3):
        assert np.max(np.abs(log[f"qm{j}"] - log[f"q{j}"])) <= quantum / 2 * (1 + 1e-6)
        np.testing.assert_array_equal(logs[1][f"im{j}"], log[f"im{j}"])
    assert not np.array_equal(logs[2]["im1"], log["im1"])


def test_no_sensor_no_measured_columns(tmp_path):
    log = run(tmp_path, "plain", TRAJECTORY + SENSOR)
    assert "im1" not in log and "qm1" not in log


def test_plant_friction_against_pinocchio_and_scipy(tmp_path):
    """Unactuated arm with the plant-only friction: the harness (ode4) against
    SciPy integrating Pinocchio's ABA with tau = -v dq - c sign(dq) over 0.1 s
    in which no joint velocity changes sign. The friction is an input of the
    plant, held over each step like every perturbation: first order in the
    step, so halving the step halves the error."""
    viscous, coulomb = [0.04, 0.06, 0.02], [0.12, 0.15, 0.06]
    q0, dq0 = [0.3, -0.4, 0.9], [1.5, 2.0, -3.0]
    model = oracle.build_pinocchio_model(ROBOT)
    data = model.createData()
    rotor = oracle.joint_viscous(ROBOT)

    def rhs(_t, x):
        q, dq = x[:3], x[3:]
        tau = -(rotor + viscous) * dq - np.array(coulomb) * np.sign(dq)
        return np.concatenate([dq, pin.aba(model, data, q, dq, tau)])

    sol = solve_ivp(rhs, (0.0, 0.1), np.concatenate([q0, dq0]), method="DOP853", rtol=1e-12, atol=1e-12)
    assert np.all(np.sign(sol.y[3:, :]) == np.sign(np.array(dq0))[:, None])  # no reversal: sign is smooth here
    errors = []
    for step in (1e-4, 5e-5):
        body = f"""trajectory: {{kind: free, start: [0.2, 0.4, 0.7], goal: [0.2, 0.4, 0.7], duration: 1.0, delta: 0.1,
             sample_time: 1.0e-3}}
controller: {{kind: none, sample_time: 1.0e-3}}
solver: {{method: ode4, step: {step}}}
duration: 0.1
log_every: 1
initial: {{q: {q0}, dq: {dq0}}}
plant_friction: {{viscous: {viscous}, coulomb: {coulomb}}}
"""
        log = run(tmp_path, f"friction{len(errors)}", body)
        final = np.array([log[f"q{j}"][-1] for j in (1, 2, 3)] + [log[f"dq{j}"][-1] for j in (1, 2, 3)])
        errors.append(float(np.max(np.abs(final - sol.y[:, -1]))))
    assert errors[0] < 1e-4 and errors[1] / errors[0] == pytest.approx(0.5, abs=0.05), errors
    without = run(tmp_path, "frictionless", body.replace("plant_friction", "#"))
    assert abs(without["dq1"][-1] - log["dq1"][-1]) > 1e-3  # the friction acts


def test_identification_scenario_loads_starts_at_rest_and_perturbs_the_plant():
    """The committed excitation: a series that starts at rest, a plant whose
    inertial parameters are each within 20 % of the nominal, measured columns."""
    scenario = load_scenario(EXCITATION)
    tr = scenario.trajectory.fourier
    assert tr is not None and tr.harmonics == 5
    orders = np.arange(1, 6)
    assert np.max(np.abs(tr.a.sum(axis=1))) < 1e-10 and np.max(np.abs(tr.b @ orders)) < 1e-10
    assert scenario.initial.dq == pytest.approx((0.0, 0.0, 0.0), abs=1e-10)
    nominal = np.array(scenario.controller_parameters)
    plant = np.array(scenario.plant_parameters)
    names = [p.name for p in scenario.robot.parameters]
    changed = [n for n, a, b in zip(names, nominal, plant) if a != b]
    assert set(changed) == {"m1", "m2", "m3", "lg1", "lg2", "lg3", "h", "I1", "I2", "I3", "Jm", "Bm"}
    ratio = plant / nominal
    assert np.all((ratio > 0.8 - 1e-9) & (ratio < 1.2 + 1e-9))
    assert scenario.sensor is not None and scenario.plant_friction is not None


@pytest.mark.parametrize(("body", "key", "fragment"), [
    ("trajectory: {kind: excitation, period: 1.0, q0: [0, 0, 0], a: [[0.1], [0.1]], b: [[0], [0], [0]]}",
     "trajectory.a", "one list of coefficients per joint"),
    ("trajectory: {kind: excitation, period: 1.0, q0: [0, 0, 0], a: [[0.1], [0.1], [0.1]], b: [[0, 0], [0, 0], [0, 0]]}",
     "trajectory.b", "as many harmonics as a"),
    ("trajectory: {kind: excitation, period: -1.0, q0: [0, 0, 0], a: [[0.1], [0.1], [0.1]], b: [[0], [0], [0]]}",
     "trajectory.period", "positive"),
    ("trajectory: {kind: excitation, period: 1.0, q0: [0, 0, 0], a: [[300.0], [0.1], [0.1]], b: [[0], [0], [0]]}",
     "trajectory.q0", "outside its position limits"),
    ("trajectory: {kind: excitation, period: 1.0, q0: [0, 0, 0], a: [[0.1], [0.1], [0.1]]}",
     "trajectory.b", "missing required key"),
    ("trajectory: {kind: excitation, period: 1.0, q0: [0, 0, 0], a: [[], [], []], b: [[], [], []]}",
     "trajectory.a[0]", "1 to 16 coefficients"),
])
def test_bad_excitation_names_the_key(tmp_path, body, key, fragment):
    path = scenario_file(tmp_path, "bad", body + "\ncontroller: {kind: pid, omega: 50}\nduration: 1.0\n")
    with pytest.raises(DescriptionError) as info:
        load_scenario(path)
    message = str(info.value)
    assert str(path) in message and key in message and fragment in message, message
    assert "\n" not in message


@pytest.mark.parametrize(("extra", "key"), [
    ("sensor: {current_noise: -0.1}", "sensor.current_noise"),
    ("sensor: {current_quantum: 0.001}", "sensor.current_noise"),
    ("plant_friction: {viscous: [0.1, -0.1, 0.0]}", "plant_friction.viscous"),
    ("plant_friction: {coulomb: [0.1, 0.1]}", "plant_friction.coulomb"),
])
def test_bad_rig_settings_name_the_key(tmp_path, extra, key):
    path = scenario_file(tmp_path, "bad", TRAJECTORY + "controller: {kind: pid, omega: 50}\nduration: 1.0\n" + extra)
    with pytest.raises(DescriptionError, match=key.replace(".", r"\.")):
        load_scenario(path)


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "generator", *args], capture_output=True, text=True, cwd=ROOT,
                          timeout=300)


def test_excitation_command_writes_a_scenario_section(tmp_path):
    """A short optimisation: the section it writes is a trajectory the
    scenario reader accepts, starting at rest within the bounds asked for."""
    out = tmp_path / "exc.yaml"
    done = _cli("excitation", str(ROBOT), "--harmonics", "2", "--period", "4", "--velocity", "1.0,0.8,1.2",
                "--acceleration", "3", "--samples", "30", "--iterations", "3", "--out", str(out))
    assert done.returncode == 0, done.stderr
    section = yaml.safe_load(out.read_text())["trajectory"]
    assert section["kind"] == "excitation" and len(section["a"]) == 3 and len(section["a"][0]) == 2
    path = scenario_file(tmp_path, "written", "trajectory: " + json.dumps(section)
                         + "\ncontroller: {kind: pid, omega: 50}\nduration: 4.0\n")
    scenario = load_scenario(path)
    tr = scenario.trajectory.fourier
    _, dq, ddq = tr.evaluate(np.linspace(0.0, 4.0, 4001))
    assert np.all(np.max(np.abs(dq), axis=0) <= np.array([1.0, 0.8, 1.2]) + 1e-9)
    assert np.all(np.max(np.abs(ddq), axis=0) <= 3.0 + 1e-9)
    assert np.max(np.abs(dq[0])) < 1e-9 and np.max(np.abs(ddq[0])) < 1e-9


@pytest.mark.parametrize(("args", "fragment"), [
    (["--velocity", "0", "--acceleration", "3"], "--velocity: expected positive"),
    (["--velocity", "1,1", "--acceleration", "3"], "--velocity: expected 1 or 3 values"),
    (["--velocity", "1", "--acceleration", "3", "--harmonics", "1"], "--harmonics: expected 2..16"),
    (["--velocity", "1", "--acceleration", "3", "--period", "-2"], "--period: expected a positive"),
])
def test_excitation_command_bad_input(args, fragment):
    done = _cli("excitation", str(ROBOT), *args)
    assert done.returncode == 2
    assert fragment in done.stderr and len(done.stderr.strip().splitlines()) == 1, done.stderr
