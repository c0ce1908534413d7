"""The sampled closed-loop check of the model-based gains (issue 12, section
7): the linearisation against finite differences of the forward dynamics,
the exact discretisation against SciPy, the discrete loop against a step
by step simulation of the blocks' update, and the predicted largest stable
omega against harness runs on both sides of it."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from generator import cli
from generator.control.gains import controller_gains
from generator.control.stability import (
    Gains, LinearisedArm, LoopSettings, check_gains, continuous_plant, current_lags, expm_stack,
    transition_matrix,
)
from generator.derive.model import NumericModel, derive_model
from generator.describe import load_description
from generator.simulate.loopcheck import scenario_loop_check
from generator.simulate.runner import read_log, run_scenario
from generator.simulate.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
ENP = ROOT / "robots" / "enp3dof.yaml"
#: an equilibrium away from every symmetry of the thesis arm
Q_STAR = np.array([0.4, -0.9, 1.3])


@pytest.fixture(scope="module")
def enp():
    desc = load_description(ENP)
    return derive_model(desc)


def test_linearisation_matches_forward_dynamics(enp):
    """A, B of the plant == central differences of the harness-free forward
    dynamics at (q*, 0) with the gravity torque applied."""
    numeric = NumericModel(enp)
    n = enp.desc.dof
    p = enp.desc.parameter_vector()
    mass, stiffness, viscous = LinearisedArm(enp).terms(Q_STAR[None], p)
    a, b = continuous_plant(mass, stiffness, viscous)
    tau0 = numeric.evaluate("gravity", q=Q_STAR).ravel()

    def ddq(q, dq, tau):
        return numeric.evaluate("forward_dynamics", q=q, dq=dq, tau=tau).ravel()

    assert np.allclose(ddq(Q_STAR, np.zeros(n), tau0), 0.0, atol=1e-12)  # an equilibrium
    h = 1e-6
    jac_q, jac_dq, jac_tau = (np.empty((n, n)) for _ in range(3))
    for j in range(n):
        e = np.zeros(n)
        e[j] = h
        jac_q[:, j] = (ddq(Q_STAR + e, np.zeros(n), tau0) - ddq(Q_STAR - e, np.zeros(n), tau0)) / (2 * h)
        jac_dq[:, j] = (ddq(Q_STAR, e, tau0) - ddq(Q_STAR, -e, tau0)) / (2 * h)
        jac_tau[:, j] = (ddq(Q_STAR, np.zeros(n), tau0 + e) - ddq(Q_STAR, np.zeros(n), tau0 - e)) / (2 * h)
    assert np.allclose(a[0, :n, :n], 0) and np.allclose(a[0, :n, n:], np.eye(n))
    assert np.allclose(a[0, n:, :n], jac_q, rtol=1e-6, atol=1e-6)
    assert np.allclose(a[0, n:, n:], jac_dq, rtol=1e-6, atol=1e-8)
    assert np.allclose(b[0, n:], jac_tau, rtol=1e-6, atol=1e-8)
    assert np.abs(jac_q).max() > 1.0  # gravity stiffness is really there


def test_voltage_drive_lag(enp):
    """With the voltage drive each motor's torque follows the command with R/L."""
    p = enp.desc.parameter_vector()
    lags = current_lags(enp, p)
    assert lags == pytest.approx([2.49 / 2.63e-3] * 3)
    mass, stiffness, viscous = LinearisedArm(enp).terms(Q_STAR[None], p)
    a, b = continuous_plant(mass, stiffness, viscous, lags)
    assert a.shape == (1, 9, 9) and np.allclose(b[0, :6], 0) and np.allclose(np.diag(a[0, 6:, 6:]), -lags)


def test_expm_stack_equals_scipy():
    rng = np.random.default_rng(3)
    stack = rng.normal(size=(5, 9, 9)) * np.array([0.01, 0.3, 1.0, 4.0, 30.0])[:, None, None]
    for x, y in zip(expm_stack(stack), stack):
        assert np.allclose(x, expm(y), rtol=1e-12, atol=1e-12 * np.abs(expm(y)).max())


def blocks_pid_run(settings, gains, mass, stiffness, viscous, x0, samples):
    """The PID block's update (templates/blocks: integral of e including the
    current sample, measured velocity) against the linear plant integrated
    continuously by SciPy with the torque held: the state after each sample."""
    n = len(viscous)
    inverse = np.linalg.inv(mass)
    T = settings.sample_time
    x, integral, out = np.array(x0, float), np.zeros(n), []
    for _ in range(samples):
        e = -x[:n]
        trial = integral + e * T
        u = gains.kp * e + gains.ki * trial - gains.kd * x[n:]
        integral = trial

        def rhs(_t, y, u=u):
            return np.concatenate([y[n:], inverse @ (u - stiffness @ y[:n] - viscous * y[n:])])

        x = solve_ivp(rhs, (0, T), x, rtol=1e-12, atol=1e-15).y[:, -1]
        out.append(np.concatenate([x, integral]))
    return np.array(out)


def test_transition_matrix_reproduces_the_sampled_pid(enp):
    p = enp.desc.parameter_vector()
    mass, stiffness, viscous = LinearisedArm(enp).terms(Q_STAR[None], p)
    rows = controller_gains(enp, "pid", 60.0)
    gains = Gains(*(np.array([getattr(g, k) for g in rows]) for k in ("kp", "ki", "kd")))
    settings = LoopSettings("pid", 1e-3)
    phi = transition_matrix(settings, gains, mass[0], stiffness[0], viscous)
    x0 = np.array([0.01, -0.02, 0.005, 0.1, 0.0, -0.1])
    direct = blocks_pid_run(settings, gains, mass[0], stiffness[0], viscous, x0, 25)
    state = np.concatenate([x0, np.zeros(3)])
    for k in range(25):
        state = phi @ state
        assert np.allclose(state, direct[k], rtol=1e-7, atol=1e-10), k


def hold_scenario(tmp_path: Path, name: str, q, omega: float, kind: str = "pid") -> Path:
    """The arm held at q by the model-based controller, started 1 mrad off."""
    path = tmp_path / f"{name}.yaml"
    start = [float(v) + 1e-3 for v in q]
    path.write_text(f"""name: {name}
robot: {ENP}
trajectory: {{kind: via, times: [0.0, 1.0], points: [{list(map(float, q))}, {list(map(float, q))}]}}
controller: {{kind: {kind}, omega: {omega!r}, sample_time: 1.0e-3}}
solver: {{method: ode4, step: 1.0e-4}}
duration: 1.0
initial: {{q: {start}}}
""")
    return path


def test_predicted_limit_brackets_the_harness(enp, tmp_path):
    """PID on the thesis arm at 1 kHz: the check's largest stable omega
    (about 210 rad/s) separates a run that holds the arm from one that
    diverges, at the worst configuration the check found."""
    check = check_gains(enp, "pid", 100.0, 1.0, 1e-3)
    assert check.stable and check.warning() is None
    limit = check.largest_stable_omega
    assert 150 < limit < 300
    unstable = check_gains(enp, "pid", 1.05 * limit, 1.0, 1e-3)
    assert not unstable.stable and unstable.spectral_radius > 1.0
    assert "is unstable" in unstable.warning() and "largest stable omega there" in unstable.warning()
    for factor, expect_stable in ((0.95, True), (1.05, False)):
        path = hold_scenario(tmp_path, f"hold_{int(100 * factor)}", unstable.q, factor * limit)
        assert_holds_or_diverges(path, tmp_path, expect_stable)


def assert_holds_or_diverges(path: Path, tmp_path: Path, expect_stable: bool) -> None:
    """The check's verdict on a hold scenario, and the harness's: within
    1.5 mrad of the 1 mrad start, or diverging (exit 3 or 5, or beyond 10 mrad)."""
    scenario = load_scenario(path)
    assert scenario_loop_check(scenario).stable == expect_stable
    result = run_scenario(scenario, tmp_path / path.stem, plots=False)
    log = read_log(result.log)
    error = max(np.abs(log[f"qd{i}"] - log[f"q{i}"]).max() for i in (1, 2, 3))
    if expect_stable:
        assert result.returncode == 0 and error <= 1.5e-3, (path.stem, error)
    else:
        assert result.returncode in (3, 5) or error > 1e-2, (path.stem, error)


def test_ctc_is_checked_with_its_sample_time(enp):
    """The nominal computed torque loop is decoupled: its limit is the
    sampled double integrator's, omega T of order 1, whatever the arm."""
    check = check_gains(enp, "ctc", 50.0, 1.0, 1e-3)
    assert check.stable and 500 < check.largest_stable_omega < 2000
    slow = check_gains(enp, "ctc", 50.0, 1.0, 1e-2)
    assert slow.largest_stable_omega == pytest.approx(check.largest_stable_omega / 10, rel=1e-2)


def test_gains_cli_reports_the_check(capsys):
    assert cli.main(["gains", str(ENP), "--controller", "pid", "--omega", "400", "--json"]) == 0
    out = capsys.readouterr()
    loop = json.loads(out.out)["closed_loop"]
    assert loop["stable"] is False and loop["spectral_radius"] > 1
    assert 150 < loop["largest_stable_omega"] < 300
    assert "warning: the sampled closed loop of joint-space PID at omega = 400 rad/s, T = 1 ms is unstable" \
        in out.err and "|z| = " in out.err and "largest stable omega there" in out.err
    assert cli.main(["gains", str(ENP), "--controller", "pid", "--omega", "50"]) == 0
    out = capsys.readouterr()
    assert out.err == "" and "sampled closed loop" in out.out and "stable" in out.out


def test_sim_warns_before_running(tmp_path, capsys):
    path = hold_scenario(tmp_path, "hold_fast", Q_STAR, 400.0)
    status = cli.main(["sim", str(path), "--out", str(tmp_path / "out"), "--no-plots"])
    err = capsys.readouterr().err
    assert "hold_fast: warning: the sampled closed loop of joint-space PID at omega = 400 rad/s" in err
    assert status in (3, 5)  # it runs anyway, and diverges
    assert err.index("warning") < err.index("model")


def test_check_is_cheap(enp):
    import time

    rows = controller_gains(enp, "pid", 50.0)
    start = time.perf_counter()
    check_gains(enp, "pid", 50.0, 1.0, 1e-3, rows=rows)
    assert time.perf_counter() - start < 5.0  # about 0.1 s; generous for a loaded CI machine
    assert math.isfinite(check_gains(enp, "pd", 50.0, 1.0, 1e-3, rows=controller_gains(enp, "pd", 50.0)).margin)


# ------------------------------------------------------------- digital PID


@pytest.mark.parametrize("form, method", [("tustin", "bilinear"), ("difference", "backward_diff")])
def test_dpid_transfer_is_scipys_discretisation(form, method):
    """The loop model's u(z)/e(z) of the filtered digital PID equals
    scipy.signal.cont2discrete of kp + ki/s + kd a s/(s + a)."""
    from scipy.signal import cont2discrete, freqz

    from generator.control.stability import dpid_transfer

    kp, ki, kd, a, T = 1666.0, 27767.0, 33.3, 300.0, 1e-3
    num, den = dpid_transfer(form, kp, ki, kd, a, T)
    ref_num, ref_den, _ = cont2discrete(([kp + kd * a, kp * a + ki, ki * a], [1.0, a, 0.0]), T, method=method)
    w = np.linspace(0.01, np.pi, 50)
    _, ours = freqz(num, den, worN=w)
    _, ref = freqz(np.ravel(ref_num), np.ravel(ref_den), worN=w)
    assert np.allclose(ours, ref, rtol=1e-9, atol=0.0)


def dpid_hold(tmp_path: Path, name: str, q, omega: float, filter_a: float, duration: float) -> Path:
    path = hold_scenario(tmp_path, name, q, omega, kind="dpid")
    text = path.read_text().replace("kind: dpid,", f"kind: dpid, form: tustin, filter_a: {filter_a!r},")
    path.write_text(text.replace("duration: 1.0\n", f"duration: {duration!r}\nlog_every: 10\n"))
    return path


def test_dpid_check_brackets_the_harness(enp, tmp_path):
    """Tustin digital PID with the derivative low-pass (300 rad/s) at 1 kHz:
    the predicted largest stable omega (about 108 rad/s) separates a run that
    holds the arm from one that diverges."""
    path = dpid_hold(tmp_path, "dpid_probe", Q_STAR, 50.0, 300.0, 1.0)
    probe = scenario_loop_check(load_scenario(path))
    assert probe.stable and "digital PID (IV.17 Tustin form, derivative low-pass 300 rad/s)" in probe.label
    limit, q = probe.largest_stable_omega, probe.q
    assert 60 < limit < 200
    for factor, expect_stable in ((0.9, True), (1.1, False)):
        path = dpid_hold(tmp_path, f"dpid_hold_{int(100 * factor)}", q, factor * limit, 300.0, 1.0)
        assert_holds_or_diverges(path, tmp_path, expect_stable)


def test_unfiltered_tustin_pid_grows_an_alternating_mode(enp, tmp_path):
    """IV.17 without the filter: the controller's pole at z = -1 becomes a
    closed-loop mode just outside the unit circle (s = sigma + j pi/T with
    sigma of a few 1/100 s). The harness shows it: the torque alternates
    sample after sample, its amplitude growing at the predicted sigma,
    while the filtered form damps it."""
    path = dpid_hold(tmp_path, "tustin_raw", Q_STAR, 50.0, 0.0, 3.0)
    scenario = load_scenario(path)
    check = scenario_loop_check(scenario)
    assert not check.stable
    s = check.continuous(check.eigenvalue)
    assert abs(s.imag) == pytest.approx(math.pi / 1e-3, rel=1e-3) and 0.0 < s.real < 0.2
    rates = {}
    for a in (0.0, 300.0):
        path = dpid_hold(tmp_path, f"tustin_{int(a)}", check.q, 50.0, a, 3.0)
        result = run_scenario(load_scenario(path), tmp_path / path.stem, plots=False)
        log = read_log(result.log)
        jump = np.abs(np.diff(log["u1"]))  # one row per sample: the alternating part
        t = log["t"][1:]
        window = 250
        starts = range(500, len(jump) - window, window)
        amplitude = [jump[k:k + window].max() for k in starts]
        middle = [t[k + window // 2] for k in starts]
        rates[a] = (np.polyfit(middle, np.log(np.maximum(amplitude, 1e-300)), 1)[0], amplitude[-1])
    assert rates[0.0][0] == pytest.approx(s.real, rel=0.25), (rates, s)
    assert rates[0.0][1] > 10.0  # N m, sample to sample, 3 s after a 1 mrad start
    assert rates[300.0][1] < 1e-6 * rates[0.0][1]
