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

import hashlib
import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..cache import cached
from ..derive.model import NumericModel, RobotModel
from ..derive.numeric import lambdify_matrix
from ..progress import track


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
    evaluated numerically by the composite rigid body recursion (the CRBA of
    :mod:`generator.derive.dynamics.crba`, in NumPy) on a batch of
    configurations at once: M_jj is the joint-axis inertia of the composite
    of links j..n (revolute) or its mass (prismatic), about joint frame j.

    No symbolic entry is expanded or compiled: the joint transforms are
    compiled one joint at a time (small expressions of one angle), the rest
    is a few NumPy operations per link, so the cost grows linearly with the
    number of joints (the expanded Lagrange entries this replaced took most
    of the generation time of a 7- to 10-DOF arm). The gradient is taken by
    complex steps through the same arithmetic (one batched call: the point
    and one step per variable), exact to rounding."""

    #: complex-step size: the derivative's error is O(h^2), the value's none
    STEP = 1e-30
    #: seeded configurations of the test of which later angles M_jj depends on
    PROBES = 16

    def __init__(self, model: RobotModel) -> None:
        from ..derive.dynamics.chain import joint_frames

        desc = model.desc
        self.q = model.q
        values = desc.default_substitutions()
        frames = joint_frames(desc)
        self._types = [f.type for f in frames]
        self._poses = [lambdify_matrix([[q]], sp.Matrix(f.pre * f.motion).xreplace(values))
                       for q, f in zip(self.q, frames)]
        self._bodies = []
        for f in frames:
            m = float(sp.sympify(f.mass).xreplace(values))
            c = np.array(sp.Matrix(f.com).xreplace(values).tolist(), dtype=float).reshape(3)
            inertia = np.array(sp.Matrix(f.inertia).xreplace(values).tolist(), dtype=float)
            about_origin = inertia + m * (c @ c * np.eye(3) - np.outer(c, c))
            self._bodies.append((m, m * c, about_origin))
        self._variables: dict[int, list[int]] = {}

    def _batch(self, joint: int, states: np.ndarray) -> np.ndarray:
        """M_jj at each row of ``states`` (real or complex), by the composite recursion."""
        count = len(states)
        mass, moment, inertia = self._bodies[-1]
        moment = np.broadcast_to(moment, (count, 3)).astype(states.dtype)
        inertia = np.broadcast_to(inertia, (count, 3, 3)).astype(states.dtype)
        for i in range(len(self._bodies) - 1, joint, -1):
            pose = self._poses[i].batch(states[:, i:i + 1])
            rotation, offset = pose[:, :3, :3], pose[:, :3, 3]
            carried = np.einsum("nij,nj->ni", rotation, moment)
            turned = np.einsum("nij,njk,nlk->nil", rotation, inertia, rotation)
            # I - m S(p)^2 - S(p) S(R h) - S(R h) S(p), with S(a) S(b) = b a^T - (a . b) 1
            eye = np.eye(3)
            pp = np.einsum("ni,ni->n", offset, offset)[:, None, None]
            ph = np.einsum("ni,ni->n", offset, carried)[:, None, None]
            turned = (turned - mass * (np.einsum("ni,nj->nij", offset, offset) - pp * eye)
                      - (np.einsum("ni,nj->nij", carried, offset) - ph * eye)
                      - (np.einsum("ni,nj->nij", offset, carried) - ph * eye))
            parent_mass, parent_moment, parent_inertia = self._bodies[i - 1]
            moment = parent_moment + mass * offset + carried
            inertia = parent_inertia + turned
            mass = parent_mass + mass
        if self._types[joint] == "revolute":
            return inertia[:, 2, 2]
        return np.full(count, mass, dtype=states.dtype)

    def variables(self, joint: int) -> list[int]:
        """Indices of the joint angles M_jj depends on: in a serial chain
        only angles after joint j can; of those, the ones whose moving alone
        changes M_jj by more than rounding at PROBES seeded configurations
        (a link symmetric about its joint axis, say, drops that angle)."""
        if joint not in self._variables:
            dof = len(self.q)
            later = list(range(joint + 1, dof))
            rng = np.random.default_rng(joint)
            base = rng.uniform(-np.pi, np.pi, (self.PROBES, dof))
            reference = self.values(joint, base)
            scale = max(float(np.max(np.abs(reference))), 1e-300)
            kept = []
            for k in later:
                moved = base.copy()
                moved[:, k] = rng.uniform(-np.pi, np.pi, self.PROBES)
                if np.max(np.abs(self.values(joint, moved) - reference)) > 1e-11 * scale:
                    kept.append(k)
            self._variables[joint] = kept
        return self._variables[joint]

    def value(self, joint: int, q: np.ndarray) -> float:
        return float(self.values(joint, np.asarray(q, float).reshape(1, -1))[0])

    def values(self, joint: int, states: np.ndarray) -> np.ndarray:
        """M_jj at each row of ``states`` (shape (count, dof))."""
        return self._batch(joint, np.asarray(states, float)).real

    def value_and_gradient(self, joint: int, q: np.ndarray, variables: Sequence[int]) -> tuple[float, np.ndarray]:
        """M_jj at ``q`` and its gradient in the joints ``variables``."""
        rows = np.tile(np.asarray(q, float).astype(complex), (len(variables) + 1, 1))
        rows[np.arange(1, len(variables) + 1), list(variables)] += 1j * self.STEP
        out = self._batch(joint, rows)
        return float(out[0].real), out[1:].imag / self.STEP


#: extra seeded random configurations of the vectorised screen, per joint
SCREEN = 512
#: starts of the local refinement: the best screened configurations
STARTS = 12


def _box(desc, index: int, region: Mapping[int, tuple[float, float]]) -> tuple[float, float]:
    """Search interval of one joint: the region's range, else its limits
    (revolute limits cut to [-pi, pi]: M is 2 pi periodic in revolute angles)."""
    if index in region:
        return region[index]
    lim = desc.joints[index].limits
    lo, hi = lim.lower, lim.upper
    if desc.joints[index].type == "revolute":
        lo, hi = max(lo, -np.pi), min(hi, np.pi)
    return lo, hi


def _relevant(diagonal: DiagonalInertia, joint: int, indices: list[int], boxes: list[tuple[float, float]],
              q_default: np.ndarray, rng: np.random.Generator) -> list[int]:
    """The variables M_jj really depends on. In a serial chain M_jj does not
    depend on q_0..q_j (the kinetic energy does not see where the base of
    link j points, nor a rotation about joint j's own axis), but the expanded
    expression keeps them in terms that cancel (sin^2 + cos^2); they are
    dropped when moving them at random changes M_jj by no more than rounding
    at 16 seeded configurations, else every symbolic variable is kept."""
    later = [k for k, i in enumerate(indices) if i > joint]
    if len(later) == len(indices):
        return indices
    lo, hi = np.array(boxes).T
    states = np.tile(q_default, (32, 1))
    states[:, indices] = rng.uniform(lo, hi, (32, len(indices)))
    states[16:, [indices[k] for k in later]] = states[:16, [indices[k] for k in later]]
    values = diagonal.values(joint, states)
    scale = max(float(np.max(np.abs(values))), 1e-300)
    if np.max(np.abs(values[:16] - values[16:])) <= 1e-11 * scale:
        return [indices[k] for k in later]
    return indices


def max_diagonal_inertia(model: RobotModel, joint: int, *, seed: int = 0,
                         diagonal: DiagonalInertia | None = None,
                         region: Mapping[int, tuple[float, float]] | None = None) -> InertiaBound:
    """Global maximum of M_jj over the joint-limit box.

    M_jj is smooth; its maximum is sought from a vectorised screen of a grid
    (5 points per variable up to 2 variables, 3 up to 4, 2 beyond) plus
    16 + SCREEN seeded random points: the STARTS best are refined by bounded
    L-BFGS-B with the exact (complex-step) gradient, and the best of those is
    polished to rounding. Only the variables M_jj depends on are searched
    (see :func:`_relevant`). Revolute limits wider than one turn are cut to
    [-pi, pi] (M is 2 pi periodic in revolute angles). ``diagonal`` shares
    the compiled diagonal between the joints. ``region`` (joint index ->
    (lo, hi), see :func:`check_region`) replaces those joints' limits; a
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
    rng = np.random.default_rng(seed)
    if indices:
        indices = _relevant(diagonal, joint, indices, [_box(desc, i, region) for i in indices], q_default,
                            np.random.default_rng(seed + 1))
    if not indices:
        return InertiaBound(joint, diagonal.value(joint, q_default), tuple(float(v) for v in q_default), ())
    bounds = [_box(desc, i, region) for i in indices]
    lo, hi = np.array(bounds).T

    def full(x: np.ndarray) -> np.ndarray:
        q = q_default.copy()
        q[indices] = x
        return q

    def objective(x: np.ndarray) -> tuple[float, np.ndarray]:
        value, gradient = diagonal.value_and_gradient(joint, full(x), indices)
        return -value, -gradient

    from scipy.optimize import minimize  # here only: 0.5 s of imports a cached `sim` never needs

    per_axis = 5 if len(indices) <= 2 else (3 if len(indices) <= 4 else 2)
    grid = np.array(list(itertools.product(*[np.linspace(a, b, per_axis) for a, b in bounds])))
    candidates = np.vstack([grid, rng.uniform(lo, hi, (16 + SCREEN, len(indices)))])
    states = np.tile(q_default, (len(candidates), 1))
    states[:, indices] = candidates
    order = np.argsort(-diagonal.values(joint, states), kind="stable")
    best_x, best_v = candidates[order[0]], -np.inf
    for x0 in candidates[order[:STARTS]]:
        res = minimize(objective, x0, jac=True, method="L-BFGS-B", bounds=bounds)
        if -res.fun > best_v:
            best_v, best_x = -float(res.fun), res.x
    polished = minimize(objective, best_x, jac=True, method="L-BFGS-B", bounds=bounds,
                        options={"ftol": 1e-15, "gtol": 1e-13, "maxiter": 200})
    if -polished.fun >= best_v:
        best_x = polished.x
    q = full(np.clip(best_x, lo, hi))
    return InertiaBound(joint, diagonal.value(joint, q), tuple(float(v) for v in q),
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


def _bounds_key(model: RobotModel, region: Mapping[int, tuple[float, float]] | None) -> str:
    """The sha256 of everything the inertia search reads: the robot's
    derivation, its parameter values (an overlay's too), the joints' types
    and limits and the region."""
    desc = model.desc
    parts = [desc.derivation_key, repr([float(v) for v in desc.parameter_vector()]),
             repr([(j.type, float(j.limits.lower), float(j.limits.upper)) for j in desc.joints]),
             repr(sorted((int(k), (float(lo), float(hi))) for k, (lo, hi) in (region or {}).items()))]
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()


def inertia_bounds(model: RobotModel, *, at: Sequence[float] | None = None,
                   region: Mapping[int, tuple[float, float]] | None = None) -> list[InertiaBound]:
    """a_j of every joint (what the PD and PID gains share: compute it once
    and pass it to :func:`controller_gains`): by default max M_jj over the
    joint-limit box (:func:`max_diagonal_inertia`); with ``at``, M_jj at
    that configuration; with ``region``, the max over the box whose named
    joints have the given ranges (see :func:`check_region`)."""
    check_region(model, at, region)
    if at is None:  # a search of a few tenths of a second: kept in the model cache by what it reads
        return cached("inertia-bounds", _bounds_key(model, region), lambda: _search_bounds(model, region))
    diagonal = DiagonalInertia(model)
    q = np.array([float(v) for v in at])
    return [InertiaBound(j, diagonal.value(j, q), tuple(float(v) for v in q),
                         tuple(str(diagonal.q[i]) for i in diagonal.variables(j)))
            for j in range(model.desc.dof)]


def _search_bounds(model: RobotModel, region: Mapping[int, tuple[float, float]] | None) -> list[InertiaBound]:
    """max M_jj of every joint over the box (one compiled diagonal for all)."""
    diagonal = DiagonalInertia(model)
    joints = track(range(model.desc.dof), "inertia search", unit="joint")
    return [max_diagonal_inertia(model, j, diagonal=diagonal, region=region) for j in joints]


def _drive_numbers(model: RobotModel, joint: int) -> tuple[float, float]:
    """(Gr^2 Ma, Gr^2 Va) of a joint at the default parameters (0 without a drive)."""
    drive = model.desc.joints[joint].drive
    if drive is None:
        return 0.0, 0.0
    ratio2 = drive.gear_ratio**2
    armature, damping = ratio2 * drive.rotor_inertia, ratio2 * drive.rotor_damping
    subs = model.desc.defaults_of(armature, damping)
    return float(sp.sympify(armature).subs(subs)), float(sp.sympify(damping).subs(subs))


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


#: A payload whose gravity lever arm is below this (m) at every sampled
#: configuration loads no joint: its weight cannot drive the estimate.
PAYLOAD_LEVER_FLOOR = 1e-9


def payload_adaptation_rate(model: RobotModel, kd: Sequence[float], *, samples: int = 50,
                            seed: int = 0) -> float:
    """Mean of sum_j phi_j^2 / K_Dj (kg^-2 J s^-1 per unit Gamma) over seeded
    configurations in the joint limits (clipped to +-pi), phi = -J_v^T g the
    gravity torque per kg at the tool (J_v the position rows of the Jacobian);
    0 when the payload's lever arm stays below PAYLOAD_LEVER_FLOOR (a tool on
    the axes of every joint that gravity loads, or gravity along every axis)."""
    desc = model.desc
    numeric = NumericModel(model)
    gravity = np.array([float(v.subs(desc.default_substitutions())) for v in desc.gravity])
    lower = np.array([max(j.limits.lower, -math.pi) for j in desc.joints])
    upper = np.array([min(j.limits.upper, math.pi) for j in desc.joints])
    rng = np.random.default_rng(seed)
    rates, largest = [], 0.0
    for _ in range(samples):
        phi = -numeric.evaluate("jacobian", q=rng.uniform(lower, upper))[:3, :].T @ gravity
        largest = max(largest, float(np.max(np.abs(phi))))
        rates.append(float(np.sum(phi**2 / np.asarray(kd, float))))
    if not largest > PAYLOAD_LEVER_FLOOR * float(np.linalg.norm(gravity)):
        return 0.0
    return float(np.mean(rates))


def payload_adaptation_gain(model: RobotModel, kd: Sequence[float], omega: float, *, samples: int = 50,
                            seed: int = 0) -> float:
    """Gamma (kg^2 / (J s)) of the payload mass estimate of the adaptive controller.

    Near convergence K_D s balances the payload's torque error phi m~, so
    m~' = -Gamma sum_j phi_j^2 / K_Dj m~: the estimate settles at the rate
    Gamma sum_j phi_j^2 / K_Dj. phi is dominated by gravity
    (:func:`payload_adaptation_rate`); Gamma makes that rate
    omega / ADAPTATION_SLOWDOWN on average. Raises ValueError when the payload's
    weight loads no joint (its rate is 0): no gain settles the estimate then."""
    mean = payload_adaptation_rate(model, kd, samples=samples, seed=seed)
    if not mean > 0.0:
        raise ValueError(f"{model.desc.name}: no joint feels a payload's weight at the tool, so no gain "
                         f"settles the estimate at omega / {ADAPTATION_SLOWDOWN:g}")
    return omega / ADAPTATION_SLOWDOWN / mean
