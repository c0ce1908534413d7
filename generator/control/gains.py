"""Model-based controller gains (thesis IV.4, IV.7 and Table 4.4, I-82).

Each joint is treated as the decoupled second- or third-order system of
IV.2 / IV.6 with inertia A_j = Gr^2 Ma_j + a_j, where a_j is the largest
diagonal entry M_jj(q) of the rigid-body mass matrix over the joint-limit
box (the worst case for the closed-loop poles):

* PD, double real pole at -omega (IV.4), damping ratio zeta allowed:
  Kp = A omega^2,  Kd = 2 zeta A omega - Gr^2 Va
* PID, triple real pole at -omega (the thesis' IV.7 swaps the Ki and Kd
  expressions; Table 4.4 follows the corrected form):
  Kp = 3 A omega^2,  Ki = A omega^3,  Kd = 3 A omega - Gr^2 Va
* computed torque (I-82): Kp = omega^2, Kd = 2 zeta omega (model-independent).

The gains are on the joint side (torque per joint error); the thesis' Kp,
Ki, Kd act on the joint torque G_r tau_m.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp
from scipy.optimize import minimize

from ..derive.fastsym import memoised_diff
from ..derive.model import RobotModel


@dataclass(frozen=True)
class InertiaBound:
    """max_q M_jj(q) over the joint-limit box and where it is reached."""

    joint: int
    value: float
    q: tuple[float, ...]
    variables: tuple[str, ...]


@dataclass(frozen=True)
class JointGains:
    """Gains of one joint."""

    joint: int
    a: float
    inertia: float
    kp: float
    ki: float
    kd: float
    q_at_max: tuple[float, ...]


def max_diagonal_inertia(model: RobotModel, joint: int, *, seed: int = 0) -> InertiaBound:
    """Global maximum of M_jj over the joint-limit box.

    M_jj is smooth; its maximum is sought from the best points of a grid
    (5 points per variable up to 2 variables, 3 up to 4, 2 beyond) plus 16
    random points: the 12 best are refined by bounded L-BFGS-B with the
    exact gradient (the function and gradient are compiled once, with CSE).
    Revolute limits wider than one turn are cut to [-pi, pi] (M is 2 pi
    periodic in revolute angles).
    """
    desc = model.desc
    dyn = model.dynamics("lagrange")
    entry = sp.Matrix(dyn.M)[joint, joint]
    p = desc.parameter_vector()
    subs = dict(zip(desc.parameter_symbols, p))
    entry_num = entry.xreplace({k: sp.Float(v) for k, v in subs.items()})
    variables = [s for s in model.q if s in entry_num.free_symbols]
    q_default = np.zeros(desc.dof)
    bounds = []
    for s in variables:
        index = model.q.index(s)
        lim = desc.joints[index].limits
        lo, hi = lim.lower, lim.upper
        if desc.joints[index].type == "revolute":
            lo, hi = max(lo, -np.pi), min(hi, np.pi)
        bounds.append((lo, hi))
    if not variables:
        value = float(entry_num)
        return InertiaBound(joint, value, tuple(float(v) for v in q_default), ())
    f = sp.lambdify([variables], entry_num, modules="math", cse=True)
    with memoised_diff():  # the same derivatives; repeated subtrees differentiated once
        gradient = [sp.diff(entry_num, v) for v in variables]
    grad = sp.lambdify([variables], gradient, modules="math", cse=True)

    def objective(x: np.ndarray) -> tuple[float, np.ndarray]:
        return -float(f(list(x))), -np.array(grad(list(x)), dtype=float)

    rng = np.random.default_rng(seed)
    per_axis = 5 if len(variables) <= 2 else (3 if len(variables) <= 4 else 2)
    grids = [np.linspace(lo, hi, per_axis) for lo, hi in bounds]
    candidates = [np.array(c) for c in itertools.product(*grids)]
    candidates += [np.array([rng.uniform(lo, hi) for lo, hi in bounds]) for _ in range(16)]
    candidates.sort(key=lambda x: -float(f(list(x))))
    starts = candidates[:12]
    best_x, best_v = starts[0], -np.inf
    for x0 in starts:
        res = minimize(objective, x0, jac=True, method="L-BFGS-B", bounds=bounds)
        if -res.fun > best_v:
            best_v, best_x = -float(res.fun), res.x
    q_best = q_default.copy()
    for s, v in zip(variables, best_x):
        q_best[model.q.index(s)] = float(v)
    return InertiaBound(joint, best_v, tuple(float(v) for v in q_best), tuple(str(v) for v in variables))


def inertia_bounds(model: RobotModel) -> list[InertiaBound]:
    """:func:`max_diagonal_inertia` of every joint (what the PD and PID gains
    share: compute it once and pass it to :func:`controller_gains`)."""
    return [max_diagonal_inertia(model, j) for j in range(model.desc.dof)]


def _drive_numbers(model: RobotModel, joint: int) -> tuple[float, float]:
    """(Gr^2 Ma, Gr^2 Va) of a joint at the default parameters (0 without a drive)."""
    drive = model.desc.joints[joint].drive
    if drive is None:
        return 0.0, 0.0
    subs = model.desc.default_substitutions()
    ratio2 = drive.gear_ratio**2
    return float((ratio2 * drive.rotor_inertia).subs(subs)), float((ratio2 * drive.rotor_damping).subs(subs))


def controller_gains(
    model: RobotModel, controller: str, omega: float, zeta: float = 1.0,
    *, bounds: Sequence[InertiaBound] | None = None,
) -> list[JointGains]:
    """Gains of every joint for ``pd``, ``pid`` or ``ctc`` (computed torque).

    Args:
        bounds: the joints' inertia bounds from :func:`inertia_bounds`
            (computed here when not given).

    Raises:
        ValueError: unknown controller, or omega/zeta not positive.
    """
    if controller not in ("pd", "pid", "ctc"):
        raise ValueError(f"unknown controller {controller!r} (pd, pid or ctc)")
    if not omega > 0 or not zeta > 0:
        raise ValueError("omega and zeta must be positive")
    result = []
    for j in range(model.desc.dof):
        if controller == "ctc":
            result.append(JointGains(j + 1, 0.0, 1.0, omega**2, 0.0, 2 * zeta * omega, ()))
            continue
        bound = bounds[j] if bounds is not None else max_diagonal_inertia(model, j)
        armature, damping = _drive_numbers(model, j)
        inertia = armature + bound.value
        if controller == "pd":
            kp, ki, kd = inertia * omega**2, 0.0, 2 * zeta * inertia * omega - damping
        else:
            kp, ki, kd = 3 * inertia * omega**2, inertia * omega**3, 3 * inertia * omega - damping
        result.append(JointGains(j + 1, bound.value, inertia, kp, ki, kd, bound.q))
    return result
