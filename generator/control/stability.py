"""The sampled closed loop of the joint-space PD, PID and computed torque,
checked before a simulation (issue 12, section 7).

``gains`` designs each joint alone (IV.4-IV.7); the coupled arm under a
digital controller can still be unstable, e.g. when the fastest mode of the
coupled loop is too fast for the sample time. This module builds the
small-signal model of the loop exactly as the generated blocks and the
harness run it, and computes its eigenvalues.

The model, about an equilibrium q* (dq = 0, the set point qd = q*, the
integral, if any, holding the gravity torque):

* plant, continuous between samples, linearised with the full mass matrix
  (rotor inertia included) of the plant's parameters::

      M(q*) ddq = tau - G dq_ - V ddq_     G = dg/dq at q*, V = V + Gr^2 Va

  (Coriolis terms vanish to first order at rest; the Coulomb steps are left
  out: they only dissipate). With ``drive = voltage`` each driven joint
  adds its current lag: the amplifier sets v = R i_cmd + Kb Gr dq at every
  base step, so L di/dt = R (i_cmd - i) and the torque follows the command
  with the time constant L/R.
* controller, sampled every T with a zero-order hold of its torque, as the
  blocks compute it (templates/blocks): e_k = qd - q_k, the velocity v_k
  measured (or, with an encoder, the backward difference
  (q_k - q_{k-1}) / T), the optional derivative low-pass of the block
  (d_k = d_{k-1} + (1 - exp(-a T)) (raw_k - d_{k-1})) and

      PD:   u_k = Kp e_k - Kd v_k
      PID:  u_k = Kp e_k + Ki (I_k + T e_k) - Kd v_k,   I_{k+1} = I_k + T e_k
      CTC:  u_k = Mc(q*) (Kp e_k - Kd v_k) + Gc dq_k + Vc v_k

  The digital PID (``dpid``) sees only e_k: per joint it is the discrete
  transfer function of its form (:func:`dpid_transfer`), realised in state
  space; it has no velocity input, so an encoder changes nothing here.

  with Mc, Gc, Vc of the controller's (nominal) parameters, so that the
  nominal CTC loop is the decoupled double integrator, sampled.
* the plant is discretised exactly over one sample: [Phi Gamma] from
  expm([[A, B], [0, 0]] T).

The loop is unstable when the spectral radius of its transition matrix is
>= 1. Slow modes sit close to z = 1 by construction at a high sample rate
(s = -omega gives |z| = exp(-omega T)), so the "little margin" warning
(|z| > 0.98) concerns the modes the sampling limits: those with
|ln z| >= 0.1, faster than a tenth of the sample rate.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..derive.model import RobotModel
from ..derive.numeric import lambdify_matrix
from .gains import InertiaBound, JointGains, controller_gains, joint_gains

#: |z| above which a fast mode has little margin.
MARGIN_RADIUS = 0.98
#: |ln z| from which a mode counts as fast (limited by the sampling).
FAST_MODE = 0.1
#: random configurations of the design region checked (plus the q at max M_jj).
SAMPLES = 256
#: the search for the largest stable omega stops here (rad/s).
OMEGA_CEILING = 1e6
LABELS = {"pd": "joint-space PD", "pid": "joint-space PID", "ctc": "joint-space computed torque",
          "dpid": "digital PID"}


@dataclass(frozen=True)
class LoopSettings:
    """How the controller and the drive run the loop."""

    controller: str  #: pd, pid, ctc or dpid
    sample_time: float  #: s
    drive: str = "torque"  #: torque, current or voltage
    filter_a: float = 0.0  #: 1/s, the derivative low-pass; 0: none
    encoder: bool = False  #: velocities as backward differences of the sampled angles
    form: str = "tustin"  #: dpid: difference (IV.11) or tustin (IV.17)


@dataclass(frozen=True)
class Gains:
    kp: np.ndarray
    ki: np.ndarray
    kd: np.ndarray


@dataclass(frozen=True)
class StabilityCheck:
    """The sampled closed loop at the worst sampled configuration."""

    label: str
    omega: float | None
    sample_time: float
    spectral_radius: float
    eigenvalue: complex  #: z attaining the spectral radius
    fast_radius: float  #: largest |z| of the fast modes (|ln z| >= FAST_MODE); 0 if none
    fast_eigenvalue: complex
    q: tuple[float, ...]  #: the worst configuration
    largest_stable_omega: float | None  #: None: not searched, or no limit below OMEGA_CEILING
    samples: int

    @property
    def stable(self) -> bool:
        return self.spectral_radius < 1.0

    @property
    def little_margin(self) -> bool:
        return self.stable and self.fast_radius > MARGIN_RADIUS

    @property
    def margin(self) -> float:
        """1 - |z|: of the fast modes when stable, of the unstable mode (negative) when not."""
        return 1.0 - (self.fast_radius if self.stable else self.spectral_radius)

    def continuous(self, z: complex) -> complex:
        """The equivalent continuous eigenvalue s = ln(z) / T (1/s)."""
        return complex(np.log(complex(z))) / self.sample_time

    def warning(self) -> str | None:
        """One line for stderr, or None when the loop is stable with margin."""
        if self.stable and not self.little_margin:
            return None
        z = self.eigenvalue if not self.stable else self.fast_eigenvalue
        s = self.continuous(z)
        where = "[" + ", ".join(f"{v:.4g}" for v in self.q) + "]"
        at = f" at omega = {self.omega:g} rad/s," if self.omega is not None else ""
        state = "is unstable" if not self.stable else f"has little margin (margin 1 - |z| = {1 - abs(z):.3g})"
        text = (f"warning: the sampled closed loop of {self.label}{at} T = {_time(self.sample_time)} {state} "
                f"at q = {where} (|z| = {abs(z):.4g}, s = {_complex(s)} 1/s)")
        if self.largest_stable_omega is not None:
            text += f"; largest stable omega there: {self.largest_stable_omega:.3g} rad/s"
        return text

    def as_json(self) -> dict[str, object]:
        s = self.continuous(self.eigenvalue)
        return {"sample_time": self.sample_time, "spectral_radius": self.spectral_radius,
                "stable": self.stable, "little_margin": self.little_margin,
                "fast_mode_radius": self.fast_radius, "margin": self.margin,
                "eigenvalue": [self.eigenvalue.real, self.eigenvalue.imag], "s": [s.real, s.imag],
                "q": list(self.q), "largest_stable_omega": self.largest_stable_omega, "samples": self.samples}


def _time(t: float) -> str:
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6)):
        if t >= scale:
            return f"{t / scale:g} {unit}"
    return f"{t:g} s"


def _complex(s: complex) -> str:
    sign = "+" if s.imag >= 0 else "-"
    return f"{s.real:.3g}{sign}{abs(s.imag):.3g}j"


class LinearisedArm:
    """M(q), G(q) = dg/dq and the viscous coefficients, compiled once and
    evaluated for many configurations at a time (G by complex steps)."""

    STEP = 1e-30

    def __init__(self, model: RobotModel) -> None:
        dyn = model.dynamics("lagrange")
        self.n = model.desc.dof
        self._mass = lambdify_matrix([model.q, model.p], dyn.mass_matrix)
        self._gravity = lambdify_matrix([model.q, model.p], sp.Matrix(dyn.g))
        self._viscous = lambdify_matrix([model.p], sp.Matrix(dyn.viscous))
        self._drives = model.desc.joints

    def terms(self, qs: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M, G, V) at each row of ``qs``: shapes (k, n, n), (k, n, n), (n,)."""
        qs = np.atleast_2d(np.asarray(qs, float))
        ps = np.tile(np.asarray(p, float), (len(qs), 1))
        mass = self._mass.batch(qs, ps)
        stiffness = np.empty((len(qs), self.n, self.n))
        for j in range(self.n):
            stepped = qs.astype(complex)
            stepped[:, j] += 1j * self.STEP
            stiffness[:, :, j] = self._gravity.batch(stepped, ps).reshape(len(qs), self.n).imag / self.STEP
        return mass, stiffness, np.asarray(self._viscous(p), float).reshape(-1)


def current_lags(model: RobotModel, p: np.ndarray) -> np.ndarray:
    """R/L of each driven joint (1/s), 0 where the current follows at once."""
    subs = dict(zip(model.desc.parameter_symbols, p))
    rates = []
    for joint in model.desc.joints:
        d = joint.drive
        if d is None or d.inductance is None or d.resistance is None:
            rates.append(0.0)
            continue
        inductance = float(sp.sympify(d.inductance).subs(subs))
        rates.append(float(sp.sympify(d.resistance).subs(subs)) / inductance if inductance > 0 else 0.0)
    return np.array(rates)


def expm_stack(a: np.ndarray) -> np.ndarray:
    """exp of each matrix of a stack (..., m, m): scaling and squaring of
    the Taylor series (18 terms at norm <= 1/2: error below 1e-21 before the
    squarings). Stacked products only; it equals scipy.linalg.expm to
    rounding (tested), which on a loaded machine with a threaded BLAS was
    a hundred times slower for these small matrices."""
    norm = float(np.max(np.sum(np.abs(a), axis=-1))) if a.size else 0.0
    squarings = max(0, math.ceil(math.log2(norm / 0.5))) if norm > 0.5 else 0
    x = a / 2.0**squarings
    eye = np.broadcast_to(np.eye(a.shape[-1]), a.shape)
    result, term = eye + x, x
    for k in range(2, 19):
        term = term @ x / k
        result = result + term
    for _ in range(squarings):
        result = result @ result
    return result


def continuous_plant(mass: np.ndarray, stiffness: np.ndarray, viscous: np.ndarray,
                     lags: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(A, B) of the linearised plant dx/dt = A x + B u, x = [q_, dq_,
    lagged torques], u the torque command, for a stack (k, n, n) of M and
    G = dg/dq; ``lags``: R/L per joint of the voltage drive (0 or None:
    the torque follows the command at once)."""
    k, n = mass.shape[0], len(viscous)
    lagged = [] if lags is None else [j for j in range(n) if lags[j] > 0]
    nx = 2 * n + len(lagged)
    inverse = np.linalg.inv(mass)
    a = np.zeros((k, nx, nx))
    b = np.zeros((k, nx, n))
    a[:, :n, n:2 * n] = np.eye(n)
    a[:, n:2 * n, :n] = -inverse @ stiffness
    a[:, n:2 * n, n:2 * n] = -inverse * viscous  # M^-1 diag(V)
    direct = np.ones(n)  # 1: u is the joint torque; 0: through the current lag
    for m, j in enumerate(lagged):
        row = 2 * n + m
        a[:, row, row] = -lags[j]
        b[:, row, j] = lags[j]
        direct[j] = 0.0
        a[:, n:2 * n, row] = inverse[:, :, j]
    b[:, n:2 * n, :] = inverse * direct
    return a, b


def _add(first: tuple[np.ndarray, np.ndarray], second: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """The sum of two transfer functions (numerator, denominator), descending powers of z."""
    (n1, d1), (n2, d2) = first, second
    return np.polyadd(np.polymul(n1, d2), np.polymul(n2, d1)), np.polymul(d1, d2)


def dpid_transfer(form: str, kp: float, ki: float, kd: float, a: float,
                  T: float) -> tuple[np.ndarray, np.ndarray]:
    """The digital PID of one joint as u(z)/e(z), written from the block's
    difference equations (templates/blocks, ``dpid_step``): with a = 0 the
    IV.11 difference equation or the IV.17 Tustin form, with a > 0 the
    filtered derivative kd s a/(s + a) in the same discretisation. A term
    of zero gain is left out, so that its pole does not count as a mode."""
    filtered = a > 0.0 and math.isfinite(a)
    if form == "tustin" and not filtered:
        b0, b1, b2 = kp + ki * T / 2 + 2 * kd / T, ki * T - 4 * kd / T, -kp + ki * T / 2 + 2 * kd / T
        return np.array([b0, b1, b2]), np.array([1.0, 0.0, -1.0])
    total = (np.array([kp]), np.array([1.0]))
    if form == "tustin":
        integral = (np.array([ki * T / 2, ki * T / 2]), np.array([1.0, -1.0]))
        derivative = (np.array([2 * kd * a, -2 * kd * a]), np.array([2 + a * T, -(2 - a * T)]))
    else:
        integral = (np.array([ki * T, 0.0]), np.array([1.0, -1.0]))
        derivative = ((np.array([kd * a, -kd * a]), np.array([1 + a * T, -1.0])) if filtered
                      else (np.array([kd / T, -kd / T]), np.array([1.0, 0.0])))
    if ki != 0.0:
        total = _add(total, integral)
    if kd != 0.0:
        total = _add(total, derivative)
    return total


def dpid_state_space(settings: LoopSettings, gains: Gains) -> tuple[np.ndarray, ...]:
    """(A, B, C, D) of the digital PID of all joints, block diagonal:
    x_{k+1} = A x_k + B e_k, u_k = C x_k + D e_k."""
    from scipy.signal import tf2ss

    blocks = []
    for kp, ki, kd in zip(gains.kp, gains.ki, gains.kd):
        num, den = dpid_transfer(settings.form, float(kp), float(ki), float(kd), settings.filter_a,
                                 settings.sample_time)
        blocks.append(tf2ss(num / den[0], den / den[0]))
    n, m = len(blocks), sum(b[0].shape[0] for b in blocks)
    a, b, c, d = np.zeros((m, m)), np.zeros((m, n)), np.zeros((n, m)), np.zeros((n, n))
    at = 0
    for j, (aj, bj, cj, dj) in enumerate(blocks):
        k = aj.shape[0]
        a[at:at + k, at:at + k], b[at:at + k, j], c[j, at:at + k], d[j, j] = aj, bj[:, 0], cj[0], dj[0, 0]
        at += k
    return a, b, c, d


def transition_matrix(settings: LoopSettings, gains: Gains, mass: np.ndarray, stiffness: np.ndarray,
                      viscous: np.ndarray, lags: np.ndarray | None = None,
                      controller_terms: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """The closed loop's transition matrix over one sample (see the module
    docstring), state [q_, dq_, (lagged torque), (integral), (filter), (q_{k-1})].

    Args:
        mass, stiffness: the plant's M and G = dg/dq at the equilibrium,
            (n, n) or a stack (k, n, n) of configurations.
        viscous: the plant's V + Gr^2 Va, (n,).
        lags: R/L per joint with the voltage drive (0: no lag).
        controller_terms: the CTC's (Mc, Gc, Vc); default the plant's.
    Returns:
        (N, N), or (k, N, N) for a stack.
    """
    single = np.ndim(mass) == 2
    if single:
        mass, stiffness = mass[None], stiffness[None]
    k, n = mass.shape[0], len(viscous)
    T = settings.sample_time
    a, b = continuous_plant(mass, stiffness, viscous, lags if settings.drive == "voltage" else None)
    nx = a.shape[-1]
    block = np.zeros((k, nx + n, nx + n))
    block[:, :nx, :nx] = a * T
    block[:, :nx, nx:] = b * T
    phi_gamma = expm_stack(block)[:, :nx, :]
    phi, gamma = phi_gamma[:, :, :nx], phi_gamma[:, :, nx:]

    if settings.controller == "dpid":  # X = [x, controller state], e = -q_
        ac, bc, cc, dc = dpid_state_space(settings, gains)
        m = ac.shape[0]
        nxt = np.zeros((k, nx + m, nx + m))
        u = np.concatenate([-dc, np.zeros((n, nx - n)), cc], axis=1)  # (n, nx + m)
        nxt[:, :nx, :nx] = phi
        nxt[:, :nx] += gamma @ u
        nxt[:, nx:, :n] = -bc
        nxt[:, nx:, nx:] = ac
        return nxt[0] if single else nxt

    # discrete state X = [x, I, s, q_prev]; each signal a (k or 1, n, N) map of X
    pid, diff = settings.controller == "pid", settings.encoder
    filtered = settings.filter_a > 0 and settings.controller != "ctc"
    offsets, size = {}, nx
    for name, present in (("I", pid), ("s", filtered), ("qp", diff)):
        if present:
            offsets[name] = size
            size += n
    eye = np.eye(size)

    def rows(name: str) -> np.ndarray:
        return eye[offsets[name]:offsets[name] + n]

    q_sel, dq_sel = eye[:n], eye[n:2 * n]
    velocity = (q_sel - rows("qp")) / T if diff else dq_sel
    error = -q_sel
    kp, ki, kd = (np.diag(np.asarray(v, float)) for v in (gains.kp, gains.ki, gains.kd))
    nxt = np.zeros((k, size, size))
    if settings.controller == "ctc":
        mc, gc, vc = controller_terms if controller_terms is not None else (mass, stiffness, viscous)
        mc, gc = np.reshape(mc, (-1, n, n)), np.reshape(gc, (-1, n, n))
        u = mc @ (kp @ error - kd @ velocity) + gc @ q_sel + np.diag(vc) @ velocity
    else:
        raw = -kd @ velocity
        derivative = raw
        if filtered:
            beta = 1.0 - math.exp(-settings.filter_a * T)
            derivative = rows("s") + beta * (raw - rows("s"))
            nxt[:, offsets["s"]:offsets["s"] + n] = derivative
        u = kp @ error + derivative
        if pid:
            u = u + ki @ (rows("I") + T * error)
            nxt[:, offsets["I"]:offsets["I"] + n] = rows("I") + T * error
    u = np.broadcast_to(u, (k, n, size))
    nxt[:, :nx] = phi @ eye[:nx] + gamma @ u
    if diff:
        nxt[:, offsets["qp"]:offsets["qp"] + n] = q_sel
    return nxt[0] if single else nxt


def _spectrum(matrix: np.ndarray) -> tuple[float, complex, float, complex]:
    z = np.linalg.eigvals(matrix)
    top = int(np.argmax(np.abs(z)))
    fast = np.abs(np.log(np.where(z == 0, 1e-300, z).astype(complex))) >= FAST_MODE
    if fast.any():
        k = int(np.flatnonzero(fast)[np.argmax(np.abs(z[fast]))])
        fast_radius, fast_z = float(abs(z[k])), complex(z[k])
    else:
        fast_radius, fast_z = 0.0, 0j
    return float(abs(z[top])), complex(z[top]), fast_radius, fast_z


def design_configurations(model: RobotModel, bounds: Sequence[InertiaBound] | None = None,
                          samples: int = SAMPLES, seed: int = 0) -> np.ndarray:
    """The configurations of the design region checked: the zero
    configuration, where each M_jj is largest, and ``samples`` seeded
    uniform draws over the joint-limit box (revolute limits cut to
    [-pi, pi], as for the gains)."""
    desc = model.desc
    lo, hi = [], []
    for joint in desc.joints:
        a, b = joint.limits.lower, joint.limits.upper
        if joint.type == "revolute":
            a, b = max(a, -math.pi), min(b, math.pi)
        lo.append(a)
        hi.append(b)
    rng = np.random.default_rng(seed)
    rows = [np.clip(np.zeros(desc.dof), lo, hi)]
    rows += [np.array(bound.q) for bound in bounds or () if len(bound.q) == desc.dof]
    rows += list(rng.uniform(lo, hi, size=(samples, desc.dof)))
    return np.array(rows)


class LoopChecker:
    """Checks one controller on one arm for any omega (the design region's
    terms are evaluated once)."""

    def __init__(self, model: RobotModel, settings: LoopSettings, gains_at: Callable[[float], Gains], *,
                 plant_p: np.ndarray | None = None, controller_p: np.ndarray | None = None,
                 configurations: np.ndarray | None = None, arm: LinearisedArm | None = None) -> None:
        self.settings = settings
        self.gains_at = gains_at
        nominal = model.desc.parameter_vector()
        plant_p = nominal if plant_p is None else np.asarray(plant_p, float)
        controller_p = nominal if controller_p is None else np.asarray(controller_p, float)
        arm = LinearisedArm(model) if arm is None else arm
        self.qs = design_configurations(model) if configurations is None else np.atleast_2d(configurations)
        self.mass, self.stiffness, self.viscous = arm.terms(self.qs, plant_p)
        self.ctc = None  # the CTC's own terms when its parameters differ from the plant's
        if settings.controller == "ctc" and not np.array_equal(plant_p, controller_p):
            self.ctc = arm.terms(self.qs, controller_p)
        self.lags = current_lags(model, plant_p)

    def matrix(self, index: int, gains: Gains) -> np.ndarray:
        terms = None
        if self.ctc is not None:
            terms = (self.ctc[0][index], self.ctc[1][index], self.ctc[2])
        return transition_matrix(self.settings, gains, self.mass[index], self.stiffness[index], self.viscous,
                                 self.lags, terms)

    def radius(self, index: int, gains: Gains) -> float:
        return _spectrum(self.matrix(index, gains))[0]

    def worst(self, gains: Gains) -> tuple[int, float]:
        """The configuration of largest spectral radius, and that radius."""
        terms = None if self.ctc is None else self.ctc
        stack = transition_matrix(self.settings, gains, self.mass, self.stiffness, self.viscous, self.lags, terms)
        radii = np.max(np.abs(np.linalg.eigvals(stack)), axis=-1)
        k = int(np.argmax(radii))
        return k, float(radii[k])

    def largest_stable_omega(self, omega: float, index: int) -> float | None:
        """The largest omega for which the loop at configuration ``index`` is
        stable, by bisection from a stable and an unstable omega (halving or
        doubling ``omega`` to find them); None when no bracket exists."""

        def stable(w: float) -> bool:
            return self.radius(index, self.gains_at(w)) < 1.0

        if stable(omega):
            lo, hi = omega, 2 * omega
            while stable(hi):
                lo, hi = hi, 2 * hi
                if hi > OMEGA_CEILING:
                    return None
        else:
            hi, lo = omega, omega / 2
            while not stable(lo):
                hi, lo = lo, lo / 2
                if lo < omega * 2.0**-30:
                    return None
        while hi - lo > 1e-4 * hi:
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if stable(mid) else (lo, mid)
        return lo

    def check(self, omega: float | None, label: str, search: bool = True) -> StabilityCheck:
        """The worst sampled configuration at ``omega`` (its spectral radius
        and eigenvalue) and, when ``search``, the largest stable omega
        there (re-checked over all configurations, which may move the worst
        one)."""
        gains = self.gains_at(omega if omega is not None else 0.0)
        index, _ = self.worst(gains)
        radius, z, fast_radius, fast_z = _spectrum(self.matrix(index, gains))
        where = tuple(float(v) for v in self.qs[index])
        best = None
        if search and omega is not None:
            for _ in range(4):
                best = self.largest_stable_omega(omega, index)
                if best is None:
                    break
                other, r = self.worst(self.gains_at(best))
                if r < 1.0 or other == index:
                    break
                index = other
        return StabilityCheck(label, omega, self.settings.sample_time, radius, z, fast_radius, fast_z, where,
                              best, len(self.qs))


def model_gains(family: str, zeta: float, inertia: Sequence[float],
                damping: Sequence[float]) -> Callable[[float], Gains]:
    """w -> the model-based gains of :func:`controller_gains` for joints of
    inertia A = Gr^2 Ma + a_j and rotor damping Gr^2 Va."""

    def at(w: float) -> Gains:
        table = np.array([joint_gains(family, a, d, w, zeta) for a, d in zip(inertia, damping)])
        return Gains(table[:, 0], table[:, 1], table[:, 2])

    return at


def design_numbers(family: str, zeta: float, omega: float, kp: Sequence[float],
                   kd: Sequence[float]) -> tuple[list[float], list[float]]:
    """(A, Gr^2 Va) per joint recovered from model-based gains at ``omega``
    (Kp = A w^2 or 3 A w^2, Kd = c A w - Gr^2 Va)."""
    if family == "ctc":
        return [1.0] * len(kp), [0.0] * len(kp)
    family = "pid" if family == "dpid" else family
    inertia = [k / ((1.0 if family == "pd" else 3.0) * omega**2) for k in kp]
    damping = [joint_gains(family, a, 0.0, omega, zeta)[2] - d for a, d in zip(inertia, kd)]
    return inertia, damping


def check_gains(model: RobotModel, family: str, omega: float, zeta: float, sample_time: float, *,
                rows: Sequence[JointGains] | None = None, drive: str = "torque", filter_a: float = 0.0,
                encoder: bool = False, plant_p: np.ndarray | None = None,
                controller_p: np.ndarray | None = None) -> StabilityCheck:
    """The sampled-loop check of the model-based ``family`` gains at
    ``omega`` (``rows``: their :func:`controller_gains`, computed when not
    given), over :func:`design_configurations`."""
    rows = controller_gains(model, family, omega, zeta) if rows is None else rows
    bounds = [InertiaBound(g.joint - 1, g.a, g.q_at_max, ()) for g in rows] if family != "ctc" else None
    inertia, damping = design_numbers(family, zeta, omega, [g.kp for g in rows], [g.kd for g in rows])
    checker = LoopChecker(model, LoopSettings(family, sample_time, drive, filter_a, encoder),
                          model_gains(family, zeta, inertia, damping), plant_p=plant_p, controller_p=controller_p,
                          configurations=design_configurations(model, bounds))
    return checker.check(omega, LABELS[family])
