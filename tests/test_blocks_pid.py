"""PD, PID and digital PID blocks against their defining equations (thesis
I-76, IV.4, IV.8, IV.11, IV.14 to IV.17): the laws with and without the
predictive term, saturation, the exact discretisation of the derivative
filter, conditional integration (anti-windup), the difference form IV.11,
Tustin IV.17 against sympy, python-control and scipy, the rejection of an
unusable sample time, and the model-based default gains (Tables 4.3, 4.4).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.signal
import sympy as sp

from .blockhelpers import (
    ROBOTS, SYMBOLIC, OK, SATURATED, BAD_TIMING, DIFFERENCE, TUSTIN, ENP_GR, ENP_KT, ENP_IMAX, assert_close,
    dpid_step, clip,
)
from .cblocks import arr, dvec


def pd_params(b, kp, kd, u_max=None, predictive=1, filter_a=0.0, ts=1e-3):
    prm = b.new("pd_params")
    prm.kp[:], prm.kd[:] = list(kp), list(kd)
    prm.u_max[:] = list(np.zeros(b.nq) if u_max is None else u_max)
    prm.predictive, prm.filter_a, prm.ts = predictive, filter_a, ts
    return prm


def pid_params(b, kp, ki, kd, u_max=None, predictive=1, filter_a=0.0, ts=1e-3):
    prm = b.new("pid_params")
    prm.kp[:], prm.ki[:], prm.kd[:] = list(kp), list(ki), list(kd)
    prm.u_max[:] = list(np.zeros(b.nq) if u_max is None else u_max)
    prm.predictive, prm.filter_a, prm.ts = predictive, filter_a, ts
    return prm


def dpid_params(b, kp, ki, kd, ts, form, u_max=None):
    prm = b.new("dpid_params")
    prm.kp[:], prm.ki[:], prm.kd[:] = list(kp), list(ki), list(kd)
    prm.u_max[:] = list(np.zeros(b.nq) if u_max is None else u_max)
    prm.ts, prm.form = ts, form
    return prm


def step(b, name, prm, st, *vectors):
    """Call ``<name>_step(prm, st, vectors..., u)``: (status, u)."""
    u = dvec(None, b.nq)
    status = b.fn(f"{name}_step")(prm, st, *[dvec(v) for v in vectors], u)
    return status, arr(u)


def tustin(kp, ki, kd, ts):
    """IV.17, written out here (the C is compared to sympy separately)."""
    return np.array([kp + ki * ts / 2 + 2 * kd / ts, ki * ts - 4 * kd / ts, -kp + ki * ts / 2 + 2 * kd / ts])


# -------------------------------------------------------------------- PD


@pytest.mark.parametrize("robot", ROBOTS)
def test_pd_law_with_and_without_the_predictive_term(blocks, robot):
    b = blocks(robot)
    rng = np.random.default_rng(120)
    kp, kd = rng.uniform(10, 500, b.nq), rng.uniform(1, 30, b.nq)
    for predictive in (1, 0):
        prm = pd_params(b, kp, kd, predictive=predictive)
        st = b.new("pd_state")
        b.fn("pd_reset")(st)
        for _ in range(10):
            qd, dqd, q, dq = (rng.uniform(-2, 2, b.nq) for _ in range(4))
            status, u = step(b, "pd", prm, st, qd, dqd, q, dq)
            rate = dqd - dq if predictive else -dq
            assert status == OK
            assert_close(u, kp * (qd - q) + kd * rate, 1e-14, f"predictive={predictive}")


def test_pd_saturation_clips_each_joint_to_its_limit(blocks):
    b = blocks("enp3dof")
    rng = np.random.default_rng(121)
    kp, kd = np.array([500.0, 400.0, 100.0]), np.array([20.0, 15.0, 4.0])
    u_max = np.array([4.5, 0.0, 2.0])  # joint 1: no limit
    prm = pd_params(b, kp, kd, u_max=u_max)
    st = b.new("pd_state")
    saturated = 0
    for _ in range(40):
        qd, dqd, q, dq = (rng.uniform(-0.05, 0.05, 3) for _ in range(4))
        raw = kp * (qd - q) + kd * (dqd - dq)
        status, u = step(b, "pd", prm, st, qd, dqd, q, dq)
        expected = np.array([clip(raw[i], u_max[i]) for i in range(3)])
        assert_close(u, expected, 1e-14, "clipped output")
        clipped = bool(np.any((u_max > 0) & (np.abs(raw) > u_max)))
        assert status == (SATURATED if clipped else OK)
        saturated += clipped
    assert 0 < saturated < 40
    # exactly at the limit is not clipped
    prm = pd_params(b, [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], u_max=[2.0, 2.0, 2.0])
    status, u = step(b, "pd", prm, st, [2.0, -2.0, 0.0], [0, 0, 0], [0, 0, 0], [0, 0, 0])
    assert status == OK and list(u) == [2.0, -2.0, 0.0]


def test_pd_derivative_filter_is_the_exact_discretisation(blocks):
    """IV.8 low-pass a/(s+a) on the derivative term: d_k = d_{k-1} + (1 - exp(-a ts)) (raw_k - d_{k-1})."""
    b = blocks("enp3dof")
    rng = np.random.default_rng(122)
    a, ts = 150.0, 1e-3
    kp, kd = np.array([300.0, 200.0, 100.0]), np.array([20.0, 10.0, 5.0])
    for predictive in (1, 0):
        prm = pd_params(b, kp, kd, predictive=predictive, filter_a=a, ts=ts)
        st = b.new("pd_state")
        b.fn("pd_reset")(st)
        d = None
        alpha = 1.0 - math.exp(-a * ts)
        for k in range(60):
            qd, dqd, q, dq = (rng.uniform(-1, 1, 3) for _ in range(4))
            raw = kd * (dqd - dq if predictive else -dq)
            d = raw if d is None else d + alpha * (raw - d)  # first sample initialises the filter
            status, u = step(b, "pd", prm, st, qd, dqd, q, dq)
            assert status == OK
            assert_close(u, kp * (qd - q) + d, 1e-13, f"sample {k}")
            assert_close(arr(st.d), d, 1e-13, "filter state")
    # the sampled step response of a/(s+a) from rest: raw (1 - exp(-a k ts)), exactly
    prm = pd_params(b, [0, 0, 0], [1.0, 1.0, 1.0], filter_a=a, ts=ts)
    st = b.new("pd_state")
    b.fn("pd_reset")(st)
    step(b, "pd", prm, st, [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0])
    for k in range(1, 40):
        _, u = step(b, "pd", prm, st, [0, 0, 0], [2.0, -1.0, 0.5], [0, 0, 0], [0, 0, 0])
        assert_close(u, np.array([2.0, -1.0, 0.5]) * (1 - math.exp(-a * k * ts)), 1e-13, f"step response {k}")
    # reset restarts the filter at the raw value; a = 0 means no filter
    b.fn("pd_reset")(st)
    assert st.started == 0
    _, u = step(b, "pd", prm, st, [0, 0, 0], [-3.0, 0.0, 1.0], [0, 0, 0], [0, 0, 0])
    assert_close(u, [-3.0, 0.0, 1.0], 0, "after reset")
    prm.filter_a = 0.0
    _, u = step(b, "pd", prm, st, [0, 0, 0], [5.0, 6.0, 7.0], [0, 0, 0], [0, 0, 0])
    assert_close(u, [5.0, 6.0, 7.0], 0, "no filter")


@pytest.mark.parametrize("robot", SYMBOLIC)
def test_pd_defaults_are_the_model_based_gains(blocks, gains, robot):
    b = blocks(robot)
    prm = b.new("pd_params")
    b.fn("pd_defaults")(prm, 2e-3)
    reference = gains(robot, "pd")
    assert_close(arr(prm.kp), [g.kp for g in reference], 1e-11, "kp")
    assert_close(arr(prm.kd), [g.kd for g in reference], 1e-11, "kd")
    assert_close(arr(prm.kp), b.const("default_pd_kp", b.nq), 0, "exported kp")
    assert_close(arr(prm.u_max), b.const("default_u_max", b.nq), 0, "u_max")
    assert (prm.predictive, prm.filter_a, prm.ts) == (1, 0.0, 2e-3)


def test_pd_defaults_enp3dof_joint3_equal_the_thesis_table_4_3(blocks):
    b = blocks("enp3dof")
    prm = b.new("pd_params")
    b.fn("pd_defaults")(prm, 1e-3)
    assert prm.kp[2] == pytest.approx(103.9186, abs=1e-4)
    assert prm.kd[2] == pytest.approx(4.1417, abs=1e-4)
    # the current limit of IV.5.1.1 times the torque constant and the gear ratio
    assert_close(arr(prm.u_max), [ENP_IMAX * ENP_KT * ENP_GR] * 3, 1e-15, "u_max")


# ------------------------------------------------------------------- PID


@pytest.mark.parametrize("robot", ROBOTS)
def test_pid_integral_advances_by_e_ts(blocks, robot):
    b = blocks(robot)
    rng = np.random.default_rng(130)
    kp, ki, kd = rng.uniform(10, 500, b.nq), rng.uniform(100, 5000, b.nq), rng.uniform(1, 30, b.nq)
    ts = 2e-3
    for predictive in (1, 0):
        prm = pid_params(b, kp, ki, kd, predictive=predictive, ts=ts)
        st = b.new("pid_state")
        b.fn("pid_reset")(st)
        integral = np.zeros(b.nq)
        for _ in range(30):
            qd, dqd, q, dq = (rng.uniform(-1, 1, b.nq) for _ in range(4))
            e = qd - q
            integral = integral + e * ts
            status, u = step(b, "pid", prm, st, qd, dqd, q, dq)
            assert status == OK
            assert_close(arr(st.integral), integral, 1e-14, "integral")
            assert_close(u, kp * e + ki * integral + kd * (dqd - dq if predictive else -dq), 1e-13, "u")


def test_pid_derivative_filter_matches_the_pd_filter(blocks):
    b = blocks("enp3dof")
    rng = np.random.default_rng(131)
    kp, kd = np.array([300.0, 200.0, 100.0]), np.array([20.0, 10.0, 5.0])
    pid = pid_params(b, kp, [0.0, 0.0, 0.0], kd, filter_a=80.0, ts=1e-3)
    pd = pd_params(b, kp, kd, filter_a=80.0, ts=1e-3)
    sp_, sd = b.new("pid_state"), b.new("pd_state")
    for _ in range(20):
        v = [rng.uniform(-1, 1, 3) for _ in range(4)]
        assert_close(step(b, "pid", pid, sp_, *v)[1], step(b, "pd", pd, sd, *v)[1], 1e-14, "pid == pd at ki = 0")


def test_pid_conditional_integration_anti_windup(blocks):
    b = blocks("enp3dof")
    prm = b.new("pid_params")
    ts = 1e-3
    b.fn("pid_defaults")(prm, ts)
    u_max = arr(prm.u_max)
    assert np.all(u_max > 4.0)
    st = b.new("pid_state")
    b.fn("pid_reset")(st)
    zero = np.zeros(3)

    def run(e):
        return step(b, "pid", prm, st, e, zero, zero, zero)  # qd = e, q = 0

    # unsaturated: integrates
    for _ in range(5):
        assert run([1e-3, 1e-3, 1e-3])[0] == OK
    integral = arr(st.integral)
    assert_close(integral, [5e-6] * 3, 1e-12, "integral while linear")
    # joint 0 deeply saturated (positive), joint 2 negative, joint 1 linear: the integral of
    # joints 0 and 2 is frozen, joint 1 keeps integrating
    for k in range(50):
        status, u = run([0.1, 1e-3, -0.1])
        assert status == SATURATED
        assert u[0] == u_max[0] and u[2] == -u_max[2] and abs(u[1]) < u_max[1]
        assert st.integral[0] == integral[0] and st.integral[2] == integral[2]
        assert st.integral[1] == pytest.approx(integral[1] + (k + 1) * 1e-3 * ts, rel=1e-12)
    # wound-up integral (as if the saturation had lasted): it recovers as soon as the error
    # reverses, even while the output is still clipped, and stays frozen otherwise
    st.integral[0], st.integral[2] = 0.01, -0.01  # ki * 0.01 >> u_max
    for k in range(5):
        status, u = run([-1e-3, 0.0, 1e-3])
        assert status == SATURATED and u[0] == u_max[0] and u[2] == -u_max[2]
        assert st.integral[0] == pytest.approx(0.01 - (k + 1) * 1e-3 * ts, rel=1e-12)
        assert st.integral[2] == pytest.approx(-0.01 + (k + 1) * 1e-3 * ts, rel=1e-12)
    frozen = arr(st.integral)
    status, _ = run([1e-3, 0.0, -1e-3])
    assert status == SATURATED
    assert st.integral[0] == frozen[0] and st.integral[2] == frozen[2]


@pytest.mark.parametrize("robot", SYMBOLIC)
def test_pid_defaults_are_the_model_based_gains(blocks, gains, robot):
    b = blocks(robot)
    prm = b.new("pid_params")
    b.fn("pid_defaults")(prm, 5e-4)
    reference = gains(robot, "pid")
    assert_close(arr(prm.kp), [g.kp for g in reference], 1e-11, "kp")
    assert_close(arr(prm.ki), [g.ki for g in reference], 1e-11, "ki")
    assert_close(arr(prm.kd), [g.kd for g in reference], 1e-11, "kd")
    assert_close(arr(prm.u_max), b.const("default_u_max", b.nq), 0, "u_max")
    assert (prm.predictive, prm.filter_a, prm.ts) == (1, 0.0, 5e-4)
    # the triple pole of IV.6 at -50 rad/s: Kp = 3 A w^2, Ki = A w^3 for the same A
    for g in reference:
        assert g.ki / g.kp == pytest.approx(50.0 / 3.0, rel=1e-12)


def test_pid_defaults_enp3dof_joint3_equal_the_thesis_table_4_4(blocks):
    b = blocks("enp3dof")
    prm = b.new("pid_params")
    b.fn("pid_defaults")(prm, 1e-3)
    assert prm.kp[2] == pytest.approx(311.7558, abs=1e-4)
    assert prm.ki[2] == pytest.approx(5.1959e3, rel=1e-4)
    assert prm.kd[2] == pytest.approx(6.22, abs=5e-3)


# ----------------------------------------------------------- digital PID


def test_dpid_difference_form_is_iv11(blocks):
    """u(k) = kp e(k) + ki Ts sum e(i) + kd / Ts (e(k) - e(k-1)), e(-1) = 0."""
    b = blocks("enp3dof")
    rng = np.random.default_rng(140)
    kp, ki, kd = rng.uniform(10, 500, 3), rng.uniform(100, 5000, 3), rng.uniform(1, 30, 3)
    ts = 1e-3
    prm = dpid_params(b, kp, ki, kd, ts, DIFFERENCE)
    st = b.new("dpid_state")
    b.fn("dpid_reset")(st)
    total, previous = np.zeros(3), np.zeros(3)
    for k in range(80):
        e = rng.uniform(-0.01, 0.01, 3)
        total = total + e
        expected = kp * e + ki * ts * total + kd / ts * (e - previous)
        previous = e
        status, u = dpid_step(b, prm, st, e)
        assert status == OK
        assert_close(u, expected, 1e-12, f"sample {k}")
        assert_close(arr(st.sum), total, 1e-14, "sum")


def test_dpid_difference_form_anti_windup(blocks):
    b = blocks("enp3dof")
    prm = dpid_params(b, [100.0] * 3, [1000.0] * 3, [0.0] * 3, 1e-3, DIFFERENCE, u_max=[1.0, 1.0, 0.0])
    st = b.new("dpid_state")
    b.fn("dpid_reset")(st)
    dpid_step(b, prm, st, [1e-3, 1e-3, 1e-3])
    for _ in range(20):
        status, u = dpid_step(b, prm, st, [0.5, -0.5, 0.5])
        assert status == SATURATED and list(u[:2]) == [1.0, -1.0]
    assert_close(arr(st.sum), [1e-3, 1e-3, 1e-3 + 20 * 0.5], 1e-14, "frozen sums (joint 2 unlimited)")
    st.sum[0] = 100.0  # ki ts sum = 100 >> u_max
    status, u = dpid_step(b, prm, st, [-0.001, 0, 0])
    assert status == SATURATED and u[0] == 1.0 and st.sum[0] == pytest.approx(100.0 - 0.001, rel=1e-14)


def test_tustin_coefficients_are_the_bilinear_substitution(blocks):
    """IV.14..IV.17: kp + ki/s + kd s with s = 2/Ts (z-1)/(z+1) is exactly (b0 z^2 + b1 z + b2)/(z^2 - 1)."""
    b = blocks("enp3dof")
    kp, ki, kd, T, z = sp.symbols("k_p k_i k_d T_s z", positive=True)
    s = 2 / T * (z - 1) / (z + 1)
    controller = kp + ki / s + kd * s
    numerator = sp.cancel(sp.together(controller * (z**2 - 1)))
    poly = sp.Poly(numerator, z)
    assert poly.degree() == 2
    b0, b1, b2 = poly.all_coeffs()
    assert sp.cancel(controller - (b0 * z**2 + b1 * z + b2) / (z**2 - 1)) == 0
    # the thesis' IV.17 is this expansion
    thesis = (kp + ki * T / 2 + 2 * kd / T, ki * T - 4 * kd / T, -kp + ki * T / 2 + 2 * kd / T)
    assert all(sp.simplify(x - y) == 0 for x, y in zip((b0, b1, b2), thesis))
    exact = sp.lambdify((kp, ki, kd, T), (b0, b1, b2))
    rng = np.random.default_rng(141)
    cases = [(1666.0, 27767.0, 33.3, 1e-3), (1.0, 1000.0, 0.0, 1e-4), (0.0, 0.0, 2.0, 0.5)]
    cases += [tuple(rng.uniform([0, 0, 0, 1e-4], [2000, 3e4, 50, 0.1])) for _ in range(30)]
    for case in cases:
        out = dvec(None, 3)
        b.fn("tustin_pid_coefficients")(*case, out)
        assert_close(arr(out), exact(*case), 1e-14, f"coefficients at {case}")
    # one exact rational case: the double result rounds the exact coefficients
    case = (sp.Rational(3, 2), sp.Rational(7, 4), sp.Rational(1, 8), sp.Rational(1, 1024))
    out = dvec(None, 3)
    b.fn("tustin_pid_coefficients")(*map(float, case), out)
    values = [float(c.subs(dict(zip((kp, ki, kd, T), case)))) for c in (b0, b1, b2)]
    assert arr(out).tolist() == pytest.approx(values, rel=4e-16)


def test_tustin_pi_equals_python_control_c2d(blocks):
    """The PI part (kd = 0) equals MATLAB-style c2d(tf([kp ki], [1 0]), Ts, 'tustin') (IV.8.7.1)."""
    import control  # python-control

    b = blocks("enp3dof")
    rng = np.random.default_rng(142)
    cases = [(1.0, 1000.0, 1e-4), (311.7558, 5195.9, 1e-3)]  # the thesis' inner PI, joint 3's outer gains
    cases += [tuple(rng.uniform([0.1, 1.0, 1e-4], [2000.0, 3e4, 1e-2])) for _ in range(10)]
    for kp, ki, ts in cases:
        discrete = control.c2d(control.tf([kp, ki], [1.0, 0.0]), ts, "tustin")
        num = np.asarray(discrete.num[0][0], dtype=float)
        den = np.asarray(discrete.den[0][0], dtype=float)
        num, den = num / den[0], den / den[0]
        out = dvec(None, 3)
        b.fn("tustin_pid_coefficients")(kp, ki, 0.0, ts, out)
        # (b0 z^2 + b1 z + b2) / (z^2 - 1) == num / den with the common factor (z + 1)
        assert_close(den, [1.0, -1.0], 1e-15, "c2d denominator")
        assert_close(arr(out), np.polymul(num, [1.0, 1.0]), 1e-13, f"PI kp={kp} ki={ki} ts={ts}")


def test_tustin_recurrence_matches_lfilter(blocks):
    """u(k) = u(k-2) + b0 e(k) + b1 e(k-1) + b2 e(k-2) is the filter (b0, b1, b2) / (1, 0, -1)."""
    b = blocks("enp3dof")
    rng = np.random.default_rng(143)
    kp, ki, kd = np.array([1666.0, 1150.5, 311.76]), np.array([27767.0, 19175.0, 5195.9]), np.array([33.3, 23.0, 6.22])
    ts = 1e-3
    prm = dpid_params(b, kp, ki, kd, ts, TUSTIN)
    st = b.new("dpid_state")
    b.fn("dpid_reset")(st)
    errors = rng.normal(0.0, 1e-3, (400, 3))
    outputs = np.array([dpid_step(b, prm, st, e)[1] for e in errors])
    for i in range(3):
        expected = scipy.signal.lfilter(tustin(kp[i], ki[i], kd[i], ts), [1.0, 0.0, -1.0], errors[:, i])
        assert_close(outputs[:, i], expected, 1e-10, f"joint {i}")
    assert_close([st.e1[0], st.e2[0], st.u1[0], st.u2[0]],
                 [errors[-1, 0], errors[-2, 0], outputs[-1, 0], outputs[-2, 0]], 0, "history")


def test_tustin_history_holds_the_clipped_output(blocks):
    b = blocks("enp3dof")
    rng = np.random.default_rng(144)
    kp, ki, kd, ts = np.array([100.0] * 3), np.array([1000.0] * 3), np.array([0.5] * 3), 1e-3
    u_max = np.array([2.0, 0.5, 0.0])
    prm = dpid_params(b, kp, ki, kd, ts, TUSTIN, u_max=u_max)
    st = b.new("dpid_state")
    b.fn("dpid_reset")(st)
    coef = tustin(100.0, 1000.0, 0.5, ts)
    e1 = e2 = u1 = u2 = np.zeros(3)
    saturated = 0
    for _ in range(200):
        e = rng.normal(0.0, 0.01, 3)
        raw = u2 + coef[0] * e + coef[1] * e1 + coef[2] * e2
        expected = np.array([clip(raw[i], u_max[i]) for i in range(3)])
        status, u = dpid_step(b, prm, st, e)
        assert_close(u, expected, 1e-12, "clipped recurrence")
        clipped = bool(np.any((u_max > 0) & (np.abs(raw) > u_max)))
        assert status == (SATURATED if clipped else OK)
        saturated += clipped
        e2, e1, u2, u1 = e1, e, u1, expected
        assert_close(arr(st.u1), u1, 0, "stored output is the clipped one")
    assert 0 < saturated < 200


@pytest.mark.parametrize("form", [DIFFERENCE, TUSTIN])
@pytest.mark.parametrize("ts", [0.0, -1e-3, math.nan, math.inf])
def test_dpid_rejects_an_unusable_sample_time(blocks, form, ts):
    """A zero/negative/non-finite Ts (e.g. a zero-initialised struct) gives BAD_TIMING and u = 0, never inf/NaN."""
    b = blocks("enp3dof")
    prm = dpid_params(b, [100.0] * 3, [1000.0] * 3, [1.0, 0.0, 1.0], ts, form)
    st = b.new("dpid_state")
    b.fn("dpid_reset")(st)
    status, u = dpid_step(b, prm, st, [0.01, -0.02, 0.0])
    assert status == BAD_TIMING
    assert list(u) == [0.0, 0.0, 0.0]
    assert all(v == 0.0 for name in ("e1", "e2", "u1", "u2", "sum") for v in getattr(st, name))


@pytest.mark.parametrize("ts", [0.0, -1e-3, math.nan, math.inf])
def test_pd_pid_and_cascade_reject_an_unusable_sample_time(blocks, ts):
    b = blocks("enp3dof")
    v = [np.array([0.5, 0.5, 0.5]), np.array([0.1, -0.2, 0.3]), np.zeros(3), np.array([0.1, -0.2, 0.3])]
    # PD: ts matters only for the derivative filter
    pd = pd_params(b, [100.0] * 3, [5.0] * 3, filter_a=50.0, ts=ts)
    st = b.new("pd_state")
    b.fn("pd_reset")(st)
    status, u = step(b, "pd", pd, st, *v)
    assert status == BAD_TIMING and list(u) == [0.0] * 3 and st.started == 0
    pd.filter_a = 0.0
    status, u = step(b, "pd", pd, st, *v)
    assert status == OK and np.all(np.isfinite(u)) and np.any(u)
    pid = pid_params(b, [100.0] * 3, [1000.0] * 3, [5.0] * 3, ts=ts)
    st = b.new("pid_state")
    b.fn("pid_reset")(st)
    status, u = step(b, "pid", pid, st, *v)
    assert status == BAD_TIMING and list(u) == [0.0] * 3 and list(st.integral) == [0.0] * 3
    cascade = b.new("cascade_params")
    b.fn("cascade_defaults")(cascade)
    cascade.outer.ts = ts
    cst = b.new("cascade_state")
    b.fn("cascade_reset")(cst)
    cst.i_ref[:] = [1.0, 1.0, 1.0]
    assert b.fn("cascade_outer_step")(cascade, cst, dvec([0.01, 0.01, 0.01])) == BAD_TIMING
    assert list(cst.i_ref) == [0.0] * 3
    cascade.outer.ts, cascade.ts_inner = 1e-3, ts
    voltage = dvec([7.0, 7.0, 7.0])
    assert b.fn("cascade_inner_step")(cascade, cst, dvec([0.1, 0.1, 0.1]), voltage) == BAD_TIMING
    assert list(voltage) == [0.0] * 3 and list(cst.integral) == [0.0] * 3
