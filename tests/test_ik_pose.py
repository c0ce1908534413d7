"""The full-pose numeric IK of the generated C, ``<robot>_ik_pose``.

The targets are tool poses of the independent Pinocchio model of the robot
file (tests/pinocchio_oracle.py) at seeded random joint positions, and the
answers are judged by that model too (and by scipy's rotations), never by the
generated kinematics. Both model variants are called: the one with runtime
parameters p[] and the specialised ``<robot>_fixed`` one.
"""

from __future__ import annotations

import ctypes
import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from scipy.spatial.transform import Rotation

from generator.derive.ik import numeric_ik

from . import pinocchio_oracle as oracle
from .ckernels import compile_library

ROOT = Path(__file__).resolve().parents[1]
ROBOTS = ("planar2r", "enp3dof", "scara", "puma560", "ur5")
OK, NOT_CONVERGED, BAD_INPUT = 0, 4, 6
_D, _I, _DP = ctypes.c_double, ctypes.c_int, ctypes.POINTER(ctypes.c_double)


def dvec(values) -> ctypes.Array:
    flat = np.ascontiguousarray(values, dtype=float).reshape(-1, order="F")
    return (ctypes.c_double * flat.size)(*flat)


class Kernels:
    """ctypes view of ik_pose and ik_numeric of one model variant."""

    def __init__(self, robot: str, prefix: str, build: Path) -> None:
        folder = ROOT / "generated" / robot
        lib = compile_library([folder / f"{prefix}_model.c"], [folder], build / f"lib{prefix}_ikpose.so")
        self.lib = ctypes.CDLL(str(lib))
        self.prefix = prefix
        self.file = ROOT / "robots" / f"{robot}.yaml"
        data = oracle.load_robot(self.file)
        names = oracle.parameters(data)
        # the file's position limits; a joint without them: [-pi, pi] (the documented default)
        limits = [[oracle.evaluate(v, names) for v in (j.get("limits") or {}).get("position", ["-pi", "pi"])]
                  for j in data["joints"]]
        self.lower, self.upper = np.array(limits).T
        self.nq = len(limits)
        self.p = np.array(list(names.values()))
        self.fn("ik_pose").argtypes = [_DP, _DP, _DP, _D, _D, _I, _D, _DP, _DP]
        self.fn("ik_numeric").argtypes = [_DP, _DP, _DP, _I, _D, _DP, _DP]

    def fn(self, name: str):
        return getattr(self.lib, f"{self.prefix}_{name}")

    def ik_pose(self, target, q0, wp=1.0, wo=1.0, iterations=200, tolerance=1e-12, p=None, fill=0.5):
        out = dvec(np.full(self.nq, fill))
        residual = ctypes.c_double(-1.0)
        status = self.fn("ik_pose")(dvec(target), dvec(q0), dvec(self.p if p is None else p), wp, wo,
                                     iterations, tolerance, out, ctypes.byref(residual))
        return status, np.array(out[:]), residual.value

    def ik_numeric(self, target, q0, iterations=200, tolerance=1e-12):
        out = dvec(np.zeros(self.nq))
        residual = ctypes.c_double(-1.0)
        status = self.fn("ik_numeric")(dvec(target), dvec(q0), dvec(self.p), iterations, tolerance, out,
                                        ctypes.byref(residual))
        return status, np.array(out[:]), residual.value

    def pose(self, q) -> np.ndarray:
        """The oracle's tool pose (Pinocchio from the robot file)."""
        return oracle.tool_pose(self.file, q)

    def sample(self, rng, count: int) -> np.ndarray:
        lo, hi = np.maximum(self.lower, -math.pi), np.minimum(self.upper, math.pi)
        return rng.uniform(lo, hi, (count, self.nq))

    def start_near(self, rng, q, spread=0.2) -> np.ndarray:
        return np.clip(q + rng.uniform(-spread, spread, self.nq), self.lower, self.upper)


@pytest.fixture(scope="module")
def kernels(tmp_path_factory):
    cache: dict[tuple[str, str], Kernels] = {}
    build = tmp_path_factory.mktemp("ik_pose")

    def get(robot: str, variant: str = "model") -> Kernels:
        key = (robot, variant)
        if key not in cache:
            cache[key] = Kernels(robot, robot if variant == "model" else f"{robot}_fixed", build)
        return cache[key]

    return get


def angle_between(rd: np.ndarray, r: np.ndarray) -> float:
    """The angle (rad) of Rd R^T, by scipy."""
    return float(Rotation.from_matrix(rd[:3, :3] @ r[:3, :3].T).magnitude())


def pose_errors(target: np.ndarray, got: np.ndarray) -> tuple[float, float]:
    return float(np.linalg.norm(target[:3, 3] - got[:3, 3])), angle_between(target, got)


# reachable targets


@pytest.mark.parametrize("variant", ["model", "fixed"])
@pytest.mark.parametrize("robot", ROBOTS)
def test_reachable_pose_is_met(kernels, robot, variant):
    """A pose the oracle computes at random q is met to 1e-10 m and 1e-10 rad
    from a start 0.2 rad (or m) away in each joint."""
    k = kernels(robot, variant)
    rng = np.random.default_rng(101)
    for q in k.sample(rng, 8):
        target = k.pose(q)
        status, got, residual = k.ik_pose(target, k.start_near(rng, q))
        assert status == OK, (robot, q, residual)
        assert residual <= 1e-12
        position, angle = pose_errors(target, k.pose(got))
        assert position <= 1e-10 and angle <= 1e-10, (robot, position, angle)
        assert np.all(got >= k.lower) and np.all(got <= k.upper)


@pytest.mark.parametrize("robot", ["puma560", "ur5"])
@pytest.mark.parametrize("degrees", [170.0, 179.0, 179.9])
def test_orientation_error_near_pi_converges(kernels, robot, degrees):
    """Start with the tool turned by about 170, 179 and 179.9 degrees away from
    the target (the last joint turned, the others moved by 1e-3 rad), where a
    rotation error from the skew part of Rd R^T alone would be lost."""
    k = kernels(robot)
    rng = np.random.default_rng(7)
    q = np.array([0.3, -0.8, 0.9, 0.4, 0.7, -1.5])
    target = k.pose(q)
    q0 = q + rng.uniform(-1e-3, 1e-3, k.nq)
    q0[5] = q[5] + math.radians(degrees)
    start = math.degrees(angle_between(target, k.pose(q0)))
    assert abs(start - degrees) < 0.2, start
    status, got, residual = k.ik_pose(target, q0)
    assert status == OK, (robot, degrees, residual)
    position, angle = pose_errors(target, k.pose(got))
    assert position <= 1e-10 and angle <= 1e-10


# weights


@pytest.mark.parametrize("robot", ROBOTS)
def test_position_only_weight_meets_the_position(kernels, robot):
    """w_orientation = 0: any orientation, the position is met, and the steps
    are those of ik_numeric (same q from the same start)."""
    k = kernels(robot)
    rng = np.random.default_rng(202)
    for q in k.sample(rng, 5):
        target = k.pose(q)
        target[:3, :3] = Rotation.random(random_state=rng).as_matrix()
        q0 = k.start_near(rng, q)
        status, got, residual = k.ik_pose(target, q0, wp=1.0, wo=0.0, tolerance=1e-11)
        assert status == OK, (robot, residual)
        assert np.linalg.norm(k.pose(got)[:3, 3] - target[:3, 3]) <= 1e-11
        status_n, got_n, residual_n = k.ik_numeric(target[:3, 3], q0, tolerance=1e-11)
        assert status_n == OK
        np.testing.assert_allclose(got, got_n, atol=1e-8)


def pinocchio_kinematics(file: Path):
    """(pose_fn, jacobian_fn) of the oracle model: the tool pose and the
    geometric Jacobian [J_v; J_w] of the tool point in the base frame."""
    model = oracle.build_pinocchio_model(file)
    data = model.createData()
    tool = oracle.tool_placement(file).homogeneous
    last = model.njoints - 1

    def pose(q):
        pin.forwardKinematics(model, data, np.asarray(q, float))
        return data.oMi[last].homogeneous @ tool

    def jacobian(q):
        q = np.asarray(q, float)
        pin.computeJointJacobians(model, data, q)
        jac = pin.getJointJacobian(model, data, last, pin.LOCAL_WORLD_ALIGNED)
        r = (data.oMi[last].homogeneous @ tool)[:3, 3] - data.oMi[last].translation
        skew = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
        return np.vstack([jac[:3] - skew @ jac[3:], jac[3:]])

    return pose, jacobian


@pytest.mark.parametrize("weights", [(1.0, 1.0), (2.0, 0.25)])
def test_unreachable_pose_is_the_weighted_best(kernels, weights):
    """enp3dof (3 joints) cannot take an arbitrary orientation: NOT_CONVERGED with
    a finite q inside the limits, and the weighted least-squares best it stops at
    is the one Python's numeric_ik (on the oracle's kinematics) finds."""
    k = kernels("enp3dof")
    wp, wo = weights
    rng = np.random.default_rng(303)
    pose_fn, jacobian_fn = pinocchio_kinematics(k.file)
    for q in k.sample(rng, 3):
        target = k.pose(q)
        target[:3, :3] = Rotation.from_rotvec([0.4, -0.3, 0.2]).as_matrix() @ target[:3, :3]
        q0 = k.start_near(rng, q)
        status, got, residual = k.ik_pose(target, q0, wp=wp, wo=wo, iterations=300)
        assert status == NOT_CONVERGED
        assert np.all(np.isfinite(got)) and np.all(got >= k.lower) and np.all(got <= k.upper)
        error = np.concatenate([wp * (target[:3, 3] - pose_fn(got)[:3, 3]),
                                wo * Rotation.from_matrix(target[:3, :3] @ pose_fn(got)[:3, :3].T).as_rotvec()])
        assert residual == pytest.approx(np.linalg.norm(error), rel=1e-9)
        ref = numeric_ik(pose_fn, jacobian_fn, target, q0, lower=k.lower, upper=k.upper, mode="pose",
                         max_iterations=300, tolerance=1e-12, position_weight=wp, orientation_weight=wo)
        assert ref.status == "not_converged"
        assert residual == pytest.approx(ref.error, rel=1e-8)
        np.testing.assert_allclose(got, ref.q, atol=1e-6)


@pytest.mark.parametrize("robot", ["scara", "puma560"])
def test_python_and_c_agree_at_convergence(kernels, robot):
    """Weighted (w_position 3, w_orientation 0.5): both meet the tolerance on
    the weighted residual, at the same q."""
    k = kernels(robot)
    rng = np.random.default_rng(404)
    pose_fn, jacobian_fn = pinocchio_kinematics(k.file)
    for q in k.sample(rng, 3):
        target = pose_fn(q)
        q0 = k.start_near(rng, q, 0.1)
        status, got, residual = k.ik_pose(target, q0, wp=3.0, wo=0.5, tolerance=1e-10)
        ref = numeric_ik(pose_fn, jacobian_fn, target, q0, lower=k.lower, upper=k.upper, mode="pose",
                         tolerance=1e-10, position_weight=3.0, orientation_weight=0.5)
        assert status == OK and ref.status == "ok"
        assert residual <= 1e-10 and ref.error <= 1e-10
        assert abs(residual - ref.error) <= 1e-10
        np.testing.assert_allclose(got, ref.q, atol=1e-8)


def test_python_weights_are_checked():
    with pytest.raises(ValueError, match="weights"):
        numeric_ik(lambda q: np.eye(4), lambda q: np.zeros((6, 1)), np.eye(4), [0.0], lower=[-1], upper=[1],
                   mode="pose", position_weight=0.0, orientation_weight=0.0)


# bad input and cost


@pytest.mark.parametrize("variant", ["model", "fixed"])
@pytest.mark.parametrize("robot", ["enp3dof", "puma560"])
def test_bad_input(kernels, robot, variant):
    """Each bad input: BAD_INPUT, residual = inf, q untouched (no NaN)."""
    k = kernels(robot, variant)
    q = np.linspace(-0.4, 0.4, k.nq)
    good = k.pose(q)

    def changed(i, j, value):
        t = good.copy()
        t[i, j] = value
        return t

    scaled = good.copy()
    scaled[:3, :3] *= 1.0 + 1e-7
    mirrored = good.copy()
    mirrored[:3, 0] *= -1.0
    cases = {
        "nan target": (changed(0, 3, math.nan), q, 1.0, 1.0, 100),
        "inf target": (changed(1, 1, math.inf), q, 1.0, 1.0, 100),
        "last row": (changed(3, 3, 2.0), q, 1.0, 1.0, 100),
        "last row 2": (changed(3, 0, 1e-3), q, 1.0, 1.0, 100),
        "not orthonormal": (scaled, q, 1.0, 1.0, 100),
        "reflection": (mirrored, q, 1.0, 1.0, 100),
        "nan q0": (good, np.where(np.arange(k.nq) == 1, math.nan, q), 1.0, 1.0, 100),
        "negative weight": (good, q, -1.0, 1.0, 100),
        "nan weight": (good, q, 1.0, math.nan, 100),
        "inf weight": (good, q, math.inf, 1.0, 100),
        "both weights zero": (good, q, 0.0, 0.0, 100),
        "negative iterations": (good, q, 1.0, 1.0, -1),
    }
    for what, (target, q0, wp, wo, iterations) in cases.items():
        status, got, residual = k.ik_pose(target, q0, wp=wp, wo=wo, iterations=iterations)
        assert status == BAD_INPUT, what
        assert residual == math.inf, what
        np.testing.assert_array_equal(got, np.full(k.nq, 0.5), err_msg=what)
    status, got, residual = k.ik_pose(good, q, tolerance=0.0)
    assert status == BAD_INPUT and residual == math.inf
    if variant == "model":
        p = k.p.copy()
        p[0] = math.nan
        status, got, residual = k.ik_pose(good, q, p=p)
        assert status == BAD_INPUT and residual == math.inf
    # a rounding-level departure from orthonormality (1e-12) is accepted
    status, got, residual = k.ik_pose(changed(0, 0, good[0, 0] + 1e-12), q + 0.05)
    assert status == OK, residual


def test_iteration_limit_is_the_callers(kernels):
    """max_iterations 0: the start is the answer; 1 iteration: one step, not converged."""
    k = kernels("puma560")
    q = np.array([0.3, -0.8, 0.9, 0.4, 0.7, -1.5])
    target = k.pose(q)
    status, got, residual = k.ik_pose(target, q, iterations=0, tolerance=1e-9)
    assert status == OK and residual <= 1e-9
    np.testing.assert_array_equal(got, q)
    q0 = q + 0.3
    status, got, residual = k.ik_pose(target, q0, iterations=0)
    assert status == NOT_CONVERGED
    np.testing.assert_array_equal(got, q0)
    status, got, residual_one = k.ik_pose(target, q0, iterations=1)
    assert status == NOT_CONVERGED and 0.0 < residual_one < residual
