"""Inverse kinematics (generator.derive.ik): the closed forms of the thesis arm
(III-7 .. III-11) and of the planar 2R arm, branch selection along a path,
and the damped-least-squares solver on every shipped robot."""

from __future__ import annotations

import math

import numpy as np
import pytest

from .conftest import ROBOT_NAMES
from generator.describe import load_description
from generator.derive.ik import (
    IKSolution,
    closed_form_for,
    enp3dof_ik,
    nearest_solution,
    numeric_ik,
    planar2r_ik,
    rotation_error,
    unwrap_near,
    within_limits,
)

TWO_PI = 2 * math.pi
STATUSES = {"ok", "singular", "unreachable", "limits", "not_converged"}


def limits_of(desc):
    return (np.array([j.limits.lower for j in desc.joints]),
            np.array([j.limits.upper for j in desc.joints]))


def angle_distance(a, b):
    """Largest difference of two joint vectors modulo 2 pi."""
    diff = np.remainder(np.asarray(a) - np.asarray(b) + math.pi, TWO_PI) - math.pi
    return float(np.max(np.abs(diff)))


def fk(num, q, p=None):
    return num.evaluate("position", q=q, p=p)[:, 0]


def enp_params(desc):
    v = desc.parameter_defaults
    return v["l0"] + v["l1"], v["d2"], v["l2"], v["l3"]


def random_enp_states(desc, count, seed):
    """Random q in the limits, away from the singular sets sin q3 = 0 and
    l2 C2 + l3 C23 = 0 (where branches coincide)."""
    rng = np.random.default_rng(seed)
    lo, hi = limits_of(desc)
    _, _, l2, l3 = enp_params(desc)
    states = []
    while len(states) < count:
        q = rng.uniform(lo + 1e-3, hi - 1e-3)
        if abs(math.sin(q[2])) < 0.05 or abs(l2 * math.cos(q[1]) + l3 * math.cos(q[1] + q[2])) < 0.02:
            continue
        states.append(q)
    return states


# --------------------------------------------------------------------------
# closed form: the thesis arm


def test_closed_form_is_found(desc):
    enp = closed_form_for(desc("enp3dof"))
    assert enp is not None and enp.name == "enp3dof"
    assert enp.branches == ("shoulder+/elbow+", "shoulder+/elbow-", "shoulder-/elbow+", "shoulder-/elbow-")
    planar = closed_form_for(desc("planar2r"))
    assert planar is not None and planar.name == "planar2r"
    assert planar.branches == ("elbow+", "elbow-")
    assert closed_form_for(desc("puma560")) is None
    assert closed_form_for(desc("scara")) is None


def test_closed_form_not_found_for_other_structure(robot_variant):
    # a different twist of joint 2 is not the thesis structure
    path = robot_variant(lambda d: d["joints"][1]["dh"].__setitem__("alpha", "pi/2"))
    assert closed_form_for(load_description(path)) is None


def test_enp3dof_round_trip(desc, numeric):
    d = desc("enp3dof")
    num = numeric["enp3dof"]
    solver = closed_form_for(d)
    p = d.parameter_vector()
    for q in random_enp_states(d, 200, seed=21):
        target = fk(num, q)
        branches = solver.solve(target, p)
        assert [b.branch for b in branches] == list(solver.branches)
        for b in branches:
            assert b.status == "ok", (q, b)
            assert len(b.q) == 3 and all(-math.pi < v <= math.pi for v in b.q)
            np.testing.assert_allclose(fk(num, b.q), target, rtol=0, atol=1e-10,
                                       err_msg=f"{b.branch} for q={q}")
        distances = [angle_distance(b.q, q) for b in branches]
        assert min(distances) < 1e-9, f"q={q} not among the branches {branches}"
        # the four branches are distinct configurations
        assert sorted(distances)[1] > 1e-6


def test_enp3dof_branch_signs(desc, numeric):
    """Elbow sign = sign of q3 (III-9); shoulder sign: the + branch has
    C1 rx + S1 ry = l2 C2 + l3 C23 > 0 (III-6a, III-7)."""
    d = desc("enp3dof")
    num = numeric["enp3dof"]
    _, _, l2, l3 = enp_params(d)
    for q in random_enp_states(d, 30, seed=22):
        for b in closed_form_for(d).solve(fk(num, q), d.parameter_vector()):
            q1, q2, q3 = b.q
            assert (q3 > 0) == (b.branch.endswith("elbow+"))
            reach = l2 * math.cos(q2) + l3 * math.cos(q2 + q3)
            assert (reach > 0) == b.branch.startswith("shoulder+")


@pytest.mark.parametrize("target", [(0.2, 0.4, 0.7), (0.4, 0.2, 1.0), (-0.4, -0.1, 1.0), (-0.5, 0.1, 0.7)])
def test_thesis_points_are_reachable(desc, numeric, target):
    d = desc("enp3dof")
    num = numeric["enp3dof"]
    branches = closed_form_for(d).solve(target, d.parameter_vector())
    assert len(branches) == 4
    for b in branches:
        assert b.status == "ok"
        np.testing.assert_allclose(fk(num, b.q), target, rtol=0, atol=1e-10)


@pytest.mark.parametrize(
    "target",
    [(1.0, 1.0, 2.0),  # far outside the reach l2 + l3 from the shoulder
     (0.0, 0.0, 5.0),
     (0.05, 0.02, 0.7),  # inside the cylinder rx^2 + ry^2 < d2^2
     (0.0, 0.0, 0.666),
     (0.0, 0.0999, 0.9)],
)
def test_enp3dof_unreachable(desc, target):
    d = desc("enp3dof")
    branches = closed_form_for(d).solve(target, d.parameter_vector())
    assert len(branches) == 4
    for b in branches:
        assert b.status == "unreachable"
        assert b.q is None
    best = nearest_solution(d, branches, [0.0, 0.0, 0.0])
    assert best.status == "unreachable" and best.q is None


def test_enp3dof_never_nan(desc, numeric):
    """Random targets in and around the workspace: a status from the list,
    q None exactly when unreachable, otherwise finite and reaching the target
    (or at a singular configuration)."""
    d = desc("enp3dof")
    num = numeric["enp3dof"]
    rng = np.random.default_rng(23)
    solver = closed_form_for(d)
    counts = {"ok": 0, "unreachable": 0}
    for _ in range(300):
        target = rng.uniform([-0.8, -0.8, 0.0], [0.8, 0.8, 1.4])
        for b in solver.solve(target, d.parameter_vector()):
            assert b.status in STATUSES
            if b.status == "unreachable":
                assert b.q is None
            else:
                assert b.q is not None and all(math.isfinite(v) for v in b.q)
                if b.status == "ok":
                    np.testing.assert_allclose(fk(num, b.q), target, atol=1e-10)
            counts[b.status] = counts.get(b.status, 0) + 1
    assert counts["ok"] > 100 and counts["unreachable"] > 100


def stretched_targets(num, count, seed):
    """Targets reached only with the arm fully stretched (q3 = 0)."""
    rng = np.random.default_rng(seed)
    return [fk(num, [rng.uniform(-3, 3), rng.uniform(-3, 3), 0.0]) for _ in range(count)]


def test_enp3dof_full_stretch_is_solved(desc, numeric):
    """At full stretch the elbow branches coincide: whatever the status, the
    answer is finite, reaches the target and both elbow branches agree."""
    d = desc("enp3dof")
    num = numeric["enp3dof"]
    solver = closed_form_for(d)
    for target in stretched_targets(num, 50, seed=29):
        branches = solver.solve(target, d.parameter_vector())
        for b in branches:
            assert b.status in ("ok", "singular")
            assert all(math.isfinite(v) for v in b.q)
            np.testing.assert_allclose(fk(num, b.q), target, atol=1e-7)
            assert abs(b.q[2]) < 1e-6
        assert angle_distance(branches[0].q, branches[1].q) < 1e-6
        assert angle_distance(branches[2].q, branches[3].q) < 1e-6


def cylinder_targets(num, count, seed, l2=0.295, l3=0.28):
    """Targets whose wrist lies on the cylinder rx^2 + ry^2 = d2^2
    (l2 C2 + l3 C23 = 0: the shoulder branches coincide)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        q2 = rng.uniform(0.4, 1.5)
        q3 = math.acos(-l2 * math.cos(q2) / l3) - q2
        out.append(fk(num, [rng.uniform(-3, 3), q2, q3]))
    return out


@pytest.mark.parametrize("kind", ["stretched", "cylinder"])
def test_enp3dof_boundaries_are_reported_singular(desc, numeric, kind):
    d = desc("enp3dof")
    num = numeric["enp3dof"]
    solver = closed_form_for(d)
    targets = stretched_targets(num, 50, seed=29) if kind == "stretched" else cylinder_targets(num, 50, seed=31)
    statuses = {b.status for t in targets for b in solver.solve(t, d.parameter_vector())}
    assert statuses == {"singular"}


def test_enp3dof_folded_and_on_cylinder_are_singular(desc, numeric):
    d = desc("enp3dof")
    num = numeric["enp3dof"]
    p = d.parameter_vector()
    solver = closed_form_for(d)
    # folded elbow (q3 = pi)
    folded = fk(num, [0.4, -0.3, math.pi])
    for b in solver.solve(folded, p):
        assert b.status == "singular"
        np.testing.assert_allclose(fk(num, b.q), folded, atol=1e-7)
    # wrist point on the cylinder rx^2 + ry^2 = d2^2 (l2 C2 + l3 C23 = 0)
    _, _, l2, l3 = enp_params(d)
    q2 = 0.5
    q3 = math.acos(-l2 * math.cos(q2) / l3) - q2
    on_cylinder = fk(num, [0.7, q2, q3])
    for b in solver.solve(on_cylinder, p):
        assert b.status == "singular"
        assert all(math.isfinite(v) for v in b.q)
        np.testing.assert_allclose(fk(num, b.q), on_cylinder, atol=1e-7)


def test_enp3dof_ik_parameters_are_used(desc, numeric):
    """The closed form takes l0 + l1, d2, l2, l3 from p, not from the defaults."""
    d = desc("enp3dof")
    num = numeric["enp3dof"]
    p = d.parameter_vector({"l3": 0.4, "d2": 0.05, "l0": 0.2})
    q = np.array([0.5, -0.7, 1.1])
    target = fk(num, q, p)
    branches = closed_form_for(d).solve(target, p)
    assert min(angle_distance(b.q, q) for b in branches) < 1e-9
    # with the default parameters the same target gives other angles
    default = closed_form_for(d).solve(target, d.parameter_vector())
    assert all(b.q is None or angle_distance(b.q, q) > 1e-3 for b in default)


def test_enp3dof_ik_function_directly():
    l01, d2, l2, l3 = 0.666, 0.1, 0.295, 0.28
    out = enp3dof_ik((0.2, 0.4, 0.7), l01, d2, l2, l3)
    assert [s.status for s in out] == ["ok"] * 4
    # III-6b: -S1 rx + C1 ry = d2 for every branch
    for s in out:
        q1 = s.q[0]
        assert -math.sin(q1) * 0.2 + math.cos(q1) * 0.4 == pytest.approx(d2, abs=1e-12)
    # zero link lengths: no arm
    assert all(s.status == "unreachable" for s in enp3dof_ik((0.2, 0.4, 0.7), l01, d2, 0.0, l3))


# --------------------------------------------------------------------------
# closed form: planar 2R


def test_planar2r_round_trip(desc, numeric):
    d = desc("planar2r")
    num = numeric["planar2r"]
    solver = closed_form_for(d)
    rng = np.random.default_rng(24)
    lo, hi = limits_of(d)
    done = 0
    while done < 200:
        q = rng.uniform(lo + 1e-3, hi - 1e-3)
        if abs(math.sin(q[1])) < 0.05:
            continue
        done += 1
        target = fk(num, q)
        assert target[2] == 0.0
        branches = solver.solve(target, d.parameter_vector())
        assert [b.branch for b in branches] == ["elbow+", "elbow-"]
        for b in branches:
            assert b.status == "ok"
            np.testing.assert_allclose(fk(num, b.q), target, rtol=0, atol=1e-10)
        assert min(angle_distance(b.q, q) for b in branches) < 1e-9


@pytest.mark.parametrize("target", [(2.0, 0.0), (1.5, 1.5), (0.1, 0.05)])
def test_planar2r_unreachable(target):
    # reach is between |l1 - l2| = 0.2 and l1 + l2 = 1.8
    for b in planar2r_ik(target, 1.0, 0.8):
        assert b.status == "unreachable" and b.q is None


def test_planar2r_full_stretch_is_reported_singular():
    rng = np.random.default_rng(30)
    statuses = set()
    for angle in rng.uniform(-3, 3, 50):
        x, y = 1.0 * math.cos(angle) + 0.8 * math.cos(angle), 1.0 * math.sin(angle) + 0.8 * math.sin(angle)
        statuses |= {b.status for b in planar2r_ik((x, y), 1.0, 0.8)}
    assert statuses == {"singular"}


def test_planar2r_singular_at_full_stretch():
    out = planar2r_ik((1.8, 0.0), 1.0, 0.8)
    assert [b.status for b in out] == ["singular", "singular"]
    for b in out:
        assert b.q == pytest.approx((0.0, 0.0), abs=1e-7)


# --------------------------------------------------------------------------
# branch selection along a path


def test_within_limits_and_unwrap(desc):
    d = desc("enp3dof")
    assert within_limits(d, [0.0, math.pi, -math.pi])
    assert not within_limits(d, [0.0, 3.2, 0.0])
    # 3.0 - 2 pi is the same angle, nearest to the reference 3.1
    assert unwrap_near(d, [3.0 - TWO_PI, 0.1, 0.2], [3.1, 0.0, 0.0]) == pytest.approx((3.0, 0.1, 0.2))
    # no shift brings 3.3 inside [-pi, pi] near 3.1: the in-limit equivalent is kept
    assert unwrap_near(d, [3.3 - TWO_PI, 0.0, 0.0], [3.1, 0.0, 0.0])[0] == pytest.approx(3.3 - TWO_PI)


def test_nearest_solution_limits_when_no_shift_fits(desc):
    scara = desc("scara")  # prismatic joint 3 in [0, 0.3]
    sol = [IKSolution("numeric", "ok", (0.1, 0.2, 0.5, 0.0))]
    found = nearest_solution(scara, sol, (0.1, 0.2, 0.1, 0.0))
    assert found.status == "limits" and found.q is None
    assert nearest_solution(scara, [IKSolution("x", "unreachable", None)], (0, 0, 0, 0)).status == "unreachable"


def path_targets(num, q1_values, q2=0.4, q3=0.8):
    return [fk(num, [q1, q2, q3]) for q1 in q1_values]


def test_path_through_q1_pi_is_continuous(robot_variant, numeric):
    """q1 from 2.9 to 3.4 rad (through +-pi) on a copy of the arm whose waist
    turns in [-2 pi, 2 pi]: no 2 pi jump, no branch switch."""
    path = robot_variant(lambda d: d["joints"][0]["limits"].__setitem__("position", ["-2*pi", "2*pi"]))
    d = load_description(path)
    solver = closed_form_for(d)
    assert solver is not None
    num = numeric["enp3dof"]  # same kinematics; only the limits differ
    q1_values = np.linspace(2.9, 3.4, 51)
    previous = np.array([2.9, 0.4, 0.8])
    for q1, target in zip(q1_values, path_targets(num, q1_values)):
        best = nearest_solution(d, solver.solve(target, d.parameter_vector()), previous)
        assert best.status == "ok"
        assert within_limits(d, best.q)
        assert abs(best.q[0] - previous[0]) < 0.02, (q1, best, previous)
        assert np.max(np.abs(np.subtract(best.q, previous))) < 0.02
        assert best.q[0] == pytest.approx(q1, abs=1e-9)
        np.testing.assert_allclose(fk(num, best.q), target, atol=1e-10)
        previous = np.array(best.q)
    assert previous[0] > math.pi


def test_path_through_q1_pi_at_the_limit(desc, numeric):
    """With the shipped limits q1 in [-pi, pi] the path cannot continue past
    pi: every step is either reported ('limits') or a valid configuration
    inside the limits that reaches the target; up to pi it follows the path
    continuously; past pi the only solutions inside the limits are on the
    other shoulder branch, and the first such step says so ('branch_switch')."""
    d = desc("enp3dof")
    solver = closed_form_for(d)
    num = numeric["enp3dof"]
    q1_values = np.linspace(2.9, 3.4, 51)
    previous = np.array([2.9, 0.4, 0.8])
    switches = 0
    for q1, target in zip(q1_values, path_targets(num, q1_values)):
        best = nearest_solution(d, solver.solve(target, d.parameter_vector()), previous)
        if best.status == "limits":
            assert best.q is None
            assert q1 > math.pi
            continue
        if best.status == "branch_switch":
            assert q1 > math.pi
            switches += 1
        else:
            assert best.status == "ok"
        assert within_limits(d, best.q)
        np.testing.assert_allclose(fk(num, best.q), target, atol=1e-10)
        if q1 <= math.pi:
            assert best.q[0] == pytest.approx(q1, abs=1e-9)
            assert np.max(np.abs(np.subtract(best.q, previous))) < 0.02
        previous = np.array(best.q)
    assert switches == 1  # reported once; then the new branch is followed continuously


# --------------------------------------------------------------------------
# numeric IK


def _numeric_case(numeric, name):
    num = numeric[name]
    d = num.model.desc
    lo, hi = limits_of(d)
    return num, d, lo, hi


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_numeric_ik_position(numeric, name):
    num, d, lo, hi = _numeric_case(numeric, name)
    rng = np.random.default_rng(25)
    span = hi - lo
    for _ in range(15):
        q = rng.uniform(lo + 0.1 * span, hi - 0.1 * span)
        target = fk(num, q)
        q0 = np.clip(q + rng.uniform(-0.3, 0.3, d.dof), lo, hi)
        result = numeric_ik(lambda v: num.evaluate("tool_pose", q=v), lambda v: num.evaluate("jacobian", q=v),
                            target, q0, lower=lo, upper=hi, mode="position")
        assert result.status == "ok", (name, q, result)
        assert result.error < 1e-9
        assert result.iterations < 200
        assert within_limits(d, result.q)
        np.testing.assert_allclose(fk(num, result.q), target, rtol=0, atol=1e-9)


def test_numeric_ik_pose_puma560(numeric):
    num, d, lo, hi = _numeric_case(numeric, "puma560")
    rng = np.random.default_rng(26)
    span = hi - lo
    for _ in range(10):
        q = rng.uniform(lo + 0.1 * span, hi - 0.1 * span)
        target = num.evaluate("tool_pose", q=q)
        q0 = np.clip(q + rng.uniform(-0.3, 0.3, d.dof), lo, hi)
        result = numeric_ik(lambda v: num.evaluate("tool_pose", q=v), lambda v: num.evaluate("jacobian", q=v),
                            target, q0, lower=lo, upper=hi, mode="pose")
        assert result.status == "ok", (q, result)
        assert result.error < 1e-9
        pose = num.evaluate("tool_pose", q=result.q)
        np.testing.assert_allclose(pose, target, atol=1e-9)


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_numeric_ik_unreachable(numeric, name):
    num, d, lo, hi = _numeric_case(numeric, name)
    target = np.array([10.0, 0.0, 0.0])
    result = numeric_ik(lambda v: num.evaluate("tool_pose", q=v), lambda v: num.evaluate("jacobian", q=v),
                        target, (lo + hi) / 2, lower=lo, upper=hi, mode="position", max_iterations=60)
    assert result.status == "not_converged"
    assert result.iterations == 60
    assert all(math.isfinite(v) for v in result.q)
    assert within_limits(d, result.q)
    assert math.isfinite(result.error) and result.error > 8.0


# --------------------------------------------------------------------------
# rotation_error


def rodrigues(axis, angle):
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k, a


def test_rotation_error_zero_for_equal_rotations():
    rng = np.random.default_rng(27)
    for _ in range(20):
        rot, _ = rodrigues(rng.normal(size=3), rng.uniform(0, math.pi))
        np.testing.assert_allclose(rotation_error(rot, rot), np.zeros(3), atol=1e-12)


@pytest.mark.parametrize("angle", [1e-10, 1e-5, 0.3, 1.0, 2.5, 3.0, math.pi - 1e-4])
def test_rotation_error_known_rotation(angle):
    rng = np.random.default_rng(28)
    for _ in range(10):
        current, _ = rodrigues(rng.normal(size=3), rng.uniform(0, math.pi))
        delta, axis = rodrigues(rng.normal(size=3), angle)
        # desired = delta * current: the error is delta's rotation vector
        np.testing.assert_allclose(rotation_error(current, delta @ current), angle * axis, atol=1e-8)


@pytest.mark.parametrize("axis", [(0, 0, 1), (1, 2, 3), (1, 0, 0)])
def test_rotation_error_at_pi(axis):
    delta, a = rodrigues(axis, math.pi)
    err = rotation_error(np.eye(3), delta)
    # at exactly pi both signs of the axis describe the same rotation
    assert min(np.linalg.norm(err - math.pi * a), np.linalg.norm(err + math.pi * a)) < 1e-7


@pytest.mark.parametrize(
    "axis",
    [(0, 0, 1), (1, 2, 3),
     (0, 0, -1), (0.3, -0.9, 0.2)],
)
def test_rotation_error_near_pi(axis):
    angle = math.pi - 1e-7
    delta, a = rodrigues(axis, angle)
    np.testing.assert_allclose(rotation_error(np.eye(3), delta), angle * a, atol=1e-6)


def test_modified_limits_copy_has_the_same_kinematics(robot_variant, desc):
    """The path test reuses the shipped arm's numeric model for the copy with
    wider waist limits: legitimate because only the limits differ."""
    path = robot_variant(lambda d: d["joints"][0]["limits"].__setitem__("position", ["-2*pi", "2*pi"]))
    copy, shipped = load_description(path), desc("enp3dof")
    assert [j.dh for j in copy.joints] == [j.dh for j in shipped.joints]
    assert copy.base == shipped.base and copy.tool == shipped.tool
    assert copy.parameters == shipped.parameters
    assert copy.joints[0].limits.upper == pytest.approx(TWO_PI)
