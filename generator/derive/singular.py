"""Singular configurations found numerically, for a robot whose symbolic
det J is not available (a non-square or large task Jacobian): seeded
samples of the joint space, a minimum search of the manipulability from the
worst ones (SciPy), and the minima merged into a few configurations.

Manipulability here is w(q) = sqrt(det(J J^T)) of the task rows of the
geometric Jacobian (units: m^k rad^l as its rows); the search minimises
det(J J^T) (smooth, where w is not at w = 0).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

#: Default budget of the search: samples of the joint space, minimum searches.
SAMPLES = 2000
STARTS = 32
#: A minimum is singular when sigma_min / sigma_max is below this.
SINGULAR_RATIO = 1e-6
#: Step (rad or m) of the test of which joints matter, and the rise of
#: sigma_min / (step sigma_max) above which a joint is said to matter.
JOINT_STEP = 1e-2
MATTERS = 1e-2
#: Two minima are one configuration when the joints that matter agree to this (rad or m).
MERGE = 5e-2
#: Revolute joints are sampled in their limits intersected with [-pi, pi].
TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class NumericSingularity:
    """One singular configuration: ``q`` (rad or m), its manipulability
    ``w`` and smallest singular value, and the 0-based joints whose value
    decides it (moving one of them alone leaves the singularity)."""

    q: tuple[float, ...]
    manipulability: float
    sigma_min: float
    sigma_ratio: float
    joints: tuple[int, ...]


def _sigmas(jacobian: np.ndarray) -> np.ndarray:
    return np.linalg.svd(jacobian, compute_uv=False)


def _angle_gap(a: float, b: float, revolute: bool) -> float:
    return abs(math.remainder(a - b, TWO_PI)) if revolute else abs(a - b)


def _canonical(q: np.ndarray, revolute: Sequence[bool]) -> np.ndarray:
    """Revolute angles wrapped to (-pi, pi] (the values reported)."""
    out = q.copy()
    for i, rev in enumerate(revolute):
        if rev:
            out[i] = math.remainder(out[i], TWO_PI)
    return out


def find_singularities(
    jacobian_fn: Callable[[np.ndarray], np.ndarray],
    lower: Sequence[float],
    upper: Sequence[float],
    revolute: Sequence[bool],
    *,
    samples: int = SAMPLES,
    starts: int = STARTS,
    seed: int = 0,
    most: int = 6,
) -> list[NumericSingularity]:
    """Singular configurations of the task Jacobian ``jacobian_fn(q)`` (k x n, k <= n).

    Args:
        jacobian_fn: q -> the task rows of the geometric Jacobian.
        lower, upper: joint limits (rad or m); revolute joints are searched
            in the limits intersected with [-pi, pi].
        revolute: per joint, whether it turns (its values wrap at 2 pi).
        samples, starts, seed: seeded uniform samples; minimum searches
            (L-BFGS-B in the box) from the ``starts`` of least manipulability.
        most: at most this many configurations, least manipulability first.

    Returns:
        The distinct singular minima (sigma_min / sigma_max below
        :data:`SINGULAR_RATIO`); empty when no minimum is singular.
    """
    from scipy.optimize import minimize

    lo = np.array([max(low, -math.pi) if r else low for low, r in zip(lower, revolute)], float)
    hi = np.array([min(u, math.pi) if r else u for u, r in zip(upper, revolute)], float)
    rng = np.random.default_rng(seed)
    points = rng.uniform(lo, hi, size=(samples, len(lo)))

    def gram(q: np.ndarray) -> float:
        jac = jacobian_fn(q)
        return float(np.linalg.det(jac @ jac.T))

    values = np.array([gram(q) for q in points])
    scale = float(np.median(np.abs(values))) or 1.0
    found: list[NumericSingularity] = []
    for index in np.argsort(values)[:starts]:
        result = minimize(lambda x: gram(x) / scale, points[index], method="L-BFGS-B",
                          bounds=list(zip(lo, hi)), options={"ftol": 1e-16, "gtol": 1e-12, "maxiter": 200})
        q = np.asarray(result.x, float)
        sig = _sigmas(jacobian_fn(q))
        ratio = float(sig[-1] / sig[0]) if sig[0] > 0 else 0.0
        if ratio > SINGULAR_RATIO:
            continue
        joints = _joints_that_matter(jacobian_fn, q, sig[0], lo, hi)
        q = _canonical(q, revolute)
        same = next((s for s in found if s.joints == joints and all(
            _angle_gap(q[j], s.q[j], revolute[j]) < MERGE for j in joints)), None)
        entry = NumericSingularity(tuple(float(v) for v in q), float(math.sqrt(max(gram(q), 0.0))),
                                   float(sig[-1]), ratio, joints)
        if same is None:
            found.append(entry)
        elif entry.sigma_ratio < same.sigma_ratio:
            found[found.index(same)] = entry
    # a few of each kind (the joints that matter) before more of one kind
    found.sort(key=lambda s: (len(s.joints) == 0, len(s.joints), s.joints, s.sigma_ratio))
    chosen: list[NumericSingularity] = []
    for rank in range(most):
        for kind in dict.fromkeys(s.joints for s in found):
            same = [s for s in found if s.joints == kind]
            if rank < len(same) and len(chosen) < most:
                chosen.append(same[rank])
    chosen.sort(key=lambda s: (len(s.joints) == 0, len(s.joints), s.joints, s.sigma_ratio))
    return chosen


def _joints_that_matter(jacobian_fn: Callable[[np.ndarray], np.ndarray], q: np.ndarray, sigma_max: float,
                        lo: np.ndarray, hi: np.ndarray) -> tuple[int, ...]:
    """The joints j for which moving j alone by :data:`JOINT_STEP` (inside
    the box) raises sigma_min by more than MATTERS * step * sigma_max."""
    joints = []
    for j in range(len(q)):
        rise = 0.0
        for sign in (1.0, -1.0):
            moved = q.copy()
            moved[j] = min(max(moved[j] + sign * JOINT_STEP, lo[j]), hi[j])
            if moved[j] == q[j]:
                continue
            rise = max(rise, float(_sigmas(jacobian_fn(moved))[-1]) / (abs(moved[j] - q[j]) * sigma_max))
        if rise > MATTERS:
            joints.append(j)
    return tuple(joints)
