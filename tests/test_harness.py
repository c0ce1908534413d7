"""The fixed-step C harness: integrator orders, energy conservation, an
independent integrator (SciPy), physics of the controllers, divergence
handling, scenario validation, and the thesis' conclusions."""

from __future__ import annotations

import dataclasses
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from generator.describe import load_description
from generator.errors import DescriptionError
from generator.derive.model import NumericModel, derive_model
from generator.simulate.config import harness_config
from generator.simulate.runner import read_log, run_scenario
from generator.simulate.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
ROBOT = ROOT / "robots" / "enp3dof.yaml"
THESIS = ROOT / "scenarios" / "thesis"
START = [0.2, 0.4, 0.7]


def scenario_file(tmp_path: Path, name: str, body: str) -> Path:
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"name: {name}\nrobot: {ROBOT}\n" + body)
    return path


def free_run(tmp_path, name, method, step, duration, extra=""):
    """Unactuated arm from a moving initial state (controller none)."""
    body = f"""trajectory: {{kind: free, start: {START}, goal: {START}, duration: 1.0, delta: 0.1, sample_time: {step}}}
controller: {{kind: none, sample_time: {step}}}
solver: {{method: {method}, step: {step}}}
duration: {duration}
log_every: 1
initial: {{q: [0.3, -0.4, 0.9], dq: [1.0, -0.5, 0.8]}}
{extra}"""
    scenario = load_scenario(scenario_file(tmp_path, name, body))
    result = run_scenario(scenario, tmp_path / name, plots=False)
    assert result.returncode == 0, result.message
    return read_log(result.log)


def final_state(log):
    return np.array([log[f"q{i}"][-1] for i in (1, 2, 3)] + [log[f"dq{i}"][-1] for i in (1, 2, 3)])


def reference_solution(p_overrides, q0, dq0, duration):
    desc = load_description(ROBOT)
    numeric = NumericModel(derive_model(desc))
    p = desc.parameter_vector(p_overrides)

    def rhs(_t, x):
        ddq = numeric.evaluate("forward_dynamics", q=x[:3], dq=x[3:], tau=np.zeros(3), p=p).ravel()
        return np.concatenate([x[3:], ddq])

    sol = solve_ivp(rhs, (0.0, duration), np.concatenate([q0, dq0]), method="DOP853", rtol=1e-12, atol=1e-12)
    return sol.y[:, -1]


# ------------------------------------------------------------ integrators


def test_harness_matches_scipy(tmp_path):
    log = free_run(tmp_path, "vs_scipy", "ode4", 1e-3, 0.5)
    reference = reference_solution({}, [0.3, -0.4, 0.9], [1.0, -0.5, 0.8], 0.5)
    np.testing.assert_allclose(final_state(log), reference, atol=1e-9)


@pytest.mark.parametrize(("method", "steps", "order"), [
    ("ode1", (2e-3, 1e-3, 5e-4), 1.0),
    ("ode2", (4e-3, 2e-3, 1e-3), 2.0),
    ("ode4", (2e-2, 1e-2, 5e-3), 4.0),
])
def test_measured_convergence_order(tmp_path, method, steps, order):
    reference = reference_solution({}, [0.3, -0.4, 0.9], [1.0, -0.5, 0.8], 0.4)
    errors = []
    for k, h in enumerate(steps):
        log = free_run(tmp_path, f"{method}_{k}", method, h, 0.4)
        assert log["t"][-1] == pytest.approx(0.4)
        errors.append(float(np.max(np.abs(final_state(log) - reference))))
    measured = [math.log2(errors[i] / errors[i + 1]) for i in range(2)]
    for m in measured:
        assert m == pytest.approx(order, abs=0.35), (errors, measured)


def test_energy_is_conserved_without_friction(tmp_path):
    log = free_run(tmp_path, "energy", "ode4", 1e-3, 2.0, "plant_parameters: {Bm: 0.0}\n")
    energy = log["energy"]
    drift = float(np.max(np.abs(energy - energy[0])))
    assert drift <= 1e-7 * abs(energy[0]), drift
    # and with the rotor damping the energy decays monotonically
    damped = free_run(tmp_path, "energy_damped", "ode4", 1e-3, 2.0)["energy"]
    assert damped[-1] < damped[0] - 1e-4
    assert np.all(np.diff(damped) <= 1e-12)


# ------------------------------------------------------------ controllers


def test_pd_steady_state_error_is_the_gravity_offset(tmp_path):
    """At rest Kp (qd - q) = g(q): the PD's offset predicted by the model."""
    body = f"""trajectory: {{kind: free, start: {START}, goal: {START}, duration: 1.0, delta: 0.1}}
controller: {{kind: pd, omega: 20}}
solver: {{method: ode4, step: 1.0e-4}}
duration: 4.0
"""
    scenario = load_scenario(scenario_file(tmp_path, "pd_gravity", body))
    log = read_log(run_scenario(scenario, tmp_path / "pd_gravity", plots=False).log)
    desc = load_description(ROBOT)
    numeric = NumericModel(derive_model(desc))
    q = np.array([log[f"q{i}"][-1] for i in (1, 2, 3)])
    qd = np.array([log[f"qd{i}"][-1] for i in (1, 2, 3)])
    kp = np.array(scenario.controller.kp)
    gravity = numeric.evaluate("gravity", q=q).ravel()
    np.testing.assert_allclose(kp * (qd - q), gravity, rtol=1e-6, atol=1e-9)
    assert np.max(np.abs(qd - q)) > 1e-3  # the offset is real, not zero


def test_computed_torque_tracks_within_discretisation_error(tmp_path):
    results = {}
    for step in (1e-3, 5e-4):
        body = f"""trajectory: {{kind: free, start: {START}, goal: [-0.4, -0.1, 1.0], duration: 0.7, delta: 0.125, sample_time: {step}}}
controller: {{kind: ctc, omega: 50, sample_time: {step}}}
solver: {{method: ode4, step: {step / 10}}}
duration: 1.0
"""
        scenario = load_scenario(scenario_file(tmp_path, f"ctc_{int(step * 1e5)}", body))
        summary = run_scenario(scenario, tmp_path / scenario.name, plots=False).summary
        results[step] = max(j["max_abs_error"] for j in summary["joints"])
    assert results[1e-3] < 1e-3
    assert results[5e-4] < results[1e-3] * 0.7  # shrinks with the sample time


def test_payload_changes_the_plant_not_the_controller(tmp_path):
    base = (THESIS / "pid_long_imposed.yaml").read_text()
    plain = load_scenario(THESIS / "pid_long_imposed.yaml")
    loaded = load_scenario(THESIS / "pid_payload.yaml")
    assert base
    events = loaded.parameter_events
    assert len(events) == 3  # m3, lg3, I3 of the last link
    assert len([line for line in harness_config(loaded) if line.startswith("param_event")]) == 3
    desc = load_description(ROBOT)
    names = [q.name for q in desc.parameters]
    assert [names[e.index] for e in events] == ["m3", "lg3", "I3"]
    p = desc.parameter_defaults
    mass = p["m3"] + 0.4
    assert events[0].value == pytest.approx(mass)
    lg3 = (p["m3"] * p["lg3"] + 0.4 * p["l3"]) / mass
    assert events[1].value == pytest.approx(lg3)
    i3 = p["I3"] + p["m3"] * (p["lg3"] - lg3) ** 2 + 0.4 * (p["l3"] - lg3) ** 2
    assert events[2].value == pytest.approx(i3)
    after = []
    for scenario in (plain, loaded):
        log = read_log(run_scenario(scenario, tmp_path / scenario.name, plots=False).log)
        mask = log["t"] > 1.0
        after.append(float(np.max(np.abs(log["qd2"][mask] - log["q2"][mask]))))
    assert after[1] > 3 * after[0]


# --------------------------------------------------- divergence, validation


def test_diverging_simulation_stops_with_a_message(tmp_path):
    body = f"""trajectory: {{kind: free, start: {START}, goal: [-0.4, -0.1, 1.0], duration: 3.0, delta: 0.25}}
controller: {{kind: pd, kp: [-500.0, -500.0, -500.0], kd: [0.0, 0.0, 0.0]}}
solver: {{method: ode1, step: 1.0e-4}}
duration: 3.0
max_tracking_error: 1.0e6
"""
    path = scenario_file(tmp_path, "diverge", body)
    result = run_scenario(load_scenario(path), tmp_path / "diverge", plots=False)
    assert result.returncode == 3
    assert not result.summary["completed"]
    assert "diverged" in result.summary["message"]
    assert result.summary["simulated_s"] < 3.0
    assert (tmp_path / "diverge" / "log.csv").stat().st_size > 0
    cli = subprocess.run([sys.executable, "-m", "generator", "sim", str(path), "--out", str(tmp_path / "cli"),
                          "--no-plots"], cwd=ROOT, capture_output=True, text=True)
    assert cli.returncode == 3
    assert "STOPPED" in cli.stdout and "Traceback" not in cli.stderr


@pytest.mark.parametrize(("body", "key", "fragment"), [
    ("trajectory: {kind: spiral, start: [0.2, 0.4, 0.7], goal: [0.4, 0.2, 1], duration: 1, delta: 0.1}\n"
     "controller: {kind: pid}\nduration: 1\n", "trajectory.kind", "must be one of"),
    ("trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [0.4, 0.2, 1], duration: 1, delta: 0.3}\n"
     "controller: {kind: pid}\nduration: 1\n", "trajectory.delta", "exceeds"),
    ("trajectory: {kind: free, start: [3, 3, 3], goal: [0.4, 0.2, 1], duration: 1, delta: 0.1}\n"
     "controller: {kind: pid}\nduration: 1\n", "trajectory.start", "not reachable"),
    ("trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [0.4, 0.2, 1], duration: 1, delta: 0.1}\n"
     "controller: {kind: pid}\nduration: 1\nsolver: {method: ode45}\n", "solver.method", "must be one of"),
    ("trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [0.4, 0.2, 1], duration: 1, delta: 0.1}\n"
     "controller: {kind: pid}\nduration: 1\ndrive: {mode: torque, pwm: {frequency: 1000, voltage: 18}}\n",
     "drive.pwm", "voltage"),
    ("trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [0.4, 0.2, 1], duration: 1, delta: 0.1}\n"
     "controller: {kind: pid, gains: 3}\nduration: 1\n", "controller.gains", "unknown key"),
    ("trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [0.4, 0.2, 1], duration: 1, delta: 0.1}\n"
     "controller: {kind: pid}\nduration: -1\n", "duration", "positive"),
    ("trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [0.4, 0.2, 1], duration: 1, delta: 0.1}\n"
     "controller: {kind: pid}\nduration: 1\nplant_parameters: {mass: 2}\n", "plant_parameters.mass", "no such"),
])
def test_invalid_scenarios_name_file_and_key(tmp_path, body, key, fragment):
    path = scenario_file(tmp_path, "bad", body)
    with pytest.raises(DescriptionError) as info:
        load_scenario(path)
    assert info.value.key == key
    assert str(path) in str(info.value) and fragment in str(info.value)


# ------------------------------------------------------ thesis conclusions


@pytest.fixture(scope="module")
def thesis_runs(tmp_path_factory):
    out = tmp_path_factory.mktemp("thesis")
    names = ["pd_long_free", "pid_long_free", "pd_long_free_fast", "pid_long_free_fast",
             "pd_long_free_fast_saturated", "pid_long_free_fast_saturated", "ctc_long_free_fast",
             "pd_long_imposed", "pid_long_imposed", "ctc_long_imposed_fast", "pd_long_imposed_fast",
             "pid_long_imposed_fast"]
    summaries = {}
    for name in names:
        summary = run_scenario(load_scenario(THESIS / f"{name}.yaml"), out / name, plots=False).summary
        assert summary["completed"], summary["message"]
        summaries[name] = summary
    return summaries


def _worst(summary, field="max_abs_error"):
    return max(j[field] for j in summary["joints"])


def test_pid_tracks_better_than_pd(thesis_runs):
    for kind in ("long_free", "long_imposed"):
        assert _worst(thesis_runs[f"pid_{kind}"], "rms_error") < _worst(thesis_runs[f"pd_{kind}"], "rms_error")
        pid_final = max(abs(j["final_error"]) for j in thesis_runs[f"pid_{kind}"]["joints"])
        pd_final = max(abs(j["final_error"]) for j in thesis_runs[f"pd_{kind}"]["joints"])
        assert pid_final < pd_final  # the integral removes the steady-state error


def test_computed_torque_beats_pd_and_pid_on_short_trajectories(thesis_runs):
    for kind in ("long_free_fast", "long_imposed_fast"):
        ctc = _worst(thesis_runs[f"ctc_{kind}"])
        assert ctc < _worst(thesis_runs[f"pd_{kind}"])
        assert ctc < _worst(thesis_runs[f"pid_{kind}"])


def test_short_trajectories_and_saturation_degrade_pd_and_pid(thesis_runs):
    for ctl in ("pd", "pid"):
        slow = _worst(thesis_runs[f"{ctl}_long_free"])
        fast = _worst(thesis_runs[f"{ctl}_long_free_fast"])
        saturated = _worst(thesis_runs[f"{ctl}_long_free_fast_saturated"])
        assert slow < fast < saturated
        assert thesis_runs[f"{ctl}_long_free_fast_saturated"]["saturation_engaged"]


def test_every_thesis_scenario_loads():
    files = sorted(THESIS.glob("*.yaml"))
    assert len(files) >= 20
    for path in files:
        scenario = load_scenario(path)
        assert scenario.name == path.stem


def test_imposed_circle_is_followed(tmp_path):
    scenario = load_scenario(THESIS / "ctc_circle.yaml")
    log = read_log(run_scenario(scenario, tmp_path / "circle", plots=False).log)
    rd = np.stack([log["rdx"], log["rdy"], log["rdz"]], axis=1)
    radius = np.linalg.norm(rd[:, :2] - np.array([0.25, 0.3]), axis=1)
    np.testing.assert_allclose(radius, 0.1, atol=1e-12)
    np.testing.assert_allclose(rd[:, 2], 0.8, atol=1e-12)
    np.testing.assert_allclose(rd[-1], [0.15, 0.3, 0.8], atol=1e-9)  # half a turn
    actual = np.stack([log["rx"], log["ry"], log["rz"]], axis=1)
    assert np.max(np.linalg.norm(actual - rd, axis=1)) < 1e-5
    assert int(np.max(log["traj_status"])) in (0, 17)


def test_via_points_are_passed(tmp_path):
    scenario = load_scenario(THESIS / "pid_via_points.yaml")
    log = read_log(run_scenario(scenario, tmp_path / "via", plots=False).log)
    points = [[0.88, -0.76, 1.41], [1.5, -0.5, 1.0], [2.2, -0.9, 1.2], [3.0, -1.1, 0.9]]
    for t_k, q_k in zip([0.0, 1.0, 2.0, 3.0], points):
        k = int(np.argmin(np.abs(log["t"] - t_k)))
        assert log["t"][k] == pytest.approx(t_k, abs=1e-9)
        np.testing.assert_allclose([log[f"qd{i}"][k] for i in (1, 2, 3)], q_k, atol=1e-9)
    dqd = np.stack([log[f"dqd{i}"] for i in (1, 2, 3)], axis=1)
    assert np.max(np.abs(np.diff(dqd, axis=0))) < 0.05  # velocity continuous through the points


def _hold_scenario(tmp_path, name, drive, extra=""):
    body = f"""trajectory: {{kind: free, start: {START}, goal: {START}, duration: 1.0, delta: 0.1}}
controller: {{kind: pid, omega: 50, sample_time: 1.0e-4}}
drive: {drive}
solver: {{method: ode1, step: 2.0e-6}}
duration: 0.6
log_every: 1
{extra}"""
    scenario = load_scenario(scenario_file(tmp_path, name, body))
    result = run_scenario(scenario, tmp_path / name, plots=False)
    assert result.returncode == 0, result.message
    return read_log(result.log)


def test_pwm_averages_to_duty_times_rating_voltage(tmp_path):
    """Holding the arm against gravity: the PWM voltage averaged over whole
    carrier periods equals the continuous command (duty x 18 V)."""
    smooth = _hold_scenario(tmp_path, "hold_smooth", "{mode: voltage}")
    pwm = _hold_scenario(tmp_path, "hold_pwm", "{mode: voltage, pwm: {frequency: 10000, voltage: 18}}")
    window = (pwm["t"] >= 0.4) & (pwm["t"] < 0.6)  # 2000 carrier periods
    assert set(np.unique(np.abs(pwm["v2"][window]))) <= {0.0, 18.0}  # a switched signal
    mean_pwm = float(np.mean(pwm["v2"][window]))
    mean_smooth = float(np.mean(smooth["v2"][window]))
    assert abs(mean_smooth) > 0.5  # gravity needs a real voltage on joint 2
    assert mean_pwm == pytest.approx(mean_smooth, rel=0.02)
    # and the arm is held as well as with the smooth voltage
    for log in (smooth, pwm):
        assert abs(log["qd2"][-1] - log["q2"][-1]) < 1e-3


def test_encoder_quantisation_reaches_the_controller(tmp_path):
    plain = _hold_scenario(tmp_path, "enc_off", "{mode: torque}")
    coarse = _hold_scenario(tmp_path, "enc_on", "{mode: torque}", "encoder: {counts: 500, gear: 65.5}\n")
    quantum = 2 * np.pi / (500 * 65.5)
    # the controller acts on the quantised angle: its torque jumps by about Kp * quantum
    jumps_plain = float(np.max(np.abs(np.diff(plain["u2"][plain["t"] > 0.3]))))
    jumps_coarse = float(np.max(np.abs(np.diff(coarse["u2"][coarse["t"] > 0.3]))))
    assert jumps_coarse > 10 * jumps_plain
    assert jumps_coarse > 0.1 * quantum * 1000
    # the hold is still within a few quanta
    assert abs(coarse["qd2"][-1] - coarse["q2"][-1]) < 10 * quantum


def test_cascade_rejects_a_perturbation_inside_its_current_loop(tmp_path):
    """IV.8.6: the inner current PI compensates a supply perturbation (18 V
    -> 21 V on every bridge, 1.5 s to 2.5 s) before it reaches the joints; the
    single PID's open-loop amplifier passes the supply's 21/18 gain on to the
    current. Measured as the pulse's own effect: the tracking error with the
    pulse minus the error of the same run without it."""
    effect = {}
    for kind in ("pid", "cascade"):
        scenario = load_scenario(THESIS / f"{kind}_voltage_pulse.yaml")
        assert [e.kind for e in scenario.joint_events] == ["voltage"]
        calm = dataclasses.replace(scenario, name=f"{kind}_calm", joint_events=())
        logs = [read_log(run_scenario(s, tmp_path / s.name, plots=False).log) for s in (scenario, calm)]
        window = (logs[0]["t"] >= 1.5) & (logs[0]["t"] < 3.0)
        effect[kind] = max(float(np.max(np.abs(((logs[0][f"qd{i}"] - logs[0][f"q{i}"])
                                                - (logs[1][f"qd{i}"] - logs[1][f"q{i}"]))[window])))
                           for i in (1, 2, 3))
    # measured with the event-stepped bridge: PID 4.72e-4 rad, cascade 6.55e-5 rad (the
    # same 4.72e-4 at ode1 2e-6 s; the sampled bridge's on-time, whole 2e-6 s steps of
    # the 1e-4 s period, had made it 1.38e-3 and 2.07e-4)
    assert effect["pid"] > 3e-4, effect
    assert effect["cascade"] < 0.25 * effect["pid"], effect


def test_cascade_and_pid_under_a_joint_torque_beyond_the_drive_capacity(tmp_path):
    """The thesis' 7 N m joint perturbation exceeds Gr Kt 1.5 A = 4.5 N m:
    with the current limit neither loop can hold the arm (a recorded finding)."""
    scenario = load_scenario(THESIS / "cascade_torque_step.yaml")
    log = read_log(run_scenario(scenario, tmp_path / "casc", plots=False).log)
    assert abs(log["qd2"][-1] - log["q2"][-1]) > 0.1
    # the current reference sits at its limit: Gr Kt 1.5 A = 4.5 N m of joint torque
    assert float(np.max(np.abs(log["u2"][log["t"] > 2.1]))) == pytest.approx(65.5 * 0.0458 * 1.5, rel=1e-6)


def test_wall_time_is_the_monotonic_clock_and_cpu_time_is_reported_apart(tmp_path):
    """The harness reports the loop's wall time (monotonic clock) and its CPU
    time under their own names: stopped for 0.6 s in the middle of a run
    (SIGSTOP, SIGCONT), its wall time grows by that much and its CPU time not."""
    import json
    import signal
    import time

    from generator.simulate.runner import build_harness

    scenario = load_scenario(ROOT / "scenarios" / "identification" / "enp3dof_excitation.yaml")
    config = tmp_path / "harness.cfg"
    config.write_text("\n".join(harness_config(scenario)) + "\n")
    binary = build_harness(scenario.robot)
    process = subprocess.Popen([str(binary), str(config), str(tmp_path / "log.csv")], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    log = tmp_path / "log.csv"
    deadline = time.monotonic() + 60.0
    while (not log.is_file() or log.stat().st_size < 16384) and time.monotonic() < deadline:
        time.sleep(0.002)  # until rows flow: the loop has started (the run writes about 6 MB)
    process.send_signal(signal.SIGSTOP)
    time.sleep(0.6)
    process.send_signal(signal.SIGCONT)
    out, err = process.communicate(timeout=120)
    assert process.returncode == 0, err
    summary = json.loads(out)
    assert summary["wall_s"] - summary["cpu_s"] > 0.5, summary
    assert 0.0 < summary["cpu_s"] < summary["wall_s"]
