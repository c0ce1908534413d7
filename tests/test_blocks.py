"""The generated controller and trajectory blocks (generated/<robot>/<robot>_blocks.c),
compiled with the strict flags and called through ctypes, against their
defining equations (thesis I.4.1, I-68..I-70, I-76, I-80..I-86, IV.4..IV.17):

* layout: the ctypes mirrors of tests/cblocks.py equal the C structs
  (sizeof and offsetof of every field, with every compiler);
* trajectories: quintic (6x6 boundary system), 4th-order + line blend,
  joint, via-point, free (IK at both ends) and imposed (line, circle);
* controllers: PD, PID (conditional integration), digital PID (IV.11,
  Tustin IV.17 against sympy, python-control and scipy), computed torque in
  joint and task space (closed loop through the forward dynamics), cascade.

References are independent of the C: numpy/scipy/sympy/python-control and
NumericModel (the Python lambdified model), or for puma560 (whose symbolic
derivation is slow) the model's C kernels, which tests/test_codegen.py checks
against NumericModel and Pinocchio.
"""

from __future__ import annotations

import ctypes
import math
import re
import subprocess

import numpy as np
import pytest
import scipy.signal
import sympy as sp

from generator.describe.description import load_description
from generator.control.gains import controller_gains
from generator.derive.model import NumericModel, derive_model

from .cblocks import GENERATED, CompiledBlocks, arr, dvec, layout_entries, layout_probe_source
from .ckernels import ROOT, STRICT, compile_library, compilers

ROBOTS = ("enp3dof", "planar2r", "scara", "puma560")
SYMBOLIC = ("enp3dof", "planar2r", "scara")  # robots whose NumericModel is cheap to derive
EXPECTED_NTP = {"enp3dof": 3, "planar2r": 2, "scara": 3, "puma560": 3}

OK, SINGULAR, UNREACHABLE, BAD_INPUT = 0, 1, 2, 6
SATURATED, DAMPED, BAD_TIMING = 16, 17, 18
DIFFERENCE, TUSTIN = 0, 1
PATH_LINE, PATH_CIRCLE = 0, 1

THESIS_TIMINGS = [(3.0, 0.25), (0.7, 0.05), (0.7, 0.125)]  # IV.5.1.1, IV.5.2.1, IV.6
THESIS_START = (0.2, 0.4, 0.7)
THESIS_SHORT_END = (0.4, 0.2, 1.0)
THESIS_FREE_LONG_END = (-0.4, -0.1, 1.0)
THESIS_IMPOSED_LONG_END = (-0.5, 0.1, 0.7)
# enp3dof drive (Table 4.2 and the current limit of IV.5.1.1)
ENP_GR, ENP_KT, ENP_IMAX, ENP_VMAX = 65.5, 0.0458, 1.5, 18.0


# ------------------------------------------------------------------ fixtures


@pytest.fixture(scope="module")
def build(tmp_path_factory):
    return tmp_path_factory.mktemp("cblocks")


@pytest.fixture(scope="module")
def blocks(build):
    """``blocks(robot, compiler="gcc")``: the compiled blocks of a robot, built once."""
    cache = {}

    def get(robot: str, compiler: str = "gcc") -> CompiledBlocks:
        if (robot, compiler) not in cache:
            cache[robot, compiler] = CompiledBlocks(robot, build, compiler)
        return cache[robot, compiler]

    return get


@pytest.fixture(scope="module")
def reference():
    """``reference(robot)``: (RobotModel with dynamics, NumericModel), derived once."""
    cache = {}

    def get(robot: str):
        if robot not in cache:
            model = derive_model(load_description(ROOT / "robots" / f"{robot}.yaml"))
            cache[robot] = (model, NumericModel(model))
        return cache[robot]

    return get


@pytest.fixture(scope="module")
def gains(reference):
    """``gains(robot, controller)``: generator.control.gains.controller_gains(model, controller, 50)."""
    cache = {}

    def get(robot: str, controller: str):
        if (robot, controller) not in cache:
            cache[robot, controller] = controller_gains(reference(robot)[0], controller, 50.0)
        return cache[robot, controller]

    return get


# ------------------------------------------------------------------- helpers


def assert_close(ours, ref, tol, what=""):
    """max |ours - ref| <= tol * max(1, max |ref|)."""
    ours, ref = np.asarray(ours, dtype=float), np.asarray(ref, dtype=float)
    assert ours.shape == ref.shape, f"{what}: shape {ours.shape} != {ref.shape}"
    assert np.all(np.isfinite(ours)), f"{what}: non-finite {ours}"
    scale = max(1.0, float(np.max(np.abs(ref))) if ref.size else 1.0)
    error = float(np.max(np.abs(ours - ref))) if ref.size else 0.0
    assert error <= tol * scale, f"{what}: error {error:.3e} > {tol:.1e} x {scale:.3e}\nours={ours}\nref={ref}"


def joint_box(b: CompiledBlocks, margin: float = 0.0):
    lower = np.maximum(b.const("q_lower", b.nq), -np.pi)
    upper = np.minimum(b.const("q_upper", b.nq), np.pi)
    span = upper - lower
    return lower + margin * span, upper - margin * span


def random_states(b: CompiledBlocks, rng, count, w_min=None, margin=0.05):
    """(q, dq) inside the joint limits; with ``w_min`` only where the manipulability exceeds it."""
    lower, upper = joint_box(b, margin)
    states = []
    while len(states) < count:
        q = rng.uniform(lower, upper)
        if w_min is not None and b.manipulability(q) < w_min:
            continue
        states.append((q, rng.uniform(-1.5, 1.5, b.nq)))
    return states


def task_rows(b: CompiledBlocks) -> list[int]:
    return [0, 1] if b.ntp == 2 else [0, 1, 2]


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


def dpid_step(b, prm, st, e):
    u = dvec(None, b.nq)
    status = b.fn("dpid_step")(prm, st, dvec(e), u)
    return status, arr(u)


def clip(value, limit):
    return value if limit <= 0 else min(max(value, -limit), limit)


def tustin(kp, ki, kd, ts):
    """IV.17, written out here (the C is compared to sympy separately)."""
    return np.array([kp + ki * ts / 2 + 2 * kd / ts, ki * ts - 4 * kd / ts, -kp + ki * ts / 2 + 2 * kd / ts])


# --------------------------------------------------------- headers, layout


@pytest.mark.parametrize("robot", ROBOTS)
def test_header_sizes_and_status_codes(blocks, desc, robot):
    b = blocks(robot)
    d = desc(robot)
    assert b.nq == d.dof
    assert b.np == len(d.parameters)
    assert b.ntp == EXPECTED_NTP[robot]
    assert b.max_via == 16
    codes = {name: b.macros[name] for name in ("OK", "SINGULAR", "UNREACHABLE", "LIMITS", "NOT_CONVERGED",
                                               "NOT_POSITIVE", "BAD_INPUT", "SATURATED", "DAMPED", "BAD_TIMING")}
    assert (codes["OK"], codes["UNREACHABLE"], codes["BAD_INPUT"]) == (OK, UNREACHABLE, BAD_INPUT)
    assert (codes["SATURATED"], codes["DAMPED"], codes["BAD_TIMING"]) == (SATURATED, DAMPED, BAD_TIMING)
    assert len(set(codes.values())) == len(codes), codes
    assert (b.macros["DPID_DIFFERENCE"], b.macros["DPID_TUSTIN"]) == (DIFFERENCE, TUSTIN)
    assert (b.macros["PATH_LINE"], b.macros["PATH_CIRCLE"]) == (PATH_LINE, PATH_CIRCLE)


@pytest.mark.parametrize("compiler", compilers())
@pytest.mark.parametrize("robot", ROBOTS)
def test_struct_mirrors_equal_the_c_layout(tmp_path, blocks, robot, compiler):
    """sizeof and offsetof of every field of every block struct, as the compiler lays them out."""
    b = blocks(robot)
    entries = layout_entries(robot, b.S)
    source = tmp_path / "probe.c"
    source.write_text(layout_probe_source(robot, entries))
    lib = ctypes.CDLL(str(compile_library([source], [GENERATED / robot], tmp_path / "probe.so", compiler)))
    count = ctypes.c_size_t.in_dll(lib, "probe_layout_count").value
    assert count == len(entries)
    values = (ctypes.c_size_t * count).in_dll(lib, "probe_layout")
    wrong = [(what, c_value, py_value) for (_, what, py_value), c_value in zip(entries, values)
             if c_value != py_value]
    assert not wrong, wrong


@pytest.mark.parametrize("compiler", compilers())
@pytest.mark.parametrize("robot", ROBOTS)
def test_blocks_compile_strictly_and_export_only_prefixed_symbols(tmp_path, robot, compiler):
    folder = GENERATED / robot
    obj = tmp_path / "blocks.o"
    cmd = [compiler, *STRICT, "-O2", "-c", str(folder / f"{robot}_blocks.c"), "-I", str(folder), "-o", str(obj)]
    result = subprocess.run(cmd, capture_output=True, text=True)
    assert result.returncode == 0 and result.stderr == "", result.stderr
    symbols = subprocess.run(["nm", "-g", "--defined-only", str(obj)], capture_output=True, text=True,
                             check=True).stdout.split()[2::3]
    assert f"{robot}_pd_step" in symbols and f"{robot}_task_traj_step" in symbols
    assert all(s.startswith(f"{robot}_") for s in symbols), symbols
    for path in (folder / f"{robot}_blocks.c", folder / f"{robot}_blocks.h"):
        text = path.read_text()
        includes = set(re.findall(r"#include\s*(\S+)", text))
        assert includes <= {"<math.h>", f'"{robot}_model.h"', f'"{robot}_blocks.h"', '"robogen_numeric.h"'}, includes
        for banned in ("malloc", "free(", "printf", "M_PI"):
            assert banned not in text, f"{banned} in {path.name}"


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


# ------------------------------------------------- computed torque, joints


def ctc_params(b, kp, kd, p=None, u_max=None):
    prm = b.new("ctc_params")
    b.fn("ctc_defaults")(prm)
    prm.kp[:], prm.kd[:] = list(kp), list(kd)
    prm.u_max[:] = list(np.zeros(b.nq) if u_max is None else u_max)
    if p is not None:
        prm.p[:] = list(p)
    return prm


def ctc_joint(b, prm, qd, dqd, ddqd, q, dq):
    tau = dvec(None, b.nq)
    status = b.fn("ctc_joint_step")(prm, dvec(qd), dvec(dqd), dvec(ddqd), dvec(q), dvec(dq), tau)
    return status, arr(tau)


@pytest.mark.parametrize("robot", SYMBOLIC)
def test_ctc_joint_torque_and_closed_loop_against_numeric_model(blocks, reference, robot):
    """I-80/I-81: tau = ID(q, dq, u_q); with the exact model the closed loop accelerates at u_q."""
    b = blocks(robot)
    _, numeric = reference(robot)
    rng = np.random.default_rng(150)
    kp, kd = rng.uniform(100, 3000, b.nq), rng.uniform(10, 120, b.nq)
    prm = ctc_params(b, kp, kd)
    for q, dq in random_states(b, rng, 15):
        qd, dqd, ddqd = q + rng.uniform(-0.1, 0.1, b.nq), rng.uniform(-1, 1, b.nq), rng.uniform(-3, 3, b.nq)
        status, tau = ctc_joint(b, prm, qd, dqd, ddqd, q, dq)
        assert status == OK
        uq = ddqd + kd * (dqd - dq) + kp * (qd - q)
        assert_close(tau, numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=uq).ravel(), 1e-11, "tau")
        assert_close(numeric.evaluate("forward_dynamics", q=q, dq=dq, tau=tau).ravel(), uq, 1e-9, "ddq == u_q")


def test_ctc_joint_closed_loop_puma560(blocks):
    b = blocks("puma560")
    rng = np.random.default_rng(151)
    prm = ctc_params(b, [2500.0] * 6, [100.0] * 6)
    for q, dq in random_states(b, rng, 10):
        qd, dqd, ddqd = q + rng.uniform(-0.1, 0.1, 6), rng.uniform(-1, 1, 6), rng.uniform(-3, 3, 6)
        status, tau = ctc_joint(b, prm, qd, dqd, ddqd, q, dq)
        uq = ddqd + 100.0 * (dqd - dq) + 2500.0 * (qd - q)
        assert status == OK
        assert_close(b.forward_dynamics(q, dq, tau), uq, 1e-9, "ddq == u_q")


def test_ctc_defaults_are_the_thesis_gains(blocks, gains):
    """IV.6: zeta = 1, omega_c = 50 rad/s give Kp = 2500, Kd = 100 (I-82)."""
    b = blocks("enp3dof")
    prm = b.new("ctc_params")
    b.fn("ctc_defaults")(prm)
    assert list(prm.kp) == [2500.0] * 3 and list(prm.kd) == [100.0] * 3
    assert (b.const("default_ctc_kp"), b.const("default_ctc_kd")) == (2500.0, 100.0)
    assert [(g.kp, g.kd) for g in gains("enp3dof", "ctc")] == [(2500.0, 100.0)] * 3
    assert_close(arr(prm.p), b.default_p, 0, "model parameters")
    assert_close(arr(prm.u_max), b.const("default_u_max", 3), 0, "limits")
    task = b.new("ctc_task_params")
    b.fn("ctc_task_defaults")(task)
    assert list(task.kp) == [2500.0] * 3 and list(task.kd) == [100.0] * 3
    assert task.w0 > 0 and task.lambda_max > 0 and task.kd_null == 100.0


def test_ctc_joint_uses_its_own_model_parameters(blocks, reference):
    b = blocks("enp3dof")
    _, numeric = reference("enp3dof")
    rng = np.random.default_rng(152)
    p_ctrl = b.default_p.copy()
    p_ctrl[b.macros["P_M3"]] *= 1.5  # the controller believes in a heavier link 3
    p_ctrl[b.macros["P_M2"]] *= 0.8
    prm = ctc_params(b, [2500.0] * 3, [100.0] * 3, p=p_ctrl)
    for q, dq in random_states(b, rng, 5):
        qd, dqd, ddqd = q + 0.05, rng.uniform(-1, 1, 3), rng.uniform(-3, 3, 3)
        _, tau = ctc_joint(b, prm, qd, dqd, ddqd, q, dq)
        uq = ddqd + 100.0 * (dqd - dq) + 2500.0 * (qd - q)
        assert_close(tau, numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=uq, p=p_ctrl).ravel(), 1e-11, "tau")
        plant = numeric.evaluate("forward_dynamics", q=q, dq=dq, tau=tau).ravel()
        assert np.max(np.abs(plant - uq)) > 1e-3  # model error shows in the plant's acceleration


def test_ctc_joint_saturation(blocks, reference):
    b = blocks("enp3dof")
    _, numeric = reference("enp3dof")
    prm = b.new("ctc_params")
    b.fn("ctc_defaults")(prm)
    u_max = arr(prm.u_max)
    q, dq = np.array([0.3, -0.6, 1.0]), np.array([0.1, 0.2, -0.1])
    qd = q + np.array([0.2, 0.0, -0.0001])
    status, tau = ctc_joint(b, prm, qd, np.zeros(3), np.zeros(3), q, dq)
    raw = numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=2500.0 * (qd - q) - 100.0 * dq).ravel()
    assert status == SATURATED
    assert_close(tau, [clip(raw[i], u_max[i]) for i in range(3)], 1e-11, "clipped tau")
    assert abs(tau[0]) == u_max[0] and abs(raw[2]) < u_max[2]


# ---------------------------------------------------- computed torque, task


def ctc_task(b, prm, rd, drd, ddrd, q, dq):
    tau = dvec(None, b.nq)
    status = b.fn("ctc_task_step")(prm, dvec(rd), dvec(drd), dvec(ddrd), dvec(q), dvec(dq), tau)
    return status, arr(tau)


def task_params(b, kp=None, kd=None, u_max=None, kd_null=None):
    prm = b.new("ctc_task_params")
    b.fn("ctc_task_defaults")(prm)
    if kp is not None:
        prm.kp[:], prm.kd[:] = list(kp), list(kd)
    prm.u_max[:] = list(np.zeros(b.nq) if u_max is None else u_max)
    if kd_null is not None:
        prm.kd_null = kd_null
    return prm


def test_ctc_task_achieves_the_task_acceleration_enp3dof(blocks, reference):
    """I-83..I-86: J_p ddq + (dJ dq)_p = u_r = ddrd + Kd (drd - J dq) + Kp (rd - r), ddq = FD(tau)."""
    b = blocks("enp3dof")
    _, numeric = reference("enp3dof")
    rng = np.random.default_rng(160)
    kp, kd = rng.uniform(500, 3000, 3), rng.uniform(20, 120, 3)
    prm = task_params(b, kp, kd)
    for q, dq in random_states(b, rng, 20, w_min=4 * prm.w0):
        r = numeric.evaluate("position", q=q).ravel()
        jac = numeric.evaluate("jacobian", q=q)[:3]
        jdot = numeric.evaluate("jacobian_dot_dq", q=q, dq=dq).ravel()[:3]
        rd, drd, ddrd = r + rng.uniform(-0.05, 0.05, 3), rng.uniform(-0.5, 0.5, 3), rng.uniform(-2, 2, 3)
        status, tau = ctc_task(b, prm, rd, drd, ddrd, q, dq)
        assert status == OK
        ur = ddrd + kd * (drd - jac @ dq) + kp * (rd - r)
        ddq = numeric.evaluate("forward_dynamics", q=q, dq=dq, tau=tau).ravel()
        assert_close(jac @ ddq + jdot, ur, 1e-8, "task acceleration")


def test_ctc_task_near_a_singularity_is_damped_and_finite(blocks, reference):
    b = blocks("enp3dof")
    _, numeric = reference("enp3dof")
    prm = task_params(b)
    w0, lam = prm.w0, prm.lambda_max
    rng = np.random.default_rng(161)
    for q3 in (0.0, 1e-9, 1e-5, 1e-3, -2e-3):
        q = np.array([0.4, -0.7, q3])
        dq = rng.uniform(-0.5, 0.5, 3)
        r = numeric.evaluate("position", q=q).ravel()
        rd, drd, ddrd = r + np.array([0.01, -0.02, 0.01]), rng.uniform(-0.2, 0.2, 3), rng.uniform(-1, 1, 3)
        status, tau = ctc_task(b, prm, rd, drd, ddrd, q, dq)
        assert status == DAMPED, q3
        assert np.all(np.isfinite(tau))
        # the damped least-squares inverse of the header: lambda^2 = lambda_max^2 (1 - (w/w0)^2)
        jac = numeric.evaluate("jacobian", q=q)[:3]
        w = math.sqrt(max(np.linalg.det(jac @ jac.T), 0.0))
        assert w < w0
        lambda2 = lam**2 * (1 - (w / w0) ** 2)
        jdot = numeric.evaluate("jacobian_dot_dq", q=q, dq=dq).ravel()[:3]
        ur = ddrd + 100.0 * (drd - jac @ dq) + 2500.0 * (rd - r)
        ddq = jac.T @ np.linalg.solve(jac @ jac.T + lambda2 * np.eye(3), ur - jdot)
        assert_close(tau, numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq).ravel(), 1e-8, f"q3={q3}")
    # above w0 the inverse is exact again
    q = np.array([0.4, -0.7, 0.5])
    assert numeric.evaluate("manipulability", q=q)[0, 0] > w0
    assert ctc_task(b, prm, numeric.evaluate("position", q=q).ravel(), [0, 0, 0], [0, 0, 0], q, [0, 0, 0])[0] == OK


def test_ctc_task_status_priorities(blocks):
    """SATURATED at a regular state; DAMPED has priority over SATURATED near a singularity."""
    b = blocks("enp3dof")
    prm = b.new("ctc_task_params")
    b.fn("ctc_task_defaults")(prm)  # hardware limits on
    u_max = arr(prm.u_max)
    q = np.array([0.4, -0.7, 0.8])
    status, tau = ctc_task(b, prm, b.position(q) + 0.1, [0, 0, 0], [0, 0, 0], q, [0, 0, 0])
    assert status == SATURATED and np.all(np.abs(tau) <= u_max) and np.any(np.abs(tau) == u_max)
    q = np.array([0.4, -0.7, 1e-4])
    status, tau = ctc_task(b, prm, b.position(q) + 0.1, [0, 0, 0], [0, 0, 0], q, [0, 0, 0])
    assert status == DAMPED and np.all(np.abs(tau) <= u_max)


@pytest.mark.parametrize("robot", ["planar2r", "scara", "puma560"])
def test_ctc_task_achieves_the_task_acceleration_on_other_robots(blocks, robot):
    """With the model's C kernels as plant: J_p FD(tau) + (dJ dq)_p = u_r; for the redundant arms the
    rest of ddq is the null-space damping (I - J+ J)(-kd_null dq)."""
    b = blocks(robot)
    rows = task_rows(b)
    rng = np.random.default_rng(162)
    kp, kd = rng.uniform(500, 3000, b.ntp), rng.uniform(20, 120, b.ntp)
    for kd_null in (0.0, 100.0, 7.0):
        prm = task_params(b, kp, kd, kd_null=kd_null)
        for q, dq in random_states(b, rng, 8, w_min=4 * prm.w0):
            r = b.position(q)
            jac = b.jacobian(q)[rows]
            jdot = b.jacobian_dot_dq(q, dq)[rows]
            rd, drd, ddrd = r + rng.uniform(-0.05, 0.05, 3), rng.uniform(-0.5, 0.5, 3), rng.uniform(-2, 2, 3)
            status, tau = ctc_task(b, prm, rd, drd, ddrd, q, dq)
            assert status == OK
            ur = ddrd[rows] + kd * (drd[rows] - jac @ dq) + kp * (rd[rows] - r[rows])
            ddq = b.forward_dynamics(q, dq, tau)
            assert_close(jac @ ddq + jdot, ur, 1e-8, f"{robot} task acceleration")
            pinv = np.linalg.pinv(jac)
            null = -kd_null * (np.eye(b.nq) - pinv @ jac) @ dq
            assert_close(ddq, pinv @ (ur - jdot) + null, 1e-7, f"{robot} minimum norm + null-space damping")
            if b.ntp == 2:  # planar: the z entries are not used
                rd2, drd2, ddrd2 = rd.copy(), drd.copy(), ddrd.copy()
                rd2[2], drd2[2], ddrd2[2] = 5.0, -3.0, 7.0
                assert_close(ctc_task(b, prm, rd2, drd2, ddrd2, q, dq)[1], tau, 0, "z ignored")


# ---------------------------------------------------------------- cascade


def test_cascade_defaults_enp3dof(blocks):
    b = blocks("enp3dof")
    prm = b.new("cascade_params")
    b.fn("cascade_defaults")(prm)
    assert_close(arr(prm.outer.kp), b.const("default_pid_kp", 3), 0, "outer kp")
    assert_close(arr(prm.outer.ki), b.const("default_pid_ki", 3), 0, "outer ki")
    assert_close(arr(prm.outer.kd), b.const("default_pid_kd", 3), 0, "outer kd")
    assert (prm.outer.ts, prm.outer.form, prm.ts_inner) == (1e-3, TUSTIN, 1e-4)  # IV.8.7.1
    assert (prm.gain, prm.kp_i, prm.ki_i) == (1.0, 1.0, 1000.0)
    assert list(prm.i_max) == [ENP_IMAX] * 3 and list(prm.v_max) == [ENP_VMAX] * 3
    assert_close(arr(prm.torque_per_amp), [ENP_GR * ENP_KT] * 3, 1e-15, "Gr Kt")


@pytest.mark.parametrize("gain", [1.0, 70.0])
def test_cascade_outer_step_gives_clipped_current_references(blocks, gain):
    """i_ref = gain * torque / (Gr Kt), torque from the outer Tustin PID, clipped to +-i_max."""
    b = blocks("enp3dof")
    prm = b.new("cascade_params")
    b.fn("cascade_defaults")(prm)
    prm.gain = gain
    st = b.new("cascade_state")
    b.fn("cascade_reset")(st)
    reference_pid = b.new("dpid_state")
    b.fn("dpid_reset")(reference_pid)
    rng = np.random.default_rng(170 + int(gain))
    per_amp = ENP_GR * ENP_KT
    clipped_seen = inside_seen = 0
    for k in range(60):
        e = rng.normal(0.0, 2e-5 if k < 30 else 2e-3, 3) / gain
        status = b.fn("cascade_outer_step")(prm, st, dvec(e))
        outer_status, torque = dpid_step(b, prm.outer, reference_pid, e)
        amps = gain * torque / per_amp
        expected = np.clip(amps, -ENP_IMAX, ENP_IMAX)
        assert_close(arr(st.i_ref), expected, 1e-13, f"i_ref at {k}")
        clipped = bool(np.any(np.abs(amps) > ENP_IMAX)) or outer_status == SATURATED
        assert status == (SATURATED if clipped else OK)
        clipped_seen += clipped
        inside_seen += not clipped
    assert clipped_seen and inside_seen
    assert np.all(np.abs(arr(st.i_ref)) <= ENP_IMAX)


def test_cascade_inner_pi_with_voltage_limit_and_anti_windup(blocks):
    b = blocks("enp3dof")
    prm = b.new("cascade_params")
    b.fn("cascade_defaults")(prm)
    st = b.new("cascade_state")
    b.fn("cascade_reset")(st)
    kp_i, ki_i, ts = prm.kp_i, prm.ki_i, prm.ts_inner
    rng = np.random.default_rng(171)
    st.i_ref[:] = [0.5, -0.3, 1.0]
    integral = np.zeros(3)
    for _ in range(30):  # linear range: plain PI
        current = arr(st.i_ref) + rng.normal(0, 0.05, 3)
        e = arr(st.i_ref) - current
        integral = integral + e * ts
        voltage = dvec(None, 3)
        assert b.fn("cascade_inner_step")(prm, st, dvec(current), voltage) == OK
        assert_close(arr(voltage), kp_i * e + ki_i * integral, 1e-13, "PI voltage")
        assert_close(arr(st.integral), integral, 1e-15, "integral")
    # a stalled joint 0 (current far from the reference): +18 V, integral frozen
    st.i_ref[:] = [1.5, 0.0, 0.0]
    frozen = st.integral[0]
    for _ in range(20):
        voltage = dvec(None, 3)
        status = b.fn("cascade_inner_step")(prm, st, dvec([-20.0, 0.0, 0.0]), voltage)
        assert status == SATURATED and voltage[0] == ENP_VMAX and abs(voltage[1]) < ENP_VMAX
        assert st.integral[0] == frozen
    # wound up (as if long saturated): recovers as soon as the current error reverses
    st.integral[0] = 0.05  # ki_i * 0.05 = 50 V
    voltage = dvec(None, 3)
    status = b.fn("cascade_inner_step")(prm, st, dvec([1.6, 0.0, 0.0]), voltage)
    assert status == SATURATED and voltage[0] == ENP_VMAX
    assert st.integral[0] == pytest.approx(0.05 - 0.1 * ts, rel=1e-12)
    status = b.fn("cascade_inner_step")(prm, st, dvec([100.0, 0.0, 0.0]), voltage)
    assert status == SATURATED and voltage[0] == -ENP_VMAX  # kp_i e = -98.5 V dominates
    assert st.integral[0] == pytest.approx(0.05 - 0.1 * ts, rel=1e-12)  # frozen: deepens the negative clip


# --------------------------------------------------- imposed trajectories


def start_line(b, r0, rf, tf, delta, q_start, t0=0.0):
    tr = b.new("task_traj")
    status = b.fn("line_traj_start")(tr, t0, dvec(r0), dvec(rf), tf, delta, dvec(q_start), dvec(b.default_p))
    return status, tr


def check_task_samples(samples, fk, jac, jdot, rows, fk_tol, what):
    """FK(qd) == rd, J dqd == drd, J ddqd + dJ(dqd) dqd == ddrd, and qd consistent with dqd."""
    for k, s in enumerate(samples):
        assert s.status == OK, f"{what}: status {s.status} at sample {k}"
        assert_close(fk(s.qd)[rows], s.rd[rows], fk_tol, f"{what}: FK(qd) at {k}")
        jq = jac(s.qd)[rows]
        assert_close(jq @ s.dqd, s.drd[rows], 1e-10, f"{what}: J dqd at {k}")
        assert_close(jq @ s.ddqd + jdot(s.qd, s.dqd)[rows], s.ddrd[rows], 1e-9, f"{what}: ddr at {k}")


def check_joint_continuity(times, samples, tol):
    """Trapezoidal increments: qd(k+1) - qd(k) ~ (dqd(k) + dqd(k+1)) dt / 2, so qd never jumps."""
    qd = np.array([s.qd for s in samples])
    dqd = np.array([s.dqd for s in samples])
    dt = np.diff(times)[:, None]
    increments = np.diff(qd, axis=0)
    assert np.max(np.abs(increments - 0.5 * (dqd[1:] + dqd[:-1]) * dt)) <= tol
    return float(np.max(np.abs(increments)))


@pytest.mark.parametrize("end,tf,delta", [
    (THESIS_SHORT_END, 3.0, 0.25), (THESIS_SHORT_END, 0.7, 0.05),
    (THESIS_IMPOSED_LONG_END, 3.0, 0.25), (THESIS_IMPOSED_LONG_END, 0.7, 0.125),
])
def test_line_trajectory_enp3dof_thesis(blocks, reference, end, tf, delta):
    b = blocks("enp3dof")
    _, numeric = reference("enp3dof")
    r0, rf = np.array(THESIS_START), np.array(end)
    status, q_start = b.ik_closed_form(r0, 0)
    assert status == OK
    t0 = 0.5
    status, tr = start_line(b, r0, rf, tf, delta, q_start, t0)
    assert status == OK and tr.kind == PATH_LINE
    times = t0 + np.linspace(0.0, tf, 300)
    samples = [b.task_step(tr, t) for t in times]
    check_task_samples(
        samples,
        fk=lambda q: numeric.evaluate("position", q=q).ravel(),
        jac=lambda q: numeric.evaluate("jacobian", q=q),
        jdot=lambda q, dq: numeric.evaluate("jacobian_dot_dq", q=q, dq=dq).ravel(),
        rows=[0, 1, 2], fk_tol=1e-10, what="line")
    direction = (rf - r0) / np.linalg.norm(rf - r0)
    progress = []
    for s in samples:
        offset = s.rd - r0
        assert np.linalg.norm(offset - (offset @ direction) * direction) <= 1e-14  # on the line
        assert np.linalg.norm(np.cross(s.drd, direction)) <= 1e-13 and np.linalg.norm(np.cross(s.ddrd, direction)) <= 1e-12
        progress.append(offset @ direction / np.linalg.norm(rf - r0))
    assert np.all(np.diff(progress) >= -1e-15) and progress[0] == 0.0 and progress[-1] == pytest.approx(1.0, abs=1e-15)
    biggest = check_joint_continuity(times, samples, 5e-5 if tf > 1 else 5e-4)
    assert biggest < (0.02 if tf > 1 else 0.08)
    # start: q_start itself (the IK branch nearest to it); end: at rest on rf
    assert_close(samples[0].qd, q_start, 1e-12, "start configuration")
    assert_close(samples[0].dqd, np.zeros(3), 0, "starts at rest")
    for s in (samples[-1], b.task_step(tr, t0 + tf + 1.0)):
        assert_close(s.rd, rf, 1e-15, "end point")
        assert_close(np.concatenate([s.drd, s.ddrd, s.dqd, s.ddqd]), np.zeros(12), 1e-15, "ends at rest")
        assert_close(numeric.evaluate("position", q=s.qd).ravel(), rf, 1e-10, "FK at the end")
    assert tr.status == OK


def test_line_trajectory_to_an_unreachable_point(blocks):
    b = blocks("enp3dof")
    r0 = np.array(THESIS_START)
    _, q_start = b.ik_closed_form(r0, 0)
    status, tr = start_line(b, r0, [2.0, 2.0, 2.0], 3.0, 0.25, q_start)
    assert status == OK
    statuses, last_ok = [], None
    for t in np.linspace(0.0, 3.0, 300):
        s = b.task_step(tr, t)
        statuses.append(s.status)
        for v in (s.qd, s.dqd, s.ddqd, s.rd, s.drd, s.ddrd):
            assert np.all(np.isfinite(v)), t
        if s.status == OK:
            last_ok = s.qd
            assert np.allclose(b.position(s.qd), s.rd, atol=1e-10)
        else:
            assert s.status == UNREACHABLE
            assert_close(s.qd, last_ok, 0, "holds the last reachable configuration")
            assert not np.any(s.dqd) and not np.any(s.ddqd)
    assert statuses[0] == OK and statuses[-1] == UNREACHABLE
    first_bad = statuses.index(UNREACHABLE)
    assert all(x == OK for x in statuses[:first_bad]) and all(x == UNREACHABLE for x in statuses[first_bad:])
    assert tr.status == UNREACHABLE


def test_circle_trajectory_enp3dof(blocks, reference):
    b = blocks("enp3dof")
    _, numeric = reference("enp3dof")
    center, axis, r_start = np.array([0.3, 0.3, 0.85]), np.array([0.2, -0.1, 1.0]), np.array([0.4, 0.3, 0.8])
    n = axis / np.linalg.norm(axis)
    center_plane = center + ((r_start - center) @ n) * n  # the centre in the plane through r_start
    radius = np.linalg.norm(r_start - center_plane)
    _, q_start = b.ik_closed_form(r_start, 0)
    for sweep in (2 * np.pi, np.pi / 2, -1.0):
        tr = b.new("task_traj")
        tf, delta, t0 = 3.0, 0.25, 0.2
        status = b.fn("circle_traj_start")(tr, t0, dvec(center), dvec(axis), dvec(r_start), sweep, tf, delta,
                                           dvec(q_start), dvec(b.default_p))
        assert status == OK and tr.kind == PATH_CIRCLE
        assert tr.radius == pytest.approx(radius, rel=1e-14)
        times = t0 + np.linspace(0.0, tf, 300)
        samples = [b.task_step(tr, t) for t in times]
        check_task_samples(
            samples,
            fk=lambda q: numeric.evaluate("position", q=q).ravel(),
            jac=lambda q: numeric.evaluate("jacobian", q=q),
            jdot=lambda q, dq: numeric.evaluate("jacobian_dot_dq", q=q, dq=dq).ravel(),
            rows=[0, 1, 2], fk_tol=1e-10, what=f"circle {sweep}")
        for s in samples:
            offset = s.rd - center_plane
            assert abs(np.linalg.norm(offset) - radius) <= 1e-14  # constant radius
            assert abs(offset @ n) <= 1e-14  # in the plane normal to the axis
            assert abs(s.drd @ offset) <= 1e-13 and abs(s.drd @ n) <= 1e-13  # tangent
        assert_close(samples[0].rd, r_start, 1e-15, "start point")
        # the swept angle, signed about the axis
        u0, u1 = (r_start - center_plane) / radius, (samples[-1].rd - center_plane) / radius
        angle = math.atan2(np.cross(u0, u1) @ n, u0 @ u1)
        assert angle == pytest.approx(math.remainder(sweep, 2 * np.pi), abs=1e-12)
        assert_close(samples[-1].drd, np.zeros(3), 1e-15, "ends at rest")
        check_joint_continuity(times, samples, 5e-5)


@pytest.mark.parametrize("case", ["zero axis", "start on the axis", "bad timing"])
def test_circle_trajectory_rejects_bad_input(blocks, case):
    b = blocks("enp3dof")
    center, axis, r_start = [0.3, 0.3, 0.85], [0.0, 0.0, 1.0], [0.4, 0.3, 0.85]
    tf, delta = 3.0, 0.25
    if case == "zero axis":
        axis = [0.0, 0.0, 0.0]
    elif case == "start on the axis":
        r_start = [0.3, 0.3, 0.6]
    else:
        delta = 1.0
    expected = BAD_TIMING if case == "bad timing" else BAD_INPUT
    tr = b.new("task_traj")
    status = b.fn("circle_traj_start")(tr, 0.0, dvec(center), dvec(axis), dvec(r_start), 1.0, tf, delta,
                                       dvec([0.5, -0.5, 1.0]), dvec(b.default_p))
    assert status == expected and tr.status == expected
    assert b.task_step(tr, 0.5).status == expected


def test_line_trajectory_rejects_bad_timing(blocks):
    b = blocks("enp3dof")
    status, tr = start_line(b, THESIS_START, THESIS_SHORT_END, 0.7, 0.2, [0.9, -0.8, 1.4])
    assert status == BAD_TIMING and tr.status == BAD_TIMING
    assert b.task_step(tr, 0.1).status == BAD_TIMING


@pytest.mark.parametrize("robot", ["planar2r", "scara", "puma560"])
def test_line_trajectory_with_numeric_ik(blocks, robot):
    b = blocks(robot)
    rows = task_rows(b)
    rng = np.random.default_rng(180)
    lower, upper = joint_box(b, 0.2)
    prm = b.new("ctc_task_params")
    b.fn("ctc_task_defaults")(prm)
    q_start = rng.uniform(lower, upper)
    while b.manipulability(q_start) < 4 * prm.w0:
        q_start = rng.uniform(lower, upper)
    r0 = b.position(q_start)
    rf = b.position(np.clip(q_start + rng.uniform(-0.25, 0.25, b.nq), lower, upper))
    status, tr = start_line(b, r0, rf, 3.0, 0.25, q_start)
    assert status == OK
    times = np.linspace(0.0, 3.0, 300)
    samples = [b.task_step(tr, t) for t in times]
    check_task_samples(samples, fk=b.position, jac=b.jacobian, jdot=b.jacobian_dot_dq, rows=rows,
                       fk_tol=1e-11, what=robot)
    check_joint_continuity(times, samples, 1e-4)
    assert_close(samples[0].qd, q_start, 1e-9, "start configuration")
    assert_close(samples[-1].rd, rf, 1e-15, "end point")


# ------------------------------------------------------ free trajectories


def start_free(b, r_start, r_goal, tf, delta, branch, q_hint, t0=0.0):
    tr = b.new("joint_traj")
    status = b.fn("free_traj_start")(tr, t0, dvec(r_start), dvec(r_goal), tf, delta, branch, dvec(q_hint),
                                     dvec(b.default_p))
    return status, tr


@pytest.mark.parametrize("goal", [THESIS_FREE_LONG_END, THESIS_SHORT_END])
@pytest.mark.parametrize("branch", [0, 1, 2, 3])
def test_free_trajectory_enp3dof_closed_form(blocks, reference, goal, branch):
    b = blocks("enp3dof")
    _, numeric = reference("enp3dof")
    r_start, r_goal = np.array(THESIS_START), np.array(goal)
    _, q_hint = b.ik_closed_form(r_start, branch)
    t0, tf, delta = 0.3, 3.0, 0.25
    status, tr = start_free(b, r_start, r_goal, tf, delta, branch, q_hint, t0)
    assert status == OK and tr.status == OK
    qa = b.joint_eval("joint_traj", tr, t0)[0]
    qb = b.joint_eval("joint_traj", tr, t0 + tf)[0]
    assert_close(numeric.evaluate("position", q=qa).ravel(), r_start, 1e-10, "start position")
    assert_close(numeric.evaluate("position", q=qb).ravel(), r_goal, 1e-10, "goal position")
    # the requested branch, unwrapped next to the hint and then next to the start
    _, goal_branch = b.ik_closed_form(r_goal, branch)
    assert_close(qa, q_hint, 1e-12, "start on the branch")
    assert_close(np.cos(qb - goal_branch), np.ones(3), 1e-12, "goal on the branch (mod 2 pi)")
    assert np.all(np.abs(qb - qa) <= np.pi + 1e-12)
    for t in np.linspace(t0, t0 + tf, 11):
        qd, dqd, _ = b.joint_eval("joint_traj", tr, t)
        for i in range(3):
            _, bl = b.blend(qa[i], qb[i], tf, delta)
            assert_close([qd[i], dqd[i]], b.blend_eval(bl, t - t0)[:2], 1e-12, "one blend per joint")


def test_free_trajectory_nearest_branch(blocks):
    """branch -1: the IK solution nearest the hint at the start, then nearest the start at the goal."""
    b = blocks("enp3dof")
    r_start, r_goal = np.array(THESIS_START), np.array(THESIS_FREE_LONG_END)
    for branch in range(4):
        _, q_hint = b.ik_closed_form(r_start, branch)
        status, tr = start_free(b, r_start, r_goal, 3.0, 0.25, -1, q_hint + 0.01)
        assert status == OK
        qa = b.joint_eval("joint_traj", tr, 0.0)[0]
        qb = b.joint_eval("joint_traj", tr, 3.0)[0]
        assert_close(qa, q_hint, 1e-12, f"start nearest the hint ({branch})")
        candidates = [b.ik_closed_form(r_goal, k)[1] for k in range(4)]
        distances = [np.linalg.norm(np.remainder(c - qa + np.pi, 2 * np.pi) - np.pi) for c in candidates]
        assert np.linalg.norm(qb - qa) == pytest.approx(min(distances), rel=1e-12)


@pytest.mark.parametrize("which", ["goal", "start"])
def test_free_trajectory_unreachable(blocks, which):
    b = blocks("enp3dof")
    r_start, r_goal = THESIS_START, (2.0, 2.0, 2.0)
    if which == "start":
        r_start, r_goal = r_goal, THESIS_START
    for branch in (-1, 0, 3):
        status, tr = start_free(b, r_start, r_goal, 3.0, 0.25, branch, [0.0, 0.0, 0.0])
        assert status == UNREACHABLE and tr.status == UNREACHABLE


def test_free_trajectory_rejects_bad_timing(blocks):
    b = blocks("enp3dof")
    status, tr = start_free(b, THESIS_START, THESIS_SHORT_END, 0.7, 0.2, 0, [0.0, 0.0, 0.0])
    assert status == BAD_TIMING and tr.status == BAD_TIMING


@pytest.mark.parametrize("robot", ["planar2r", "scara", "puma560"])
def test_free_trajectory_with_numeric_ik(blocks, robot):
    b = blocks(robot)
    rng = np.random.default_rng(190)
    lower, upper = joint_box(b, 0.2)
    qa_true, qb_true = rng.uniform(lower, upper), rng.uniform(lower, upper)
    r_start, r_goal = b.position(qa_true), b.position(qb_true)
    status, tr = start_free(b, r_start, r_goal, 3.0, 0.25, -1, qa_true + 0.05)
    assert status == OK
    rows = task_rows(b)
    assert_close(b.position(b.joint_eval("joint_traj", tr, 0.0)[0])[rows], r_start[rows], 1e-11, "start")
    assert_close(b.position(b.joint_eval("joint_traj", tr, 3.0)[0])[rows], r_goal[rows], 1e-11, "goal")
    status, tr = start_free(b, r_start, [5.0, 5.0, 5.0], 3.0, 0.25, -1, qa_true)
    assert status == UNREACHABLE
