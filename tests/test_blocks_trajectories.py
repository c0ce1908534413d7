"""Joint-space trajectory blocks against their defining equations (thesis
I.4.1, I-68 to I-70): quintic (the 6x6 boundary system, minimum jerk), 4th-order
+ line blend (boundary values, continuity, the line through the delta
points, monotonicity, bad timing), joint trajectories (one blend per joint)
and via points (continuous motion through every via point).

References are numpy and finite differences, independent of the C.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from .blockhelpers import ROBOTS, OK, BAD_INPUT, BAD_TIMING, THESIS_TIMINGS, assert_close, joint_box
from .cblocks import arr, dvec


# ---------------------------------------------------------------- quintic


def quintic_system(tf: float) -> np.ndarray:
    t = tf
    return np.array([
        [1, 0, 0, 0, 0, 0],
        [0, 1, 0, 0, 0, 0],
        [0, 0, 2, 0, 0, 0],
        [1, t, t**2, t**3, t**4, t**5],
        [0, 1, 2 * t, 3 * t**2, 4 * t**3, 5 * t**4],
        [0, 0, 2, 6 * t, 12 * t**2, 20 * t**3],
    ], dtype=float)


def test_quintic_coefficients_solve_the_boundary_system(blocks):
    """I-68/I-69: the six coefficients are the solution of the 6x6 boundary-condition system."""
    b = blocks("enp3dof")
    rng = np.random.default_rng(101)
    for _ in range(60):
        x0, v0, a0, xf, vf, af = rng.uniform(-2, 2, 6)
        tf = float(rng.uniform(0.05, 5.0))
        c = b.quintic(x0, v0, a0, xf, vf, af, tf)
        ref = np.linalg.solve(quintic_system(tf), [x0, v0, a0, xf, vf, af])
        powers = tf ** np.arange(6)  # compare c_k tf^k: the terms at t = tf
        assert_close(c * powers, ref * powers, 1e-11, f"quintic tf={tf}")
        # and the boundary values themselves, through polynomial_eval
        assert_close(b.poly_eval(c, 0.0), [x0, v0, a0], 1e-14, "at 0")
        assert_close(b.poly_eval(c, tf), [xf, vf, af], 1e-9, "at tf")


def test_quintic_with_rest_boundaries_is_the_classic_minimum_jerk_profile(blocks):
    b = blocks("enp3dof")
    c = b.quintic(1.0, 0.0, 0.0, 3.0, 0.0, 0.0, 2.0)
    # x = x0 + (xf - x0) (10 s^3 - 15 s^4 + 6 s^5), s = t / tf
    assert_close(c, [1.0, 0.0, 0.0, 2.0 * 10 / 8, -2.0 * 15 / 16, 2.0 * 6 / 32], 1e-15, "coefficients")


def test_polynomial_eval_matches_numpy_and_finite_differences(blocks):
    b = blocks("enp3dof")
    rng = np.random.default_rng(102)
    P = np.polynomial.polynomial
    h = 1e-4
    for _ in range(50):
        c = rng.uniform(-3, 3, 6)
        t = float(rng.uniform(-2, 2))
        x, v, a = b.poly_eval(c, t)
        scale = np.sum(np.abs(c)) * 2.0**5 * 20
        assert abs(x - P.polyval(t, c)) <= 1e-14 * scale
        assert abs(v - P.polyval(t, P.polyder(c))) <= 1e-14 * scale
        assert abs(a - P.polyval(t, P.polyder(c, 2))) <= 1e-14 * scale
        xp, vp, _ = b.poly_eval(c, t + h)
        xm, vm, _ = b.poly_eval(c, t - h)
        assert abs((xp - xm) / (2 * h) - v) <= 1e-6 * scale
        assert abs((vp - vm) / (2 * h) - a) <= 1e-6 * scale


# ------------------------------------------------------------------ blend


def blend_cases(rng):
    cases = [(0.3, 1.2), (1.0, -0.5), (0.7, 0.7), (-2.0, 3.0)]
    cases += [tuple(rng.uniform(-3, 3, 2)) for _ in range(4)]
    return cases


@pytest.mark.parametrize("tf,delta", THESIS_TIMINGS + [(1.0, 0.25), (2.3, 0.4)])
def test_blend_boundary_values_and_hold(blocks, tf, delta):
    b = blocks("enp3dof")
    for x0, xf in blend_cases(np.random.default_rng(103)):
        status, bl = b.blend(x0, xf, tf, delta)
        assert status == OK
        assert (bl.x0, bl.xf, bl.tf, bl.delta) == (x0, xf, tf, delta)
        assert_close(b.blend_eval(bl, 0.0), [x0, 0, 0], 1e-15, "t = 0")
        assert_close(b.blend_eval(bl, tf), [xf, 0, 0], 1e-15, "t = tf")
        for t in (-10.0, -1e-9, 0.0):
            assert b.blend_eval(bl, t) == (x0, 0.0, 0.0)
        for t in (tf, tf + 1e-9, tf + 10.0):
            assert b.blend_eval(bl, t) == (xf, 0.0, 0.0)
        # just inside the motion, the hold values are approached continuously
        assert_close(b.blend_eval(bl, 1e-7)[:2], [x0, 0.0], 1e-9, "t -> 0+")
        assert_close(b.blend_eval(bl, tf - 1e-7)[:2], [xf, 0.0], 1e-9, "t -> tf-")


@pytest.mark.parametrize("tf,delta", THESIS_TIMINGS + [(1.0, 0.25), (2.3, 0.4)])
def test_blend_is_continuous_at_the_junctions(blocks, tf, delta):
    """Position, velocity and acceleration agree at t = 2 delta and tf - 2 delta."""
    b = blocks("enp3dof")
    for x0, xf in blend_cases(np.random.default_rng(104)):
        _, bl = b.blend(x0, xf, tf, delta)
        V = (xf - x0) / (tf - 2 * delta)
        start, end = arr(bl.start), arr(bl.end)
        T = 2 * delta
        dims = np.array([1.0, T, T * T])  # compare x, v T, a T^2: all in position units

        def at(c, t):
            return np.array(b.poly_eval(c, t)) * dims

        # the blend polynomials, evaluated at their own ends, meet the line exactly
        assert_close(at(start, T), np.array([x0 + V * delta, V, 0.0]) * dims, 1e-13, "start blend at 2 delta")
        assert_close(at(end, 0.0), np.array([xf - V * delta, V, 0.0]) * dims, 1e-13, "end blend at 0")
        assert_close(at(end, T), np.array([xf, 0.0, 0.0]) * dims, 1e-13, "end blend at 2 delta")
        for tj in (2 * delta, tf - 2 * delta):
            left, right = b.blend_eval(bl, tj - 1e-9), b.blend_eval(bl, tj + 1e-9)
            jerk = 6 * max(abs(start[3]), abs(end[3])) + 24 * 2 * delta * max(abs(start[4]), abs(end[4]))
            assert abs(left[0] - right[0]) <= 2e-9 * abs(V) + 1e-14
            assert abs(left[1] - right[1]) <= 2e-9 * jerk * 2 * delta + 1e-12
            assert abs(left[2] - right[2]) <= 2e-9 * jerk + 1e-9
        # no jump anywhere: sampled increments bounded by the largest rate
        ts = np.linspace(-0.1, tf + 0.1, 4001)
        samples = np.array([b.blend_eval(bl, t) for t in ts])
        dt = ts[1] - ts[0]
        for k in range(2):
            rate = np.max(np.abs(samples[:, k + 1]))
            assert np.max(np.abs(np.diff(samples[:, k]))) <= rate * dt * 1.001 + 1e-12


@pytest.mark.parametrize("tf,delta", THESIS_TIMINGS + [(2.3, 0.4)])
def test_blend_line_passes_through_the_delta_points(blocks, tf, delta):
    """I.4.1 B: the straight line goes through (delta, x0) and (tf - delta, xf)."""
    b = blocks("enp3dof")
    for x0, xf in blend_cases(np.random.default_rng(105)):
        _, bl = b.blend(x0, xf, tf, delta)
        t1, t2 = 2 * delta + 0.3 * (tf - 4 * delta), 2 * delta + 0.8 * (tf - 4 * delta)
        (x1, v1, a1), (x2, v2, a2) = b.blend_eval(bl, t1), b.blend_eval(bl, t2)
        slope = (x2 - x1) / (t2 - t1)
        assert_close([x1 + slope * (delta - t1), x1 + slope * (tf - delta - t1)], [x0, xf], 1e-12, "line ends")
        assert_close([v1, v2, slope, bl.velocity], [(xf - x0) / (tf - 2 * delta)] * 4, 1e-12, "line velocity")
        assert (a1, a2) == (0.0, 0.0)


@pytest.mark.parametrize("tf,delta", THESIS_TIMINGS + [(1.0, 0.25)])
def test_blend_polynomials_are_fourth_order(blocks, tf, delta):
    """I-70 holds at both blends, so a5 = 0; the blend is the 4th-order polynomial built here."""
    b = blocks("enp3dof")
    for x0, xf in blend_cases(np.random.default_rng(106)):
        _, bl = b.blend(x0, xf, tf, delta)
        V, T = (xf - x0) / (tf - 2 * delta), 2 * delta
        scale = abs(x0) + abs(xf) + abs(V) * T
        for name, c in (("start", arr(bl.start)), ("end", arr(bl.end))):
            assert abs(c[5]) * T**5 <= 1e-13 * max(scale, 1.0), f"{name}: c5 = {c[5]}"
        # independent construction: degree 4, x(0)=x0, v(0)=a(0)=0, v(T)=V, a(T)=0
        system = np.array([[1, 0, 0, 0, 0], [0, 1, 0, 0, 0], [0, 0, 2, 0, 0],
                           [0, 1, 2 * T, 3 * T**2, 4 * T**3], [0, 0, 2, 6 * T, 12 * T**2]], dtype=float)
        c4 = np.linalg.solve(system, [x0, 0, 0, V, 0])
        assert_close(np.polynomial.polynomial.polyval(T, c4), x0 + V * delta, 1e-12, "I-70 consistency")
        powers = T ** np.arange(5)
        assert_close(arr(bl.start)[:5] * powers, c4 * powers, 1e-11, "start blend")
        for t in np.linspace(0, tf, 37):
            x, v, a = b.blend_eval(bl, t)
            if t < T:
                P = np.polynomial.polynomial
                assert_close([x, v, a], [P.polyval(t, c4), P.polyval(t, P.polyder(c4)),
                                         P.polyval(t, P.polyder(c4, 2))], 1e-11, f"t={t}")


@pytest.mark.parametrize("tf,delta", THESIS_TIMINGS)
def test_blend_is_monotonic_without_overshoot(blocks, tf, delta):
    b = blocks("enp3dof")
    for x0, xf in blend_cases(np.random.default_rng(107)):
        _, bl = b.blend(x0, xf, tf, delta)
        for t in np.linspace(0, tf, 701):
            x, v, _ = b.blend_eval(bl, t)
            assert v * (xf - x0) >= -1e-15
            assert min(x0, xf) - 1e-12 <= x <= max(x0, xf) + 1e-12


def test_blend_with_four_delta_equal_to_tf_has_no_line(blocks):
    b = blocks("enp3dof")
    status, bl = b.blend(0.2, 1.0, 1.0, 0.25)
    assert status == OK
    assert_close(b.blend_eval(bl, 0.5 - 1e-10), b.blend_eval(bl, 0.5 + 1e-10), 1e-8, "junction at tf/2")
    assert_close(b.blend_eval(bl, 0.5), [0.6, 1.6, 0.0], 1e-12, "mid point")
    assert_close(b.blend_eval(bl, 1.0), [1.0, 0.0, 0.0], 1e-15, "end")


@pytest.mark.parametrize("tf,delta", [
    (1.0, 0.26),             # 4 delta > tf
    (0.7, 0.2),
    (0.0, 0.1), (-1.0, 0.1),  # non-positive duration
    (1.0, 0.0), (1.0, -0.1),  # non-positive blend
    (math.nan, 0.1), (1.0, math.nan), (math.inf, 0.1), (1.0, math.inf),
])
def test_blend_rejects_bad_timing(blocks, tf, delta):
    b = blocks("enp3dof")
    status, _ = b.blend(0.0, 1.0, tf, delta)
    assert status == BAD_TIMING


@pytest.mark.parametrize("x0,xf", [(math.nan, 1.0), (0.0, math.inf), (-math.inf, 0.0)])
def test_blend_rejects_non_finite_positions(blocks, x0, xf):
    b = blocks("enp3dof")
    status, _ = b.blend(x0, xf, 3.0, 0.25)
    assert status in (BAD_TIMING, BAD_INPUT)


# ---------------------------------------------------- joint trajectories


@pytest.mark.parametrize("robot", ROBOTS)
def test_joint_trajectory_is_one_blend_per_joint_from_t0(blocks, robot):
    b = blocks(robot)
    rng = np.random.default_rng(110)
    lower, upper = joint_box(b, 0.05)
    q_start, q_goal = rng.uniform(lower, upper), rng.uniform(lower, upper)
    tf, delta, t0 = 0.7, 0.125, 1.25
    tr = b.new("joint_traj")
    assert b.fn("joint_traj_start")(tr, t0, dvec(q_start), dvec(q_goal), tf, delta) == OK
    assert tr.status == OK and tr.t0 == t0
    for t in (0.0, t0 - 0.1, t0):
        qd, dqd, ddqd = b.joint_eval("joint_traj", tr, t)
        assert_close(qd, q_start, 0, "hold before t0")
        assert not np.any(dqd) and not np.any(ddqd)
    for t in (t0 + tf, t0 + tf + 5.0):
        qd, dqd, ddqd = b.joint_eval("joint_traj", tr, t)
        assert_close(qd, q_goal, 0, "hold after t0 + tf")
        assert not np.any(dqd) and not np.any(ddqd)
    for t in np.linspace(t0, t0 + tf, 23):
        qd, dqd, ddqd = b.joint_eval("joint_traj", tr, t)
        for i in range(b.nq):
            _, bl = b.blend(q_start[i], q_goal[i], tf, delta)
            assert_close([qd[i], dqd[i], ddqd[i]], b.blend_eval(bl, t - t0), 1e-12, f"joint {i}")


def test_joint_trajectory_reports_bad_timing(blocks):
    b = blocks("enp3dof")
    tr = b.new("joint_traj")
    assert b.fn("joint_traj_start")(tr, 0.0, dvec([0, 0, 0]), dvec([1, 1, 1]), 0.7, 0.2) == BAD_TIMING
    assert tr.status == BAD_TIMING
    assert b.fn("joint_traj_start")(tr, 0.0, dvec([0, 0, 0]), dvec([1, 1, 1]), 0.7, 0.125) == OK
    assert tr.status == OK
    assert b.fn("joint_traj_start")(tr, 0.0, dvec([0, 0, 0]), dvec([1, math.nan, 1]), 0.7, 0.125) != OK
    assert tr.status != OK


def test_failed_joint_trajectory_start_keeps_the_motion(blocks):
    """All joints or none: a start that fails at the second or third joint
    leaves the running motion byte for byte (before, the joints ahead of
    the bad one were already re-planned: a half-initialised motion)."""
    import ctypes

    b = blocks("enp3dof")
    tr = b.new("joint_traj")
    assert b.fn("joint_traj_start")(tr, 0.5, dvec([0.1, 0.2, 0.3]), dvec([1.0, -1.0, 0.5]), 2.0, 0.25) == OK
    before = ctypes.string_at(ctypes.addressof(tr), ctypes.sizeof(tr))[:ctypes.sizeof(tr) - 8]
    for goal in ([-2.0, math.nan, 0.0], [-2.0, 3.0, math.inf]):
        assert b.fn("joint_traj_start")(tr, 3.0, dvec([1.0, -1.0, 0.5]), dvec(goal), 2.0, 0.25) == BAD_INPUT
        assert tr.status == BAD_INPUT
        after = ctypes.string_at(ctypes.addressof(tr), ctypes.sizeof(tr))[:ctypes.sizeof(tr) - 8]
        assert after == before  # the blends and t0 (the status and padding excepted)
    assert b.fn("joint_traj_start")(tr, 3.0, dvec([1.0, -1.0, 0.5]), dvec([0, 0, 0]), 0.7, 0.2) == BAD_TIMING
    assert ctypes.string_at(ctypes.addressof(tr), ctypes.sizeof(tr))[:ctypes.sizeof(tr) - 8] == before


# ------------------------------------------------------------ via points


def via_velocities(times, q):
    """The average-slope rule: mean of the adjacent slopes, 0 where the slope changes sign; 0 at the ends."""
    vel = np.zeros_like(q)
    for k in range(1, len(times) - 1):
        before = (q[k] - q[k - 1]) / (times[k] - times[k - 1])
        after = (q[k + 1] - q[k]) / (times[k + 1] - times[k])
        vel[k] = np.where(before * after > 0, 0.5 * (before + after), 0.0)
    return vel


def start_via(b, t0, times, q, count=None):
    tr = b.new("via_traj")
    count = len(times) if count is None else count
    status = b.fn("via_traj_start")(tr, t0, count, dvec(times), dvec(np.asarray(q).reshape(-1)))
    return status, tr


@pytest.mark.parametrize("robot", ROBOTS)
def test_via_points_are_passed_with_continuous_motion(blocks, robot):
    b = blocks(robot)
    rng = np.random.default_rng(111)
    count = 7
    times = 0.2 + np.concatenate([[0.0], np.cumsum(rng.uniform(0.3, 1.0, count - 1))])
    q = rng.uniform(-1, 1, (count, b.nq))
    q[2, 0] = q[1, 0] + 0.3  # joint 0 rises through points 1..3: an averaged velocity
    q[3, 0] = q[2, 0] + 0.4
    t0 = 0.7
    status, tr = start_via(b, t0, times, q)
    assert status == OK and tr.count == count and tr.t0 == t0
    vel = via_velocities(times, q)
    assert np.count_nonzero(vel[1:-1] == 0) > 0 and np.count_nonzero(vel[1:-1]) > 0  # both rules are exercised
    for k in range(count):
        qd, dqd, ddqd = b.joint_eval("via_traj", tr, t0 + times[k])
        assert_close(qd, q[k], 1e-12, f"position at via point {k}")
        assert_close(dqd, vel[k], 1e-10, f"velocity at via point {k}")
        assert_close(ddqd, np.zeros(b.nq), 1e-9, f"acceleration at via point {k}")
    coeffs = np.array(tr.c)[: count - 1]  # [segment][joint][6]
    for k in range(1, count - 1):
        duration = times[k] - times[k - 1]
        for i in range(b.nq):
            left = b.poly_eval(coeffs[k - 1, i], duration)
            right = b.poly_eval(coeffs[k, i], 0.0)
            assert_close(left, right, 1e-10, f"segment junction {k}, joint {i}")
        before = b.joint_eval("via_traj", tr, t0 + times[k] - 1e-9)
        after = b.joint_eval("via_traj", tr, t0 + times[k] + 1e-9)
        for x, y, what in zip(before, after, ("q", "dq", "ddq")):
            assert_close(x, y, 1e-5, f"{what} across via point {k}")
    # hold before the first and after the last point
    for t in (0.0, t0 + times[0] - 0.5):
        qd, dqd, ddqd = b.joint_eval("via_traj", tr, t)
        assert_close(qd, q[0], 0, "before")
        assert not np.any(dqd) and not np.any(ddqd)
    for t in (t0 + times[-1], t0 + times[-1] + 3):
        qd, dqd, ddqd = b.joint_eval("via_traj", tr, t)
        assert_close(qd, q[-1], 1e-12, "after")
        assert_close(np.concatenate([dqd, ddqd]), np.zeros(2 * b.nq), 1e-9, "at rest after")


def test_via_velocity_is_zero_where_the_slope_changes_sign(blocks):
    b = blocks("enp3dof")
    times = [0.0, 1.0, 2.0, 3.0, 4.0]
    q = np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.5, 2.0, 1.0], [1.5, 3.0, 0.0], [1.5, 2.0, -1.0]])
    _, tr = start_via(b, 0.0, times, q)
    # slopes per joint: 0: +1, -0.5, +1, 0 (sign changes / a flat piece: 0 at every inner point);
    # 1: +1, +1, +1, -1 (averages 1, 1, then 0); 2: +1, 0, -1, -1 (0, 0, then the average -1)
    expected = [[0, 0, 0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [0, 0, 0]]
    for k, t in enumerate(times):
        _, dqd, _ = b.joint_eval("via_traj", tr, t)
        assert_close(dqd, expected[k], 1e-12, f"velocity at t={t}")


def test_via_trajectory_with_max_via_points(blocks):
    b = blocks("enp3dof")
    n = b.max_via
    times = np.linspace(0.0, 3.0, n)
    q = np.sin(np.outer(times, [1.0, 2.0, 3.0]))
    status, tr = start_via(b, 0.0, times, q)
    assert status == OK and tr.count == n
    for k in range(n):
        assert_close(b.joint_eval("via_traj", tr, times[k])[0], q[k], 1e-12, f"point {k}")


@pytest.mark.parametrize("case,expected", [
    ("one point", BAD_INPUT), ("zero points", BAD_INPUT), ("negative count", BAD_INPUT),
    ("too many points", BAD_INPUT), ("equal times", BAD_TIMING), ("decreasing times", BAD_TIMING),
    ("nan time", BAD_TIMING), ("infinite last time", BAD_TIMING), ("nan position", BAD_INPUT),
    ("infinite position", BAD_INPUT),
])
def test_via_trajectory_rejects_bad_input(blocks, case, expected):
    b = blocks("enp3dof")
    n = b.max_via + 1
    times = np.linspace(0.0, 1.0, n)
    q = np.zeros((n, b.nq))
    count = 3
    if case == "one point":
        count = 1
    elif case == "zero points":
        count = 0
    elif case == "negative count":
        count = -2
    elif case == "too many points":
        count = n
    elif case == "equal times":
        times[2] = times[1]
    elif case == "decreasing times":
        times[2] = times[0] - 0.1
    elif case == "nan time":
        times[1] = math.nan
    elif case == "infinite last time":
        times[count - 1] = math.inf
    elif case == "nan position":
        q[1, 2] = math.nan
    elif case == "infinite position":
        q[2, 0] = math.inf
    status, _ = start_via(b, 0.0, times, q, count)
    assert status == expected
