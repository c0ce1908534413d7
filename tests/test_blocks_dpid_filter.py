"""The digital PID's filtered derivative kd s a/(s + a), a = N of kd s/(1 + s/N)
(issue 12, section 10): the Tustin form IV.17 has a pole at z = -1, whose
gain grows without bound towards the Nyquist frequency; with the filter both
forms are the discretisations of one continuous controller

    C(s) = kp + ki/s + kd a s/(s + a)

by the bilinear substitution (Tustin) and the backward difference (IV.11).

The oracle is scipy.signal (cont2discrete, dimpulse, freqresp, freqz), fed
with C(s) as the test writes it; the C block is driven sample by sample.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import scipy.signal

from .blockhelpers import OK, SATURATED, DIFFERENCE, TUSTIN, assert_close, dpid_step
from .cblocks import arr

TS = 1e-3
#: continuous gains and filter poles: one joint each (thesis-sized, and a fast filter with a Ts > 2 ringing pole)
CASES = [
    # kp, ki, kd, a (rad/s)
    (1666.0, 27767.0, 33.3, 200.0),
    (311.7558, 5195.9, 6.22, 1000.0),
    (50.0, 0.0, 2.0, 3000.0),  # a Ts = 3 > 2: the discrete pole is negative (rings) but stable
]


def controller_tf(kp: float, ki: float, kd: float, a: float) -> tuple[list[float], list[float]]:
    """C(s) = kp + ki/s + kd a s/(s + a) over s (s + a)."""
    return [kp + kd * a, kp * a + ki, ki * a], [1.0, a, 0.0]


def block_response(b, form: int, gains, e_of_k, samples: int, u_max=None) -> np.ndarray:
    """u(k) of joint 0 (the other joints get the same gains and e = 0)."""
    kp, ki, kd, a = gains
    prm = b.new("dpid_params")
    prm.kp[:], prm.ki[:], prm.kd[:] = [kp] * b.nq, [ki] * b.nq, [kd] * b.nq
    prm.u_max[:] = list(np.zeros(b.nq) if u_max is None else u_max)
    prm.ts, prm.form, prm.filter_a = TS, form, a
    st = b.new("dpid_state")
    b.fn("dpid_reset")(st)
    out = np.empty(samples)
    for k in range(samples):
        e = np.zeros(b.nq)
        e[0] = e_of_k(k)
        status, u = dpid_step(b, prm, st, e)
        assert status in (OK, SATURATED)
        assert np.isfinite(u).all()
        assert np.all(u[1:] == 0.0)
        out[k] = u[0]
    return out


def discrete(gains, method: str):
    num, den = controller_tf(*gains)
    num_d, den_d, _ = scipy.signal.cont2discrete((num, den), TS, method=method)
    return np.ravel(num_d), np.ravel(den_d)


@pytest.mark.parametrize("form, method", [(TUSTIN, "bilinear"), (DIFFERENCE, "backward_diff")])
@pytest.mark.parametrize("gains", CASES)
def test_filtered_dpid_is_the_discretised_controller(blocks, form, method, gains):
    """The impulse and random-input responses equal scipy's discretisation of C(s), sample by sample."""
    b = blocks("enp3dof")
    num_d, den_d = discrete(gains, method)
    samples = 400
    impulse = block_response(b, form, gains, lambda k: 1.0 if k == 0 else 0.0, samples)
    _, (expected,) = scipy.signal.dimpulse((num_d, den_d, TS), n=samples)
    assert_close(impulse, expected.ravel(), 1e-9, f"impulse response {gains} {method}")
    rng = np.random.default_rng(1210)
    e = rng.uniform(-0.01, 0.01, samples)
    got = block_response(b, form, gains, lambda k: e[k], samples)
    assert_close(got, scipy.signal.lfilter(num_d, den_d, e), 1e-9, f"random input {gains} {method}")


@pytest.mark.parametrize("gains", CASES)
def test_filtered_tustin_frequency_response_is_the_warped_continuous_one(blocks, gains):
    """Bilinear: H(e^{jwTs}) = C(j (2/Ts) tan(w Ts/2)) at every w up to Nyquist, where
    the gain is C(j inf) = kp + kd a, finite; the block's response (from its
    impulse response, PD part) against scipy.signal.freqresp of C(s)."""
    kp, _, kd, a = gains
    pd = (kp, 0.0, kd, a)  # the integrator's pole at z = 1 is not in an impulse response's DTFT
    b = blocks("enp3dof")
    samples = 4000
    h = block_response(b, TUSTIN, pd, lambda k: 1.0 if k == 0 else 0.0, samples)
    pole = (2.0 - a * TS) / (2.0 + a * TS)
    assert abs(h[-1]) < 1e-12 * np.abs(h).max() or abs(pole) ** samples < 1e-14
    w = np.concatenate([np.geomspace(1.0, 0.999 * np.pi / TS, 60), [np.pi / TS]])  # rad/s
    dtft = np.exp(-1j * np.outer(w * TS, np.arange(samples))) @ h
    _, continuous = scipy.signal.freqresp(controller_tf(*pd), w=2.0 / TS * np.tan(w[:-1] * TS / 2.0))
    assert_close(np.abs(dtft[:-1]), np.abs(continuous), 1e-9, f"|H| {gains}")
    assert_close(np.angle(dtft[:-1]), np.angle(continuous), 1e-9, f"arg H {gains}")
    assert abs(dtft[-1]) == pytest.approx(kp + kd * a, rel=1e-9)
    _, fz = scipy.signal.freqz(*discrete(pd, "bilinear"), worN=w * TS)
    assert_close(np.abs(dtft), np.abs(fz), 1e-9, f"freqz {gains}")


def test_unfiltered_tustin_has_the_pole_at_minus_one(blocks):
    """Why the filter: without it the Tustin derivative's impulse response
    alternates forever (pole z = -1); the filtered one decays."""
    kp, ki, kd, a = CASES[0]
    b = blocks("enp3dof")
    raw = block_response(b, TUSTIN, (kp, 0.0, kd, 0.0), lambda k: 1.0 if k == 0 else 0.0, 200)
    assert_close(raw[1:], 4.0 * kd / TS * (-1.0) ** np.arange(1, 200), 1e-12, "alternating tail")
    filtered = block_response(b, TUSTIN, (kp, 0.0, kd, a), lambda k: 1.0 if k == 0 else 0.0, 200)
    assert abs(filtered[-1]) < 1e-12 * abs(filtered[0])


@pytest.mark.parametrize("form", [TUSTIN, DIFFERENCE])
def test_filtered_dpid_conditional_integration(blocks, form):
    """While the output is clipped the integral does not grow in the saturating direction."""
    kp, ki, kd, a = 100.0, 1000.0, 1.0, 200.0
    b = blocks("enp3dof")
    prm = b.new("dpid_params")
    prm.kp[:], prm.ki[:], prm.kd[:] = [kp] * 3, [ki] * 3, [kd] * 3
    prm.u_max[:] = [1.0, 1.0, 0.0]
    prm.ts, prm.form, prm.filter_a = TS, form, a
    st = b.new("dpid_state")
    b.fn("dpid_reset")(st)
    dpid_step(b, prm, st, [1e-4, 1e-4, 1e-4])
    frozen = arr(st.integral)
    for _ in range(50):
        status, u = dpid_step(b, prm, st, [0.5, -0.5, 0.5])
        assert status == SATURATED and list(u[:2]) == [1.0, -1.0]
    assert_close(arr(st.integral)[:2], frozen[:2], 1e-15, "frozen integrals")
    assert arr(st.integral)[2] > 10 * frozen[2]  # the unlimited joint integrates
    for _ in range(30):  # the error gone: the filtered derivative's kick decays
        dpid_step(b, prm, st, [0.0, 0.0, 0.0])
    status, u = dpid_step(b, prm, st, [-1e-3, 1e-3, 0.0])  # inside the limits: integrates again
    assert status == OK
    assert arr(st.integral)[0] < frozen[0] and arr(st.integral)[1] > frozen[1]


@pytest.mark.parametrize("a", [0.0, -5.0, float("inf"), float("nan")])
def test_filter_off_values_give_the_thesis_forms(blocks, a):
    """a = 0, not > 0, or inf: IV.11 and IV.17 unchanged, bit for bit."""
    b = blocks("enp3dof")
    rng = np.random.default_rng(1211)
    e = rng.uniform(-0.01, 0.01, 100)
    gains = CASES[1]
    for form in (TUSTIN, DIFFERENCE):
        off = block_response(b, form, gains[:3] + (0.0,), lambda k: e[k], 100)
        assert block_response(b, form, gains[:3] + (a,), lambda k: e[k], 100).tolist() == off.tolist()


def test_harness_filter_tames_the_encoder_chatter(tmp_path):
    """End to end through the S-function and the harness (scenario key
    ``filter_a``, dialog parameter FILTER_A): with a 500-count encoder the
    unfiltered Tustin derivative amplifies each quantisation step by 2 kd/Ts
    and its z = -1 pole makes the torque alternate; a = 300 rad/s cuts the
    torque's total variation by more than 100 times at the same tracking."""
    from generator.simulate.runner import read_log, run_scenario
    from generator.simulate.scenario import load_scenario

    robot = Path(__file__).resolve().parents[1] / "robots" / "enp3dof.yaml"
    variation, error = {}, {}
    for a in (0.0, 300.0):
        path = tmp_path / f"f{int(a)}.yaml"
        path.write_text(f"""name: dpid_encoder_{int(a)}
robot: {robot}
trajectory: {{kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 0.4, delta: 0.1}}
controller: {{kind: dpid, omega: 40, form: tustin, filter_a: {a!r}, sample_time: 1.0e-3}}
encoder: {{counts: 500, gear: 65.5}}
solver: {{method: ode4, step: 1.0e-4}}
duration: 0.6
log_every: 10
""")
        result = run_scenario(load_scenario(path), tmp_path / f"out{int(a)}", plots=False)
        assert result.returncode == 0, result.message
        log = read_log(result.log)
        variation[a] = sum(float(np.abs(np.diff(log[f"u{j}"])).sum()) for j in (1, 2, 3))
        error[a] = max(float(np.abs(log[f"qd{j}"] - log[f"q{j}"]).max()) for j in (1, 2, 3))
    assert variation[300.0] * 100.0 < variation[0.0], variation
    assert error[300.0] < 1.1 * error[0.0] and error[300.0] < 0.02, error
