"""Model-based controller gains (thesis IV.4, IV.7 and Table 4.4, I-82).

Each joint is treated as the decoupled second- or third-order system of
IV.2 / IV.6 with inertia A_j = Gr^2 Ma_j + a_j, where a_j is the largest
diagonal entry M_jj(q) of the rigid-body mass matrix over the joint-limit
box (the worst case for the closed-loop poles), or, when asked, M_jj at a
stated configuration (``at``) or its maximum over a stated region
(``region``; the thesis' Tables 4.3/4.4 are M_jj of its III-25 model at
q2 = -20 deg, q3 = 25 deg, see the README's thesis notes):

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
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp
from scipy.optimize import minimize

from ..derive.model import NumericModel, RobotModel
from ..derive.numeric import lambdify_matrix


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


class DiagonalInertia:
    """The diagonal of the rigid-body mass matrix at the default parameters,
    compiled once (with CSE) as ``f(q) -> (M_00, ..., M_nn)``; its gradient
    is taken by complex steps through the same compiled code, exact to
    rounding, with no symbolic derivative (differentiating M_jj symbolically
    took most of the generation time of a 7-DOF arm)."""

    #: complex-step size: the derivative's error is O(h^2), the value's none
    STEP = 1e-30

    def __init__(self, model: RobotModel) -> None:
        desc = model.desc
        mass = sp.Matrix(model.dynamics("lagrange").M)
        numbers = {k: sp.Float(v) for k, v in zip(desc.parameter_symbols, desc.parameter_vector())}
        self.entries = [mass[j, j].xreplace(numbers) for j in range(desc.dof)]
        self.q = model.q
        self._f = lambdify_matrix([model.q], sp.Matrix(self.entries))

    def variables(self, joint: int) -> list[int]:
        """Indices of the joint angles M_jj depends on."""
        free = self.entries[joint].free_symbols
        return [i for i, s in enumerate(self.q) if s in free]

    def value(self, joint: int, q: np.ndarray) -> float:
        return float(self._f(q).reshape(-1)[joint])

    def value_and_gradient(self, joint: int, q: np.ndarray, variables: Sequence[int]) -> tuple[float, np.ndarray]:
        gradient = np.empty(len(variables))
        for k, index in enumerate(variables):
            stepped = q.astype(complex)
            stepped[index] += 1j * self.STEP
            gradient[k] = self._f(stepped).reshape(-1)[joint].imag / self.STEP
        return self.value(joint, q), gradient


def max_diagonal_inertia(model: RobotModel, joint: int, *, seed: int = 0,
                         diagonal: DiagonalInertia | None = None,
                         region: Mapping[int, tuple[float, float]] | None = None) -> InertiaBound:
    """Global maximum of M_jj over the joint-limit box.

    M_jj is smooth; its maximum is sought from the best points of a grid
    (5 points per variable up to 2 variables, 3 up to 4, 2 beyond) plus 16
    random points: the 12 best are refined by bounded L-BFGS-B with the
    exact (complex-step) gradient. Revolute limits wider than one turn are
    cut to [-pi, pi] (M is 2 pi periodic in revolute angles). ``diagonal``
    shares one compiled diagonal between the joints. ``region`` (joint index
    -> (lo, hi), see :func:`check_region`) replaces those joints' limits; a
    range with lo == hi fixes the angle.
    """
    desc = model.desc
    diagonal = DiagonalInertia(model) if diagonal is None else diagonal
    region = dict(region or {})
    q_default = np.zeros(desc.dof)
    for index, (lo, hi) in region.items():
        if lo == hi:
            q_default[index] = lo
    indices = [i for i in diagonal.variables(joint) if not (i in region and region[i][0] == region[i][1])]
    if not indices:
        return InertiaBound(joint, diagonal.value(joint, q_default), tuple(float(v) for v in q_default), ())
    bounds = []
    for index in indices:
        if index in region:
            bounds.append(region[index])
            continue
        lim = desc.joints[index].limits
        lo, hi = lim.lower, lim.upper
        if desc.joints[index].type == "revolute":
            lo, hi = max(lo, -np.pi), min(hi, np.pi)
        bounds.append((lo, hi))

    def full(x: np.ndarray) -> np.ndarray:
        q = q_default.copy()
        q[indices] = x
        return q

    def objective(x: np.ndarray) -> tuple[float, np.ndarray]:
        value, gradient = diagonal.value_and_gradient(joint, full(x), indices)
        return -value, -gradient

    rng = np.random.default_rng(seed)
    per_axis = 5 if len(indices) <= 2 else (3 if len(indices) <= 4 else 2)
    grids = [np.linspace(lo, hi, per_axis) for lo, hi in bounds]
    candidates = [np.array(c) for c in itertools.product(*grids)]
    candidates += [np.array([rng.uniform(lo, hi) for lo, hi in bounds]) for _ in range(16)]
    candidates.sort(key=lambda x: -diagonal.value(joint, full(x)))
    starts = candidates[:12]
    best_x, best_v = starts[0], -np.inf
    for x0 in starts:
        res = minimize(objective, x0, jac=True, method="L-BFGS-B", bounds=bounds)
        if -res.fun > best_v:
            best_v, best_x = -float(res.fun), res.x
    return InertiaBound(joint, best_v, tuple(float(v) for v in full(best_x)),
                        tuple(str(diagonal.q[i]) for i in indices))


def check_region(model: RobotModel, at: Sequence[float] | None = None,
                 region: Mapping[int, tuple[float, float]] | None = None) -> None:
    """Validate a design configuration or region (raises ValueError).

    ``at``: one finite angle (or position) per joint. ``region``: joint index
    (0-based) -> (lo, hi), finite, lo <= hi; the joints not named keep their
    limit box. The two are exclusive."""
    dof = model.desc.dof
    if at is not None and region is not None:
        raise ValueError("give a design configuration or a region, not both")
    if at is not None and (len(at) != dof or not all(np.isfinite(v) for v in at)):
        raise ValueError(f"the design configuration needs {dof} finite joint values")
    for index, (lo, hi) in (region or {}).items():
        if not 0 <= index < dof:
            raise ValueError(f"the region names q{index + 1}; the robot has q1..q{dof}")
        if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
            raise ValueError(f"the region of q{index + 1} must be finite with lo <= hi, got {lo:g}:{hi:g}")


def inertia_bounds(model: RobotModel, *, at: Sequence[float] | None = None,
                   region: Mapping[int, tuple[float, float]] | None = None) -> list[InertiaBound]:
    """a_j of every joint (what the PD and PID gains share: compute it once
    and pass it to :func:`controller_gains`): by default max M_jj over the
    joint-limit box (:func:`max_diagonal_inertia`); with ``at``, M_jj at
    that configuration; with ``region``, the max over the box whose named
    joints have the given ranges (see :func:`check_region`)."""
    check_region(model, at, region)
    # the search takes about a second and depends on the robot's identity
    # (its file, overlay and so default values) and the design box only:
    # the runs of a sweep share it (the bounds are frozen records)
    key = (model.desc.sha256, None if at is None else tuple(float(v) for v in at),
           None if region is None else tuple(sorted((i, tuple(map(float, r))) for i, r in region.items())))
    if key in _INERTIA_BOUNDS:
        return list(_INERTIA_BOUNDS[key])
    diagonal = DiagonalInertia(model)
    if at is not None:
        q = np.array([float(v) for v in at])
        bounds = [InertiaBound(j, diagonal.value(j, q), tuple(float(v) for v in q),
                               tuple(str(diagonal.q[i]) for i in diagonal.variables(j)))
                  for j in range(model.desc.dof)]
    else:
        bounds = [max_diagonal_inertia(model, j, diagonal=diagonal, region=region) for j in range(model.desc.dof)]
    if len(_INERTIA_BOUNDS) >= _MAX_INERTIA_BOUNDS:
        _INERTIA_BOUNDS.pop(next(iter(_INERTIA_BOUNDS)))
    _INERTIA_BOUNDS[key] = tuple(bounds)
    return bounds


#: :func:`inertia_bounds` already found in this process, oldest first.
_INERTIA_BOUNDS: dict[tuple[object, ...], tuple[InertiaBound, ...]] = {}
_MAX_INERTIA_BOUNDS = 64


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
    at: Sequence[float] | None = None,
    region: Mapping[int, tuple[float, float]] | None = None,
) -> list[JointGains]:
    """Gains of every joint for ``pd``, ``pid``, ``ctc`` (computed torque)
    or ``adaptive`` (Slotine-Li: kp holds Lambda, kd holds K_D).

    Args:
        bounds: the joints' inertia bounds from :func:`inertia_bounds`
            (computed here when not given).
        at, region: design the a_j at a configuration or over a region
            (see :func:`inertia_bounds`); not with ``bounds``.

    Raises:
        ValueError: unknown controller, or omega/zeta not positive.
    """
    if controller not in ("pd", "pid", "ctc", "adaptive"):
        raise ValueError(f"unknown controller {controller!r} (pd, pid, ctc or adaptive)")
    if not omega > 0 or not zeta > 0:
        raise ValueError("omega and zeta must be positive")
    if bounds is not None and (at is not None or region is not None):
        raise ValueError("give bounds or a design configuration/region, not both")
    check_region(model, at, region)
    if controller != "ctc" and bounds is None:
        bounds = inertia_bounds(model, at=at, region=region)
    result = []
    for j in range(model.desc.dof):
        if controller == "ctc":
            result.append(JointGains(j + 1, 0.0, 1.0, *joint_gains(controller, 1.0, 0.0, omega, zeta), ()))
            continue
        bound = bounds[j]
        armature, damping = _drive_numbers(model, j)
        inertia = armature + bound.value
        result.append(JointGains(j + 1, bound.value, inertia, *joint_gains(controller, inertia, damping, omega, zeta),
                                 bound.q))
    return result


def joint_gains(controller: str, inertia: float, damping: float, omega: float,
                zeta: float = 1.0) -> tuple[float, float, float]:
    """(Kp, Ki, Kd) of one joint of inertia A = Gr^2 Ma + a_j and rotor
    damping Gr^2 Va (the formulas of the module docstring).

    ``adaptive`` (Slotine and Li): with a model that is right, e' + Lambda e
    = s and A s' + K_D s = 0 place the poles at -Lambda and -K_D / A, the
    roots omega (zeta -+ sqrt(zeta^2 - 1)) of s^2 + 2 zeta omega s + omega^2
    (real: zeta >= 1); returned as (Lambda, 0, K_D)."""
    if controller == "ctc":
        return omega**2, 0.0, 2 * zeta * omega
    if controller == "adaptive":
        if zeta < 1.0:
            raise ValueError(f"the adaptive controller's poles are real: zeta >= 1, got {zeta:g}")
        spread = math.sqrt(zeta**2 - 1.0)
        return omega * (zeta - spread), 0.0, inertia * omega * (zeta + spread)
    if controller == "pd":
        return inertia * omega**2, 0.0, 2 * zeta * inertia * omega - damping
    return 3 * inertia * omega**2, inertia * omega**3, 3 * inertia * omega - damping


#: The payload estimate's time constant, in closed-loop time constants 1/omega.
ADAPTATION_SLOWDOWN = 10.0


def payload_adaptation_gain(model: RobotModel, kd: Sequence[float], omega: float, *, samples: int = 50,
                            seed: int = 0) -> float:
    """Gamma (kg^2 / (J s)) of the payload mass estimate of the adaptive controller.

    Near convergence K_D s balances the payload's torque error phi m~, so
    m~' = -Gamma sum_j phi_j^2 / K_Dj m~: the estimate settles at the rate
    Gamma sum_j phi_j^2 / K_Dj. phi is dominated by gravity, phi = -J_v^T g
    per kg at the tool (J_v the position rows of the Jacobian); Gamma makes
    that rate omega / ADAPTATION_SLOWDOWN on average over seeded
    configurations in the joint limits (clipped to +-pi)."""
    desc = model.desc
    numeric = NumericModel(model)
    gravity = np.array([float(v.subs(desc.default_substitutions())) for v in desc.gravity])
    lower = np.array([max(j.limits.lower, -math.pi) for j in desc.joints])
    upper = np.array([min(j.limits.upper, math.pi) for j in desc.joints])
    rng = np.random.default_rng(seed)
    rates = []
    for _ in range(samples):
        phi = -numeric.evaluate("jacobian", q=rng.uniform(lower, upper))[:3, :].T @ gravity
        rates.append(float(np.sum(phi**2 / np.asarray(kd, float))))
    mean = float(np.mean(rates))
    if not mean > 0.0:
        raise ValueError(f"{desc.name}: no joint feels a payload's weight: no adaptation gain")
    return omega / ADAPTATION_SLOWDOWN / mean
