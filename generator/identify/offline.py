"""Offline identification of the base parameters from a run's log (issue 13).

The pipeline of Gautier's inverse dynamic identification model with least
squares (IDIM-LS; M. Gautier, "Dynamic identification of robots with power
model", ICRA 1997; Gautier and Khalil, "Exciting trajectories for the
identification of base inertial parameters of robots", IJRR 1992):

1. :func:`read_log`: the measured columns only, ``t``, ``qm<i>`` (encoder
   positions, rad or m) and ``im<i>`` (motor currents, A), validated; the
   joint torque is tau = Kt Gr im (:func:`torque_gains`).
2. :func:`condition_signals`: a zero-phase Butterworth low-pass
   (``sosfiltfilt``) of the positions, velocities and accelerations by
   central differences of the filtered positions, the same filter on the
   torque (Gautier's parallel filtering: both sides of tau = Y pi see the
   same bandwidth), the edges the filter corrupts dropped, then every k-th
   sample kept. The Coulomb columns sign(dq) are discontinuous: they are
   taken at the full rate and filtered like the torque (a smooth column is
   unchanged by a filter that passes its band, a step is not).
3. :func:`stack`: the base regressor at every kept sample, rows grouped by
   joint.
4. :func:`least_squares`: ordinary and weighted least squares (per joint
   weight 1/sigma_j from that joint's OLS residual), the standard deviation
   of every estimate from the residual variance and (W^T W)^-1, and the
   rank check: a trajectory that does not excite every base parameter is
   an :class:`IdentificationError` naming the combinations it cannot see.
5. :func:`fit_overlay`: the robot file's own inertial and friction
   parameters that best reproduce the identified base parameters.

Default cutoff (:func:`default_cutoff`): 10 times the trajectory's
bandwidth, estimated as the frequency below which 99.9 % of the energy of
the (detrended) measured positions lies, at least 1 Hz and at most a tenth
of the sample rate. A 10 s Fourier trajectory of 5 harmonics (0.5 Hz) gets
5 Hz: its band passes with a gain of 1 - 1e-8 (4th-order Butterworth, run
forwards and backwards), the encoder's quantisation noise above is cut.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sympy as sp
from scipy.optimize import least_squares as scipy_least_squares
from scipy.signal import butter, sosfiltfilt

from ..derive.dynamics.regressor import Regressor
from ..describe.robot import RobotDescription
from ..errors import DescriptionError, GeneratorError
from .base import BaseParameters
from .physical import ConsistentEstimate, LinkReport, anchored_least_squares, consistency, consistent_estimate

#: a log larger than this (bytes) or longer than this (rows) is refused
MAX_LOG_BYTES = 256 * 2**20
MAX_LOG_ROWS = 1_000_000
#: Butterworth order of the zero-phase low-pass (run twice: 2 * ORDER in effect)
ORDER = 4
#: default cutoff = CUTOFF_FACTOR x the estimated bandwidth, within [MIN_CUTOFF, rate / 10]
CUTOFF_FACTOR = 10.0
MIN_CUTOFF = 1.0
#: fraction of the positions' energy below the estimated bandwidth
BANDWIDTH_ENERGY = 0.999
#: samples dropped at each end: EDGE_PERIODS periods of the cutoff
EDGE_PERIODS = 3.0
#: kept rate = DECIMATION_MARGIN x cutoff (at least): Gautier's decimation, the cutoff at 0.8 of the
#: new Nyquist frequency, so that the residual is about white at the kept rate (honest sigma)
DECIMATION_MARGIN = 2.5
#: at least this many stacked rows per base parameter
ROWS_PER_PARAMETER = 10
#: cond of the column-scaled stacked base regressor above which the estimate is refused
MAX_CONDITION = 1e5
#: fraction of the main log held out for validation when no validation log is given
HOLDOUT = 0.25


class IdentificationError(GeneratorError):
    """The data cannot give a trustworthy estimate (one line, names what is missing)."""


# --------------------------------------------------------------------------
# the log


@dataclass(frozen=True)
class MeasuredLog:
    """The measured columns of a log.

    Attributes:
        source: the file name (for messages).
        t: time, (N,) s, uniformly increasing.
        qm: measured joint positions, (N, n) rad or m.
        im: measured motor currents, (N, n) A.
    """

    source: str
    t: np.ndarray
    qm: np.ndarray
    im: np.ndarray

    @property
    def rate(self) -> float:
        """Sample rate (Hz)."""
        return float((len(self.t) - 1) / (self.t[-1] - self.t[0]))

    def part(self, start: int, stop: int, label: str) -> MeasuredLog:
        """Rows [start, stop) as a log of their own."""
        return MeasuredLog(label, self.t[start:stop], self.qm[start:stop], self.im[start:stop])


def read_log(path: str | Path, dof: int) -> MeasuredLog:
    """The columns ``t``, ``qm1..qmn``, ``im1..imn`` of a CSV log with a header.

    Only these columns are read: the simulator's true ones (``q<i>``,
    ``i<i>``, ...) are never used. Raises DescriptionError (file and column
    or row) on a missing file or column, a non-numeric or non-finite entry,
    a time that is not uniformly increasing, or a file beyond MAX_LOG_BYTES
    or MAX_LOG_ROWS."""
    source = str(path)
    path = Path(path)
    try:
        size = path.stat().st_size
    except OSError as exc:
        raise DescriptionError(source, "", f"cannot read file ({exc.strerror or exc})") from None
    if not path.is_file():
        raise DescriptionError(source, "", "is not a file")
    if size > MAX_LOG_BYTES:
        raise DescriptionError(source, "", f"{size / 2**20:.4g} MiB is more than the {MAX_LOG_BYTES // 2**20} MiB "
                                           "a log may have")
    try:
        with path.open(encoding="ascii", errors="strict") as handle:
            header = [name.strip() for name in handle.readline().strip().split(",")]
            wanted = ["t"] + [f"qm{i + 1}" for i in range(dof)] + [f"im{i + 1}" for i in range(dof)]
            missing = [name for name in wanted if name not in header]
            if missing:
                shown = ", ".join(header[:12]) + (", ..." if len(header) > 12 else "")
                raise DescriptionError(source, missing[0], f"missing column (needs t, qm1..qm{dof}, im1..im{dof}; "
                                                           f"the header has {shown})")
            columns = [header.index(name) for name in wanted]
            rows = []
            for line_number, line in enumerate(handle, start=2):
                if len(rows) >= MAX_LOG_ROWS:
                    raise DescriptionError(source, "", f"more than {MAX_LOG_ROWS} rows")
                if not line.strip():
                    continue
                fields = line.split(",")
                if len(fields) != len(header):
                    raise DescriptionError(source, f"line {line_number}",
                                           f"{len(fields)} fields, the header has {len(header)}")
                try:
                    rows.append([float(fields[k]) for k in columns])
                except ValueError:
                    raise DescriptionError(source, f"line {line_number}", "a measured column is not a number") from None
    except UnicodeDecodeError:
        raise DescriptionError(source, "", "is not an ASCII text table") from None
    except OSError as exc:
        raise DescriptionError(source, "", f"cannot read file ({exc.strerror or exc})") from None
    data = np.array(rows, dtype=float).reshape(-1, len(wanted))
    bad = ~np.isfinite(data)
    if bad.any():
        row, col = np.argwhere(bad)[0]
        raise DescriptionError(source, f"line {row + 2}", f"{wanted[col]} is not finite")
    if len(data) < 3:
        raise DescriptionError(source, "", f"{len(data)} rows: too few samples")
    t = data[:, 0]
    steps = np.diff(t)
    if np.any(steps <= 0):
        k = int(np.argmax(steps <= 0))
        raise DescriptionError(source, f"line {k + 3}", f"time does not increase (t = {t[k + 1]:.9g} after {t[k]:.9g})")
    step = (t[-1] - t[0]) / (len(t) - 1)
    if np.max(np.abs(steps - step)) > 1e-6 * step:
        k = int(np.argmax(np.abs(steps - step)))
        raise DescriptionError(source, f"line {k + 3}", f"time step {steps[k]:.9g} s differs from the mean step "
                                                        f"{step:.9g} s: the log must be sampled at a constant rate")
    return MeasuredLog(source, t, data[:, 1:1 + dof], data[:, 1 + dof:])


def torque_gains(desc: RobotDescription, p: np.ndarray) -> np.ndarray:
    """Kt Gr per joint (N m/A or N/A): tau = Kt Gr im. A joint without a
    drive, a gear ratio or a torque constant is a DescriptionError."""
    values = dict(zip(desc.parameter_symbols, (float(v) for v in p)))
    gains = []
    for j, joint in enumerate(desc.joints):
        drive = joint.drive
        for attribute in ("gear_ratio", "torque_constant"):
            if drive is None or getattr(drive, attribute) is None:
                key = f"joints[{j}].drive" + ("" if drive is None else f".{attribute}")
                raise DescriptionError(desc.source, key, f"joint {joint.name!r} has no {attribute.replace('_', ' ')}: "
                                                         "the measured torque is Kt Gr im")
        gain = float(sp.sympify(drive.gear_ratio * drive.torque_constant).xreplace(values))
        if not (math.isfinite(gain) and gain != 0.0):
            raise DescriptionError(desc.source, f"joints[{j}].drive", f"Kt Gr of joint {joint.name!r} is {gain}")
        gains.append(gain)
    return np.array(gains)


# --------------------------------------------------------------------------
# filtering, differentiation, decimation


@dataclass(frozen=True)
class Conditioning:
    """How the signals were filtered.

    Attributes:
        rate: sample rate of the log (Hz).
        cutoff: low-pass cutoff (Hz).
        bandwidth: the estimated trajectory bandwidth (Hz) the default cutoff came from (None if given).
        order: Butterworth order (applied forwards and backwards).
        edge: samples dropped at each end.
        decimation: every this many samples kept.
    """

    rate: float
    cutoff: float
    bandwidth: float | None
    order: int
    edge: int
    decimation: int

    @property
    def kept_rate(self) -> float:
        return self.rate / self.decimation


def trajectory_bandwidth(q: np.ndarray, rate: float) -> float:
    """Frequency (Hz) below which BANDWIDTH_ENERGY of the energy of the
    detrended positions ``q`` (N, n) lies (all joints together)."""
    x = q - q.mean(axis=0)
    x = x - np.outer(np.linspace(-0.5, 0.5, len(x)), x[-1] - x[0])  # the end-to-end drift is no frequency
    power = np.sum(np.abs(np.fft.rfft(x * np.hanning(len(x))[:, None], axis=0)) ** 2, axis=1)
    power[0] = 0.0
    total = power.sum()
    if total <= 0.0:
        return 0.0
    k = int(np.searchsorted(np.cumsum(power), BANDWIDTH_ENERGY * total))
    return float(np.fft.rfftfreq(len(x), 1.0 / rate)[min(k, len(power) - 1)])


def default_cutoff(bandwidth: float, rate: float) -> float:
    """CUTOFF_FACTOR x bandwidth, within [MIN_CUTOFF, rate / 10] (Hz)."""
    return float(min(max(CUTOFF_FACTOR * bandwidth, MIN_CUTOFF), rate / 10.0))


def conditioning(rate: float, cutoff: float, bandwidth: float | None = None) -> Conditioning:
    """The filter, edge and decimation of a cutoff (Hz) at a sample rate (Hz)."""
    edge = int(math.ceil(EDGE_PERIODS * rate / cutoff - 1e-9))  # the rate of a log is 1000.0000000000001
    decimation = max(1, int(rate // (DECIMATION_MARGIN * cutoff)))
    return Conditioning(rate, cutoff, bandwidth, ORDER, edge, decimation)


def lowpass(x: np.ndarray, c: Conditioning) -> np.ndarray:
    """Zero-phase Butterworth low-pass along axis 0 (scipy sosfiltfilt)."""
    sos = butter(c.order, c.cutoff, fs=c.rate, output="sos")
    return sosfiltfilt(sos, x, axis=0)


@dataclass(frozen=True)
class Samples:
    """The conditioned signals at the kept samples (K of them).

    Attributes:
        t: (K,) s.
        q, dq, ddq: filtered positions and their derivatives, (K, n).
        tau: filtered joint torque Kt Gr im, (K, n) N m or N.
        tau_raw: the unfiltered torque at the same samples, (K, n).
        sign: sign(dq) at the full rate, filtered like the torque, (K, n).
        sign2: sign(dq)^2 likewise, (K, n).
    """

    t: np.ndarray
    q: np.ndarray
    dq: np.ndarray
    ddq: np.ndarray
    tau: np.ndarray
    tau_raw: np.ndarray
    sign: np.ndarray
    sign2: np.ndarray

    @property
    def count(self) -> int:
        return len(self.t)


def usable_samples(rows: int, c: Conditioning) -> int:
    """How many samples of a log of ``rows`` rows survive the edges and the decimation."""
    inner = rows - 2 * c.edge
    return 0 if inner <= 0 else (inner - 1) // c.decimation + 1


def condition_signals(log: MeasuredLog, gains: np.ndarray, c: Conditioning) -> Samples:
    """Filter, differentiate (central differences of the filtered positions),
    drop the edges and decimate (module docstring)."""
    h = 1.0 / c.rate
    q = lowpass(log.qm, c)
    dq = np.gradient(q, h, axis=0)
    ddq = np.gradient(dq, h, axis=0)
    tau_raw = log.im * gains
    tau = lowpass(tau_raw, c)
    sign = np.sign(dq)
    keep = slice(c.edge, len(log.t) - c.edge, c.decimation)
    return Samples(log.t[keep], q[keep], dq[keep], ddq[keep], tau[keep], tau_raw[keep],
                   lowpass(sign, c)[keep], lowpass(sign**2, c)[keep])


# --------------------------------------------------------------------------
# the stacked regressor


def coulomb_columns(names: Sequence[str]) -> dict[int, tuple[int, str]]:
    """Column -> (joint index, 'fc' or 'fo') of the Coulomb columns of a regressor."""
    found = {}
    for k, name in enumerate(names):
        for prefix in ("fc", "fo"):
            if name.startswith(prefix) and name[2:].isdigit():
                found[k] = (int(name[2:]) - 1, prefix)
    return found


def regressor_at(y_batch: Callable[..., np.ndarray], names: Sequence[str], s: Samples,
                 p: np.ndarray, *, filtered_signs: bool = True) -> np.ndarray:
    """Y at every sample, (K, n, columns); the Coulomb columns from the
    filtered signs (to match the filtered torque), else sign(dq) itself."""
    y = np.array(y_batch(s.q, s.dq, s.ddq, np.tile(p, (s.count, 1))), dtype=float)
    if filtered_signs:
        for k, (j, kind) in coulomb_columns(names).items():
            y[:, j, k] = s.sign[:, j] if kind == "fc" else s.sign2[:, j]
    return y


#: A joint's row is used only where it moves faster than this fraction of its
#: largest speed in the main log: at rest its friction is static (anywhere in
#: [-fc, fc]), which the model's fc sign(dq) does not describe (Gautier 1990).
MOVING_FRACTION = 0.05


def moving(dq: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """(K, n) mask of the samples where each joint moves: |dq_j| at least
    MOVING_FRACTION of the largest |dq_j| of ``reference`` (the main log's)."""
    return np.abs(dq) >= MOVING_FRACTION * np.max(np.abs(reference), axis=0)


def stack(w: np.ndarray, tau: np.ndarray,
          keep: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(W, b, joint of each row): regressor columns at every sample
    (K, n, columns; e.g. the base ones, ``base.columns(y)``) and the torques
    stacked, rows grouped by joint (joint 1's samples, then joint 2's, ...),
    only the samples ``keep`` (K, n) marks (default every one)."""
    keep = np.ones(tau.shape, dtype=bool) if keep is None else keep
    rows = [w[keep[:, j], j, :] for j in range(tau.shape[1])]
    values = [tau[keep[:, j], j] for j in range(tau.shape[1])]
    joint = np.concatenate([np.full(len(v), j) for j, v in enumerate(values)])
    return np.concatenate(rows, axis=0), np.concatenate(values), joint


# --------------------------------------------------------------------------
# least squares


@dataclass(frozen=True)
class Estimate:
    """A least-squares estimate of the base parameters.

    Attributes:
        values: (b,).
        sigma: standard deviations, (b,), same units.
        residual_sigma: per joint, the residual's standard deviation (N m or N), (n,).
        weights: per joint row weight (1 for OLS), (n,).
    """

    values: np.ndarray
    sigma: np.ndarray
    residual_sigma: np.ndarray
    weights: np.ndarray

    @property
    def relative_sigma(self) -> np.ndarray:
        """sigma in % of |value| (inf where the value is 0)."""
        with np.errstate(divide="ignore"):
            return 100.0 * self.sigma / np.abs(self.values)


@dataclass(frozen=True)
class Identification:
    """OLS and WLS of one stacked system and its conditioning."""

    ordinary: Estimate
    weighted: Estimate
    condition: float
    rows: int


def scaled_condition(w: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """(cond, singular values, right singular vectors) of W with unit-norm columns (zero columns kept at 0)."""
    norms = np.linalg.norm(w, axis=0)
    scaled = w / np.where(norms > 0.0, norms, 1.0)
    _, s, vt = np.linalg.svd(scaled, full_matrices=False)
    condition = float(s[0] / s[-1]) if s[-1] > 0.0 else math.inf
    return condition, s, vt


def unseen_combinations(s: np.ndarray, vt: np.ndarray, names: Sequence[str], limit: float) -> list[str]:
    """The near-null-space directions (singular value below s_max / limit) as
    text, each naming its leading base parameters with their weights."""
    texts = []
    for k in np.flatnonzero(s < s[0] / limit):
        v = vt[k] / np.abs(vt[k]).max()
        lead = np.argsort(-np.abs(v))[:3]
        texts.append(" + ".join(f"{v[i]:.2g} {names[i]}" for i in lead if abs(v[i]) >= 0.1))
    return texts


def _solve(w: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """x and (W^T W)^-1 by the SVD (W has full rank here)."""
    u, s, vt = np.linalg.svd(w, full_matrices=False)
    x = vt.T @ ((u.T @ b) / s)
    return x, (vt.T / s**2) @ vt


def least_squares(w: np.ndarray, b: np.ndarray, joint_of_row: np.ndarray, names: Sequence[str]) -> Identification:
    """OLS and Gautier's weighted LS of W x = b (row k a row of joint ``joint_of_row[k]``).

    OLS: sigma_r^2 = |b - W x|^2 / (r - c), cov = sigma_r^2 (W^T W)^-1 (r rows,
    c columns). WLS: joint j's rows divided by sigma_j, sigma_j^2 = |r_j|^2 /
    (r_j - c_j) from the OLS residual r_j of its rows (c_j the columns not
    zero there), then the same formulas on the weighted system.

    Raises IdentificationError when the column-scaled W has a condition
    number above MAX_CONDITION, naming the combinations the data does not see."""
    rows, columns = w.shape
    if rows < ROWS_PER_PARAMETER * columns:
        raise IdentificationError(f"{rows} stacked rows for {columns} base parameters: at least "
                                  f"{ROWS_PER_PARAMETER * columns} needed")
    condition, s, vt = scaled_condition(w)
    if not condition <= MAX_CONDITION:
        unseen = unseen_combinations(s, vt, names, MAX_CONDITION)
        raise IdentificationError(f"the trajectory does not excite every base parameter: cond(W) = {condition:.3g} "
                                  f"(limit {MAX_CONDITION:.0e}); not seen: {'; '.join(unseen)}")
    dof = int(joint_of_row.max()) + 1

    def estimate(weights: np.ndarray) -> Estimate:
        scale = weights[joint_of_row]
        x, inverse = _solve(w * scale[:, None], b * scale)
        r = b - w @ x
        weighted = r * scale
        variance = float(weighted @ weighted) / (rows - columns)
        spread = np.empty(dof)
        for j in range(dof):
            block = joint_of_row == j
            seen = int(np.count_nonzero(np.any(w[block] != 0.0, axis=0)))
            spread[j] = math.sqrt(float(r[block] @ r[block]) / max(int(block.sum()) - seen, 1))
        return Estimate(x, np.sqrt(variance * np.diag(inverse)), spread, weights)

    ordinary = estimate(np.ones(dof))
    largest = float(ordinary.residual_sigma.max())
    if largest == 0.0:  # data without noise: nothing to weigh by
        return Identification(ordinary, ordinary, condition, rows)
    weighted = estimate(1.0 / np.maximum(ordinary.residual_sigma, 1e-12 * largest))
    return Identification(ordinary, weighted, condition, rows)


# --------------------------------------------------------------------------
# the parameter overlay


@dataclass(frozen=True)
class Overlay:
    """The robot file's parameters fitted to identified base parameters.

    Attributes:
        names: every parameter of the robot file, in order.
        values: their fitted values (the fixed ones at nominal), (len(names),).
        fitted: names of the parameters that were free.
        undetermined: fitted ones the base parameters do not see (kept near nominal).
        residual: per base parameter, (pi_base(p) - identified) / sigma, (b,).
        unrepresented: base parameters the fit misses by more than 3 sigma.
    """

    names: tuple[str, ...]
    values: np.ndarray
    fitted: tuple[str, ...]
    undetermined: tuple[str, ...]
    residual: np.ndarray
    unrepresented: tuple[str, ...]


def _symbols(expressions: Sequence[object]) -> set[sp.Symbol]:
    found: set[sp.Symbol] = set()
    for e in expressions:
        if e is not None:
            found |= sp.sympify(e).free_symbols
    return found


def fittable_parameters(desc: RobotDescription) -> tuple[str, ...]:
    """The parameters that enter only the inertial, friction and rotor data
    (mass, centre of mass, inertia, friction, rotor inertia and damping);
    any parameter that also enters the kinematics (DH rows, placements,
    base, tool), gravity or the electrical drive constants is not fitted."""
    fixed = _symbols([*desc.gravity, *desc.base, *desc.tool])
    free: set[sp.Symbol] = set()
    for joint in desc.joints:
        if joint.dh is not None:
            fixed |= _symbols([joint.dh.a, joint.dh.alpha, joint.dh.d, joint.dh.theta])
        if joint.placement is not None:
            fixed |= _symbols([*joint.placement.xyz, *joint.placement.rpy, *joint.placement.axis])
        free |= _symbols([joint.inertial.mass, *joint.inertial.com, *joint.inertial.inertia,
                          joint.friction.viscous, joint.friction.coulomb_positive, joint.friction.coulomb_negative])
        if joint.drive is not None:
            d = joint.drive
            fixed |= _symbols([d.gear_ratio, d.torque_constant, d.back_emf_constant, d.resistance, d.inductance])
            free |= _symbols([d.rotor_inertia, d.rotor_damping])
    names = {s.name for s in free - fixed}
    return tuple(p.name for p in desc.parameters if p.name in names)


def nonnegative_parameters(desc: RobotDescription) -> set[str]:
    """Parameters that are, by themselves, a link's mass or a drive's rotor
    inertia: the fit keeps them >= 0."""
    found = set()
    for joint in desc.joints:
        for e in (joint.inertial.mass, None if joint.drive is None else joint.drive.rotor_inertia):
            if isinstance(e, sp.Symbol):
                found.add(e.name)
    return found


def fit_overlay(desc: RobotDescription, pi_of: Callable[[np.ndarray], np.ndarray], base: BaseParameters,
                p: np.ndarray, identified: np.ndarray, sigma: np.ndarray, *,
                regularisation: float = 1e-3) -> Overlay:
    """The fittable parameters minimising |(pi_base(p) - identified) / sigma|^2
    + regularisation^2 |(p - nominal) / scale|^2 (scale: |nominal|, or 1 for
    a nominal 0), from the nominal values (scipy least_squares, trf); masses
    and rotor inertias that are one parameter stay >= 0.

    Args:
        pi_of: the standard parameters of the regressor as a function of p.
        base: the base parameters (their grouping).
        p: the nominal parameters, (len(desc.parameters),).
        identified, sigma: the estimate and its standard deviations, (b,).
    """
    names = tuple(par.name for par in desc.parameters)
    fitted = fittable_parameters(desc)
    index = [names.index(n) for n in fitted]
    nominal = np.asarray(p, float)
    floor = np.maximum(sigma, 1e-9 * np.maximum(np.abs(identified), 1e-12))  # an exact fit has sigma 0
    if not index:
        residual = (base.values(pi_of(nominal)) - identified) / floor
        return Overlay(names, nominal.copy(), (), (), residual,
                       tuple(base.base_names[i] for i in np.flatnonzero(np.abs(residual) > 3.0)))
    scale = np.where(nominal[index] != 0.0, np.abs(nominal[index]), 1.0)

    def full(x: np.ndarray) -> np.ndarray:
        values = nominal.copy()
        values[index] = nominal[index] + x * scale
        return values

    def misfit(x: np.ndarray) -> np.ndarray:
        return (base.values(pi_of(full(x))) - identified) / floor

    def residuals(x: np.ndarray) -> np.ndarray:
        return np.concatenate([misfit(x), regularisation * x])

    positive = nonnegative_parameters(desc)
    lower = np.array([-nominal[i] / s if n in positive and nominal[i] >= 0.0 else -np.inf
                      for n, i, s in zip(fitted, index, scale)])
    result = scipy_least_squares(residuals, np.zeros(len(index)), bounds=(lower, np.inf), method="trf",
                                 x_scale=1.0, xtol=1e-14, ftol=1e-14, gtol=1e-14, max_nfev=200 * (len(index) + 1))
    x = result.x
    # the parameters the base set does not see: their column of d misfit / dx vanishes
    step = 1e-6
    jac = np.column_stack([(misfit(x + step * e) - misfit(x - step * e)) / (2 * step) for e in np.eye(len(x))])
    seen = np.linalg.norm(jac, axis=0) > 1e-9 * max(float(np.linalg.norm(jac)), 1e-300)
    residual = misfit(x)
    return Overlay(names, full(x), fitted, tuple(n for n, s in zip(fitted, seen) if not s), residual,
                   tuple(base.base_names[i] for i in np.flatnonzero(np.abs(residual) > 3.0)))


def overlay_yaml(robot: str, overlay: Overlay, provenance: Sequence[str]) -> str:
    """``robot: NAME`` and ``parameters: {name: value}``, with comment lines."""
    lines = [f"# {line}" for line in provenance]
    lines.append(f"robot: {robot}")
    lines.append("parameters:")
    for name, value in zip(overlay.names, overlay.values):
        lines.append(f"  {name}: {float(value)!r}")
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------
# the whole pipeline


@dataclass(frozen=True)
class Result:
    """Everything the ``identify`` command reports.

    Attributes:
        conditioning: the filter used.
        identification: OLS and WLS on the identification data.
        nominal: the base parameters of the robot file's values, (b,).
        chosen: 'weighted' or 'ordinary': the estimate validated and fitted.
        validation: the validation samples.
        predicted: the chosen model's torque on them, (K, n) (Coulomb terms of the filtered signs).
        predicted_raw: the same with sign(dq) itself, to compare with the unfiltered torque.
        validation_source: which data validated (the file or the held-out part).
        samples: the identification samples.
    """

    conditioning: Conditioning
    identification: Identification
    nominal: np.ndarray
    chosen: str
    samples: Samples
    validation: Samples
    predicted: np.ndarray
    predicted_raw: np.ndarray
    validation_source: str
    in_motion: np.ndarray  #: (K, n) the validation samples where each joint moves (the RMS is over these)
    physical: PhysicalCheck
    standard_names: tuple[str, ...]  #: the regressor's columns (the physical check's parameters)

    @property
    def estimate(self) -> Estimate:
        return getattr(self.identification, self.chosen)

    @property
    def rms(self) -> np.ndarray:
        """Per joint RMS of filtered measured minus predicted torque on the
        validation samples where the joint moves (:func:`moving`)."""
        return _masked_rms(self.validation.tau - self.predicted, self.in_motion)

    @property
    def rms_unfiltered(self) -> np.ndarray:
        """The same against the unfiltered measured torque (includes the sensor noise)."""
        return _masked_rms(self.validation.tau_raw - self.predicted_raw, self.in_motion)


def _masked_rms(error: np.ndarray, keep: np.ndarray) -> np.ndarray:
    """Per column RMS of ``error`` over the rows ``keep`` marks (NaN for none)."""
    counts = keep.sum(axis=0)
    squares = (np.where(keep, error, 0.0) ** 2).sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.sqrt(squares / counts)


def _check_length(log: MeasuredLog, c: Conditioning, columns: int, dof: int) -> None:
    kept = usable_samples(len(log.t), c)
    needed = -(-ROWS_PER_PARAMETER * columns // dof)
    if kept < needed:
        raise DescriptionError(log.source, "", f"too short: {len(log.t)} samples ({log.t[-1] - log.t[0]:.4g} s) leave "
                                               f"{kept} after filtering (cutoff {c.cutoff:.4g} Hz, {c.edge} dropped "
                                               f"at each end, 1 in {c.decimation} kept); {columns} base "
                                               f"parameters need {needed}")


def prepare(log: MeasuredLog, validation: MeasuredLog | None, cutoff: float | None, count: int,
            dof: int) -> tuple[Conditioning, MeasuredLog, MeasuredLog]:
    """The conditioning (default cutoff from ``log``'s bandwidth), the data
    to identify from and the data to validate on (``validation``, or the
    last HOLDOUT of ``log``), each checked long enough for ``count`` base
    parameters (DescriptionError naming the file otherwise)."""
    if validation is not None and abs(validation.rate - log.rate) > 1e-6 * log.rate:
        raise DescriptionError(validation.source, "t", f"sampled at {validation.rate:.6g} Hz, the main log at "
                                                       f"{log.rate:.6g} Hz")
    bandwidth = None
    if cutoff is None:
        bandwidth = trajectory_bandwidth(log.qm, log.rate)
        cutoff = default_cutoff(bandwidth, log.rate)
    elif not cutoff < log.rate / 2.0:
        raise DescriptionError(log.source, "t", f"--cutoff {cutoff:g} Hz is not below the Nyquist frequency "
                                                f"{log.rate / 2:.6g} Hz of the log")
    c = conditioning(log.rate, cutoff, bandwidth)
    if validation is None:
        split = int(round((1.0 - HOLDOUT) * len(log.t)))
        main = log.part(0, split, log.source)
        validation = log.part(split, len(log.t), f"the last {HOLDOUT:.0%} of {log.source} "
                                                 f"(t >= {log.t[split]:.6g} s, not used to identify)")
    else:
        main = log
    _check_length(main, c, count, dof)
    _check_length(validation, c, 1, dof)
    return c, main, validation


def identify(desc: RobotDescription, reg: Regressor, y_batch: Callable[..., np.ndarray], base: BaseParameters,
             pi_of: Callable[[np.ndarray], np.ndarray], p: np.ndarray, log: MeasuredLog, *,
             validation: MeasuredLog | None = None, cutoff: float | None = None,
             weighted: bool = True) -> Result:
    """Identify the base parameters from ``log``, validate on ``validation``
    (or on the last HOLDOUT of ``log``, then not used to identify).

    Args:
        desc, reg, base: the robot, its regressor and base parameters.
        y_batch: the compiled regressor, batch form (Q, DQ, DDQ, P) -> (K, n, columns).
        pi_of: p -> the standard parameters (regressor values).
        p: nominal robot parameters.
        cutoff: low-pass cutoff (Hz); default :func:`default_cutoff` of the main log's bandwidth.
        weighted: validate the WLS estimate (else the OLS one).
    """
    gains = torque_gains(desc, p)
    c, main, validation = prepare(log, validation, cutoff, base.count, desc.dof)
    samples = condition_signals(main, gains, c)
    y = regressor_at(y_batch, reg.names, samples, p)
    keep = moving(samples.dq, samples.dq)
    w, b, joint = stack(base.columns(y), samples.tau, keep)
    result = least_squares(w, b, joint, base.base_names)
    chosen = "weighted" if weighted else "ordinary"
    checked = condition_signals(validation, gains, c)
    x = getattr(result, chosen).values
    predicted = base.columns(regressor_at(y_batch, reg.names, checked, p)) @ x
    predicted_raw = base.columns(regressor_at(y_batch, reg.names, checked, p, filtered_signs=False)) @ x
    standard, _, _ = stack(y, samples.tau, keep)
    physical = physical_estimates(standard, b, joint, getattr(result, chosen).weights, reg, pi_of(p))
    return Result(c, result, base.values(pi_of(p)), chosen, samples, checked, predicted, predicted_raw,
                  validation.source, moving(checked.dq, samples.dq), physical, reg.names)


@dataclass(frozen=True)
class PhysicalCheck:
    """The standard parameters behind the identified base ones, and their
    physical consistency (:mod:`.physical`).

    Attributes:
        unconstrained: the least-squares standard parameters nearest the
            nominal ones (the base estimate, completed by the prior in the
            directions the data cannot see).
        unconstrained_links: the consistency report of each of its links.
        consistent: the log-Cholesky estimate: every link consistent.
        residual_ratio: its weighted residual norm over the unconstrained one's.
    """

    unconstrained: np.ndarray
    unconstrained_links: tuple[LinkReport, ...]
    consistent: ConsistentEstimate
    residual_ratio: float


def physical_estimates(w: np.ndarray, b: np.ndarray, joint: np.ndarray, joint_weights: np.ndarray,
                       reg: Regressor, prior: np.ndarray) -> PhysicalCheck:
    """Both standard-parameter estimates on the stacked standard regressor
    ``w`` (rows weighted as the chosen base estimate's, 1 / sigma_j per joint)."""
    weights = np.asarray(joint_weights, float)[joint] ** 2
    free = anchored_least_squares(w, b, prior, weights)
    consistent = consistent_estimate(w, b, reg.names, reg.links, prior, weights=weights)

    def cost(pi: np.ndarray) -> float:
        return float(np.sqrt(np.sum(weights * (w @ pi - b) ** 2)))

    return PhysicalCheck(free, consistency(free, reg.links), consistent, cost(consistent.pi) / cost(free))
