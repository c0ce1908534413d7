"""Inverse kinematics: closed forms where the structure allows, damped least
squares for any robot.

Every solver returns a status instead of NaN:

* ``ok``: a solution that reaches the target (within tolerance);
* ``singular``: a solution, but at a singular configuration (two branches
  coincide or a joint is undetermined; the undetermined joint keeps its
  previous value);
* ``unreachable``: the target lies outside the workspace; ``q`` is None;
* ``limits``: a solution exists but violates the joint limits;
* ``branch_switch``: (path following) the branch nearest the previous
  configuration violates the joint limits, so another branch was chosen:
  the returned solution is valid but the motion jumps;
* ``not_converged``: the numeric solver did not meet its tolerance;
* ``not_finite``: (closed forms) finite inputs, but the computation
  overflowed (e.g. lengths near the double range); ``q`` is None.

A closed form checks the target against the arm's reach before it computes
anything, and verifies every solution by the structure's forward kinematics
(each coordinate within :data:`VERIFY_TOLERANCE` times the arm's size): a
solution that misses the target is ``unreachable``, never ``ok`` or
``singular``. A non-finite target or length raises ValueError.

Closed forms:

* ``enp3dof``: the thesis arm (modified DH, Table 3.1 structure with tool
  point [l3, 0, 0]), equations III-7, III-9, III-10, III-11, four branches.
  The shoulder sign is the +/- of III-7, the elbow sign the +/- of III-9.
* ``planar2r``: the textbook planar two-link arm (standard DH), two branches.

A closed form applies to any robot whose DH structure matches, whatever the
numeric values; :func:`closed_form_for` finds it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..describe.robot import RobotDescription

TWO_PI = 2.0 * math.pi
#: A closed-form solution must reach the target within this fraction of the
#: arm's size in every coordinate (the C closed form uses the same bound).
VERIFY_TOLERANCE = 5e-10


@dataclass(frozen=True)
class IKSolution:
    """One IK branch. ``q`` is None when the status is ``unreachable``."""

    branch: str
    status: str
    q: tuple[float, ...] | None


@dataclass(frozen=True)
class NumericIKResult:
    """Outcome of the damped-least-squares solver."""

    status: str
    q: tuple[float, ...]
    iterations: int
    error: float


# --------------------------------------------------------------------------
# closed forms


def enp3dof_ik(
    target: Sequence[float], l01: float, d2: float, l2: float, l3: float, *, eps: float = 1e-12
) -> list[IKSolution]:
    """All four branches of the thesis arm's closed-form IK (III-7..III-11).

    Args:
        target: tool point (rx, ry, rz) in Sigma_0, m.
        l01: l0 + l1, height of the shoulder plane, m.
        d2: shoulder offset, m.
        l2, l3: upper-arm and forearm lengths, m.

    Returns:
        Four :class:`IKSolution` in branch order (shoulder+, elbow+),
        (shoulder+, elbow-), (shoulder-, elbow+), (shoulder-, elbow-).
    """
    rx, ry, rz = (float(v) for v in target)
    _require_finite((rx, ry, rz), (l01, d2, l2, l3))
    labels = [f"shoulder{s1}/elbow{s3}" for s1 in "+-" for s3 in "+-"]
    w = rz - l01
    # reach first, without squaring: the tool point lies within
    # sqrt(d2^2 + (|l2| + |l3|)^2) <= reach of the shoulder (0, 0, l01)
    reach = abs(d2) + abs(l2) + abs(l3)
    if not (abs(rx) <= reach and abs(ry) <= reach and abs(w) <= reach):
        return [IKSolution(label, "unreachable", None) for label in labels]
    tol = VERIFY_TOLERANCE * (abs(l01) + reach)

    def verified(label: str, status: str, q: tuple[float, float, float]) -> IKSolution:
        if not all(map(math.isfinite, q)):
            return IKSolution(label, "not_finite", None)
        c1, s1 = math.cos(q[0]), math.sin(q[0])
        arm = l2 * math.cos(q[1]) + l3 * math.cos(q[1] + q[2])
        fk = (c1 * arm - d2 * s1, s1 * arm + d2 * c1, l01 - l2 * math.sin(q[1]) - l3 * math.sin(q[1] + q[2]))
        return _checked(label, status, q, fk, (rx, ry, rz), tol)

    rho2 = rx * rx + ry * ry
    scale = max(1.0, rho2, rz * rz)
    s_sq = rho2 - d2 * d2
    r2 = s_sq + w * w  # distance^2 from the shoulder in the arm plane (III-8)
    two_l2l3 = 2.0 * l2 * l3
    c3_num = r2 - l2 * l2 - l3 * l3  # = 2 l2 l3 C3 (III-8)
    # III-10, k = 2 l2 l3 S3, in the factored form that avoids cancellation:
    k_sq = (two_l2l3 - c3_num) * (two_l2l3 + c3_num)
    if s_sq < -eps * scale or k_sq < -eps * scale * scale or two_l2l3 == 0.0:
        return [IKSolution(label, "unreachable", None) for label in labels]
    s = math.sqrt(max(s_sq, 0.0))
    k = math.sqrt(max(k_sq, 0.0))
    phi = math.atan2(-rx, ry)
    # singular where a square root vanishes; sqrt amplifies rounding of its
    # argument to ~1e-8, so compare the arguments (relative 1e-12) instead
    singular_shoulder = s_sq <= 1e-12 * scale
    singular_elbow = k_sq <= 1e-12 * max(1.0, two_l2l3 * two_l2l3) * scale
    out = []
    for sign1 in (1.0, -1.0):
        q1 = phi + sign1 * math.atan2(s, d2)  # III-7
        u = math.cos(q1) * rx + math.sin(q1) * ry
        for sign3 in (1.0, -1.0):
            q3 = sign3 * math.atan2(k, c3_num)  # III-9
            a = l3 * math.cos(q3) + l2
            b = l3 * math.sin(q3)
            if a * a + b * b <= 1e-18 * max(1.0, l2 * l2):
                status, q2 = "singular", 0.0
            else:
                q2 = math.atan2(-w * a - u * b, u * a - w * b)  # III-11
                status = "singular" if (singular_shoulder or singular_elbow) else "ok"
            label = f"shoulder{'+' if sign1 > 0 else '-'}/elbow{'+' if sign3 > 0 else '-'}"
            out.append(verified(label, status, (_wrap(q1), _wrap(q2), _wrap(q3))))
    return out


def planar2r_ik(target: Sequence[float], l1: float, l2: float) -> list[IKSolution]:
    """Both branches of the planar 2R arm's IK (target x, y in the base frame)."""
    x, y = float(target[0]), float(target[1])
    _require_finite((x, y), (l1, l2))
    labels = ["elbow+", "elbow-"]
    reach = abs(l1) + abs(l2)
    if not (abs(x) <= reach and abs(y) <= reach):  # reach first, without squaring
        return [IKSolution(label, "unreachable", None) for label in labels]
    tol = VERIFY_TOLERANCE * reach
    c2_num = x * x + y * y - l1 * l1 - l2 * l2
    two = 2.0 * l1 * l2
    k_sq = (two - c2_num) * (two + c2_num)
    if k_sq < -1e-12 * max(1.0, two * two) or two == 0.0:
        return [IKSolution(label, "unreachable", None) for label in labels]
    k = math.sqrt(max(k_sq, 0.0))
    out = []
    for sign, label in ((1.0, labels[0]), (-1.0, labels[1])):
        q2 = sign * math.atan2(k, c2_num)
        q1 = math.atan2(y, x) - math.atan2(l2 * math.sin(q2), l1 + l2 * math.cos(q2))
        status = "singular" if k_sq <= 1e-12 * max(1.0, two * two) else "ok"
        if x * x + y * y <= 1e-18:
            status = "singular"
        q = (_wrap(q1), _wrap(q2))
        if not all(map(math.isfinite, q)):
            out.append(IKSolution(label, "not_finite", None))
            continue
        fk = (l1 * math.cos(q[0]) + l2 * math.cos(q[0] + q[1]), l1 * math.sin(q[0]) + l2 * math.sin(q[0] + q[1]))
        out.append(_checked(label, status, q, fk, (x, y), tol))
    return out


def _require_finite(target: Sequence[float], lengths: Sequence[float]) -> None:
    if not all(map(math.isfinite, target)):
        raise ValueError(f"closed-form IK: the target {tuple(target)} is not finite")
    if not all(map(math.isfinite, lengths)):
        raise ValueError(f"closed-form IK: a length of {tuple(lengths)} is not finite")


def _checked(label: str, status: str, q: tuple[float, ...], fk: Sequence[float], target: Sequence[float],
             tol: float) -> IKSolution:
    """The solution if its forward kinematics ``fk`` reaches ``target`` (each
    coordinate within ``tol``), else ``unreachable``; ``not_finite`` on overflow."""
    if not all(map(math.isfinite, fk)):
        return IKSolution(label, "not_finite", None)
    if all(abs(a - b) <= tol for a, b in zip(fk, target)):
        return IKSolution(label, status, q)
    return IKSolution(label, "unreachable", None)


def _wrap(angle: float) -> float:
    """Angle in (-pi, pi]."""
    wrapped = math.remainder(angle, TWO_PI)
    return math.pi if wrapped == -math.pi else wrapped


@dataclass(frozen=True)
class ClosedForm:
    """A closed-form IK bound to a robot: ``solve(target, p) -> branches``."""

    name: str
    branches: tuple[str, ...]
    solve: Callable[[Sequence[float], np.ndarray], list[IKSolution]]


def _is_zero(expr: sp.Expr) -> bool:
    return sp.simplify(expr) == 0


def _structure_enp3dof(desc: RobotDescription) -> ClosedForm | None:
    if desc.dof != 3 or desc.convention != "modified":
        return None
    if any(j.type != "revolute" for j in desc.joints):
        return None
    if desc.base != sp.eye(4):
        return None
    r1, r2, r3 = (j.dh for j in desc.joints)
    q = desc.joint_symbols
    zero_checks = [r1.a, r1.alpha, r2.a, r2.alpha + sp.pi / 2, r3.alpha, r3.d,
                   r1.theta - q[0], r2.theta - q[1], r3.theta - q[2]]
    if not all(_is_zero(e) for e in zero_checks):
        return None
    tool = desc.tool
    if tool[:3, :3] != sp.eye(3) or tool[1, 3] != 0 or tool[2, 3] != 0:
        return None
    exprs = (r1.d, r2.d, r3.a, tool[0, 3])
    symbols = desc.parameter_symbols
    fns = [sp.lambdify([symbols], e, modules="math") for e in exprs]

    def solve(target: Sequence[float], p: np.ndarray) -> list[IKSolution]:
        l01, d2, l2, l3 = (float(f(list(p))) for f in fns)
        return enp3dof_ik(target, l01, d2, l2, l3)

    branches = tuple(f"shoulder{a}/elbow{b}" for a in "+-" for b in "+-")
    return ClosedForm("enp3dof", branches, solve)


def _structure_planar2r(desc: RobotDescription) -> ClosedForm | None:
    if desc.dof != 2 or desc.convention != "standard":
        return None
    if any(j.type != "revolute" for j in desc.joints):
        return None
    if desc.base != sp.eye(4) or desc.tool != sp.eye(4):
        return None
    q = desc.joint_symbols
    r1, r2 = (j.dh for j in desc.joints)
    if not all(_is_zero(e) for e in (r1.alpha, r2.alpha, r1.d, r2.d, r1.theta - q[0], r2.theta - q[1])):
        return None
    symbols = desc.parameter_symbols
    fns = [sp.lambdify([symbols], e, modules="math") for e in (r1.a, r2.a)]

    def solve(target: Sequence[float], p: np.ndarray) -> list[IKSolution]:
        l1, l2 = (float(f(list(p))) for f in fns)
        return planar2r_ik(target, l1, l2)

    return ClosedForm("planar2r", ("elbow+", "elbow-"), solve)


def closed_form_for(desc: RobotDescription) -> ClosedForm | None:
    """The closed-form IK whose structure matches ``desc``, if any."""
    for finder in (_structure_enp3dof, _structure_planar2r):
        found = finder(desc)
        if found is not None:
            return found
    return None


def within_limits(desc: RobotDescription, q: Sequence[float], tol: float = 1e-9) -> bool:
    """Whether ``q`` respects the position limits of every joint."""
    return all(j.limits.lower - tol <= v <= j.limits.upper + tol for j, v in zip(desc.joints, q))


def unwrap_near(desc: RobotDescription, q: Sequence[float], reference: Sequence[float]) -> tuple[float, ...] | None:
    """Shift revolute angles by multiples of 2 pi to be nearest ``reference``
    while staying inside the joint limits (no 2 pi jumps along a path).

    Returns None when no shift keeps a joint inside its limits.
    """
    result = []
    for joint, value, ref in zip(desc.joints, q, reference):
        if joint.type != "revolute":
            if not joint.limits.lower - 1e-9 <= value <= joint.limits.upper + 1e-9:
                return None
            result.append(float(value))
            continue
        base = value + TWO_PI * round((ref - value) / TWO_PI)
        candidates = sorted((base + TWO_PI * k for k in (-1, 0, 1)), key=lambda c: abs(c - ref))
        chosen = next(
            (c for c in candidates if joint.limits.lower - 1e-9 <= c <= joint.limits.upper + 1e-9), None
        )
        if chosen is None:
            return None
        result.append(chosen)
    return tuple(result)


def nearest_solution(
    desc: RobotDescription, solutions: Sequence[IKSolution], reference: Sequence[float]
) -> IKSolution:
    """The branch nearest ``reference`` (previous configuration on a path),
    unwrapped so that revolute joints do not jump by 2 pi.

    Returns a solution with status ``unreachable`` if no branch exists, or
    ``limits`` if every branch violates the joint limits.
    """
    best: IKSolution | None = None
    best_distance = math.inf
    any_reachable = False
    free_best, free_distance = None, math.inf
    for sol in solutions:
        if sol.q is None:
            continue
        any_reachable = True
        free = [v + TWO_PI * round((r - v) / TWO_PI) if j.type == "revolute" else v
                for j, v, r in zip(desc.joints, sol.q, reference)]
        if math.dist(free, reference) < free_distance:
            free_best, free_distance = sol.branch, math.dist(free, reference)
        shifted = unwrap_near(desc, sol.q, reference)
        if shifted is None:
            continue
        distance = math.dist(shifted, reference)
        if distance < best_distance:
            best, best_distance = IKSolution(sol.branch, sol.status, shifted), distance
    if best is not None:
        if best.branch != free_best and best_distance > free_distance + 1e-9:
            return IKSolution(best.branch, "branch_switch", best.q)
        return best
    status = "limits" if any_reachable else "unreachable"
    return IKSolution("none", status, None)


# --------------------------------------------------------------------------
# numeric IK


def rotation_error(current: np.ndarray, desired: np.ndarray) -> np.ndarray:
    """Rotation vector (axis * angle) of desired * current^T, in the base frame."""
    error = desired @ current.T
    cos_angle = max(-1.0, min(1.0, (np.trace(error) - 1.0) / 2.0))
    angle = math.acos(cos_angle)
    vee = np.array([error[2, 1] - error[1, 2], error[0, 2] - error[2, 0], error[1, 0] - error[0, 1]])
    if angle < 1e-9:
        return 0.5 * vee
    if math.pi - angle < 1e-6:
        # near pi: axis from the symmetric part
        sym = (error + np.eye(3)) / 2.0
        axis = sym[:, int(np.argmax(np.diag(sym)))]
        axis = axis / np.linalg.norm(axis)
        if float(axis @ vee) < 0.0:  # the symmetric part fixes the axis up to sign
            axis = -axis
        return angle * axis
    return angle / (2.0 * math.sin(angle)) * vee


def numeric_ik(
    pose_fn: Callable[[np.ndarray], np.ndarray],
    jacobian_fn: Callable[[np.ndarray], np.ndarray],
    target: np.ndarray,
    q0: Sequence[float],
    *,
    lower: Sequence[float],
    upper: Sequence[float],
    mode: str = "position",
    tolerance: float = 1e-10,
    max_iterations: int = 200,
    damping: float = 1e-3,
    position_weight: float = 1.0,
    orientation_weight: float = 1.0,
) -> NumericIKResult:
    """Damped least squares (Levenberg-Marquardt) IK from ``q0``.

    Args:
        pose_fn: q -> tool pose (4, 4).
        jacobian_fn: q -> geometric Jacobian (6, n).
        target: position (3,) for ``mode='position'``, pose (4, 4) for ``'pose'``.
        q0: initial guess.
        lower, upper: joint limits (the iterate is kept inside).
        mode: ``position`` or ``pose``.
        tolerance: on the norm of the task error (m, and rad for pose).
        max_iterations: iteration limit.
        damping: initial damping factor lambda (adapted each step).
        position_weight, orientation_weight: ``mode='pose'`` only: the weights
            (1/m, 1/rad) of the position and orientation rows of the error and
            of the Jacobian, as the C ``<robot>_ik_pose``; the tolerance is then
            on the weighted norm. Finite, >= 0, not both 0.

    Returns:
        :class:`NumericIKResult`; status ``ok`` or ``not_converged``.
    """
    q = np.clip(np.asarray(q0, dtype=float), lower, upper)
    lo, hi = np.asarray(lower, float), np.asarray(upper, float)
    target = np.asarray(target, dtype=float)
    weights = np.ones(3)
    if mode == "pose":
        if not (all(math.isfinite(w) and w >= 0.0 for w in (position_weight, orientation_weight))
                and (position_weight > 0.0 or orientation_weight > 0.0)):
            raise ValueError("numeric_ik: the weights must be finite, >= 0 and not both 0")
        weights = np.repeat([float(position_weight), float(orientation_weight)], 3)

    def error_at(qv: np.ndarray) -> np.ndarray:
        pose = pose_fn(qv)
        if mode == "position":
            return target - pose[:3, 3]
        return weights * np.concatenate([target[:3, 3] - pose[:3, 3],
                                         rotation_error(pose[:3, :3], target[:3, :3])])

    rows = slice(0, 3) if mode == "position" else slice(0, 6)
    err = error_at(q)
    norm = float(np.linalg.norm(err))
    lam = damping
    for iteration in range(1, max_iterations + 1):
        if not math.isfinite(norm):
            break
        if norm <= tolerance:
            return NumericIKResult("ok", tuple(q), iteration - 1, norm)
        jac = weights[:, None] * jacobian_fn(q)[rows]
        jjt = jac @ jac.T
        step = jac.T @ np.linalg.solve(jjt + (lam * lam) * np.eye(jjt.shape[0]), err)
        candidate = np.clip(q + step, lo, hi)
        cand_err = error_at(candidate)
        cand_norm = float(np.linalg.norm(cand_err))
        if cand_norm < norm:
            q, err, norm = candidate, cand_err, cand_norm
            lam = max(lam * 0.3, 1e-9)
        else:
            lam = min(lam * 4.0, 1e3)
    status = "ok" if norm <= tolerance else "not_converged"
    return NumericIKResult(status, tuple(q), max_iterations, norm)


# --------------------------------------------------------------------------
# the numeric solutions of ``ik --all``: reach and distinct solutions

#: Two numeric solutions are one when every joint agrees to this (rad or m,
#: revolute angles compared modulo 2 pi): the solver meets 1e-10 m in the
#: task, which fixes the joints far better than this.
DISTINCT_TOLERANCE = 1e-6


def _value(expr: sp.Expr, names: dict[str, float], joint_value: float) -> float:
    """``expr`` with parameters by name and any joint variable at ``joint_value``."""
    subs = {s: names.get(s.name, joint_value) for s in expr.free_symbols}
    return float(sp.sympify(expr).subs(subs))


def reach(desc: RobotDescription, p: Sequence[float]) -> tuple[np.ndarray, float]:
    """A ball that holds every tool position: its centre (the base frame's
    origin, m) and radius (m): the sum of the distances between successive
    frame origins (sqrt(a^2 + d^2) of a DH row; |xyz| of an origin, plus the
    farther limit of a prismatic joint) and the tool offset's length. A
    target farther from the centre cannot be reached."""
    names = {par.name: float(v) for par, v in zip(desc.parameters, p)}
    radius = 0.0
    for joint in desc.joints:
        ends = (joint.limits.lower, joint.limits.upper) if joint.type == "prismatic" else (0.0,)
        if joint.dh is not None:
            a = abs(_value(joint.dh.a, names, 0.0))
            d = max(abs(_value(joint.dh.d, names, v)) for v in ends)
            radius += math.hypot(a, d)
        else:
            place = joint.placement
            radius += math.sqrt(sum(_value(c, names, 0.0) ** 2 for c in place.xyz))
            if joint.type == "prismatic":
                radius += max(abs(v) for v in ends)
    tool = np.array([[_value(desc.tool[i, 3], names, 0.0)] for i in range(3)]).ravel()
    radius += float(np.linalg.norm(tool))
    centre = np.array([_value(desc.base[i, 3], names, 0.0) for i in range(3)])
    return centre, radius


def outside_reach(desc: RobotDescription, p: Sequence[float], target: Sequence[float]) -> bool:
    """Whether ``target`` (m) lies outside :func:`reach`'s ball (beyond
    rounding: 1e-9 of the radius)."""
    centre, radius = reach(desc, p)
    return float(np.linalg.norm(np.asarray(target, float) - centre)) > radius * (1.0 + 1e-9) + 1e-12


def wrap_to_limits(desc: RobotDescription, q: Sequence[float]) -> tuple[float, ...] | None:
    """``q`` with each revolute angle moved by a multiple of 2 pi into its
    limits (into (-pi, pi] where the limits allow, else the shift nearest
    it); None when a joint cannot be placed inside its limits."""
    out = []
    for joint, value in zip(desc.joints, q):
        lo, hi = joint.limits.lower - 1e-9, joint.limits.upper + 1e-9
        if joint.type != "revolute":
            if not lo <= value <= hi:
                return None
            out.append(float(value))
            continue
        base = _wrap(float(value))
        choice = next((base + TWO_PI * k for k in (0, -1, 1, -2, 2) if lo <= base + TWO_PI * k <= hi), None)
        if choice is None:
            return None
        out.append(choice)
    return tuple(out)


def same_configuration(desc: RobotDescription, a: Sequence[float], b: Sequence[float],
                       tol: float = DISTINCT_TOLERANCE) -> bool:
    """Whether ``a`` and ``b`` agree in every joint to ``tol`` (revolute
    angles modulo 2 pi)."""
    for joint, x, y in zip(desc.joints, a, b):
        gap = abs(math.remainder(x - y, TWO_PI)) if joint.type == "revolute" else abs(x - y)
        if gap > tol:
            return False
    return True


def distinct_solutions(desc: RobotDescription, solutions: Sequence[Sequence[float]],
                       tol: float = DISTINCT_TOLERANCE) -> list[tuple[float, ...]]:
    """The solutions wrapped to the joint limits (:func:`wrap_to_limits`),
    those outside dropped, duplicates (to ``tol``, modulo 2 pi) merged; in
    the order first found."""
    kept: list[tuple[float, ...]] = []
    for q in solutions:
        wrapped = wrap_to_limits(desc, q)
        if wrapped is not None and not any(same_configuration(desc, wrapped, k, tol) for k in kept):
            kept.append(wrapped)
    return kept
