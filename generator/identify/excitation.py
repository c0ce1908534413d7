"""Exciting trajectories for identification (issue 13): finite Fourier
series per joint (Swevers, Ganseman, Tukel, De Schutter, Van Brussel 1997),

    q_j(t)   = q0_j + sum_l  a_jl/(w l) sin(w l t) - b_jl/(w l) cos(w l t)
    dq_j(t)  =        sum_l  a_jl cos(w l t) + b_jl sin(w l t)
    ddq_j(t) =        sum_l -a_jl w l sin(w l t) + b_jl w l cos(w l t)

with w = 2 pi / T the base frequency: periodic, so a run can average
periods, and band-limited to L harmonics. The coefficients minimise the
condition number of the base regressor stacked over one period, subject to
the joint position, velocity and acceleration limits at every sample
(SciPy's SLSQP; the objective is log cond, smooth where the stack has full
rank).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from .base import BaseParameters


@dataclass(frozen=True)
class FourierTrajectory:
    """One period of a finite Fourier series per joint.

    Attributes:
        period: T (s).
        q0: offsets, (n,).
        a, b: coefficients, (n, L) each (rad/s or m/s).
    """

    period: float
    q0: np.ndarray
    a: np.ndarray
    b: np.ndarray

    @property
    def harmonics(self) -> int:
        return self.a.shape[1]

    def evaluate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q, dq, ddq), each (len(t), n)."""
        t = np.asarray(t, float)[:, None, None]
        w = 2.0 * np.pi / self.period
        wl = w * np.arange(1, self.harmonics + 1)[None, None, :]
        s, c = np.sin(wl * t), np.cos(wl * t)
        a, b = self.a[None], self.b[None]
        q = self.q0[None] + np.sum(a / wl * s - b / wl * c, axis=2)
        dq = np.sum(a * c + b * s, axis=2)
        ddq = np.sum(-a * wl * s + b * wl * c, axis=2)
        return q, dq, ddq


@dataclass(frozen=True)
class ExcitationLimits:
    """Per joint bounds the trajectory must respect at every sample."""

    lower: np.ndarray
    upper: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray


@dataclass(frozen=True)
class Excitation:
    trajectory: FourierTrajectory
    condition: float  #: cond of the stacked base regressor over the samples
    samples: int
    converged: bool
    message: str


def stacked_condition(base: BaseParameters, y_of: Callable[..., np.ndarray], p: np.ndarray,
                      trajectory: FourierTrajectory, samples: int) -> float:
    """cond(W_base) over ``samples`` evenly spaced times of one period."""
    t = np.arange(samples) * trajectory.period / samples
    q, dq, ddq = trajectory.evaluate(t)
    w = np.vstack([base.columns(y_of(q[k], dq[k], ddq[k], p)) for k in range(samples)])
    return float(np.linalg.cond(w))


def _pack(tr: FourierTrajectory) -> np.ndarray:
    return np.concatenate([tr.q0, tr.a.ravel(), tr.b.ravel()])


def _unpack(x: np.ndarray, n: int, harmonics: int, period: float) -> FourierTrajectory:
    k = n * harmonics
    return FourierTrajectory(period, x[:n], x[n:n + k].reshape(n, harmonics), x[n + k:].reshape(n, harmonics))


def constraint_margins(tr: FourierTrajectory, limits: ExcitationLimits, samples: int) -> np.ndarray:
    """Every bound's slack at every sample (>= 0 when feasible)."""
    t = np.arange(samples) * tr.period / samples
    q, dq, ddq = tr.evaluate(t)
    return np.concatenate([(q - limits.lower).ravel(), (limits.upper - q).ravel(),
                           (limits.velocity - np.abs(dq)).ravel(), (limits.acceleration - np.abs(ddq)).ravel()])


def random_feasible(limits: ExcitationLimits, harmonics: int, period: float, rng: np.random.Generator,
                    samples: int) -> FourierTrajectory:
    """A random trajectory scaled into the limits (the baseline to compare with)."""
    n = len(limits.lower)
    centre = (limits.lower + limits.upper) / 2.0
    a, b = rng.normal(size=(n, harmonics)), rng.normal(size=(n, harmonics))
    tr = FourierTrajectory(period, centre.copy(), a, b)
    for _ in range(60):
        if np.all(constraint_margins(tr, limits, samples) >= 0.0):
            return tr
        tr = FourierTrajectory(period, centre.copy(), tr.a * 0.8, tr.b * 0.8)
    raise ValueError("no random trajectory fits these limits")


def optimise_excitation(base: BaseParameters, y_of: Callable[..., np.ndarray], p: np.ndarray,
                        limits: ExcitationLimits, *, harmonics: int = 5, period: float = 10.0,
                        samples: int = 100, seed: int = 0, iterations: int = 60,
                        start: FourierTrajectory | None = None) -> Excitation:
    """Fourier coefficients minimising cond(W_base) within ``limits``.

    Args:
        base: the base parameters (which columns of Y are stacked).
        y_of: the compiled regressor, (q, dq, ddq, p) -> (n, columns).
        p: robot parameters.
        limits: position, velocity and acceleration bounds per joint.
        harmonics, period: L and T of the series.
        samples: times per period at which the stack and the bounds are taken.
        seed: of the random feasible start (when ``start`` is not given).
        iterations: SLSQP iteration limit.
    """
    n = len(limits.lower)
    rng = np.random.default_rng(seed)
    first = start if start is not None else random_feasible(limits, harmonics, period, rng, samples)

    def objective(x: np.ndarray) -> float:
        value = stacked_condition(base, y_of, p, _unpack(x, n, harmonics, period), samples)
        return float(np.log(value)) if np.isfinite(value) else 1e3

    # the bounds are imposed 1 % inside, at 4 times the samples: between two
    # samples a band-limited series overshoots by far less (tested on a fine grid)
    inner = ExcitationLimits(limits.lower + 0.01 * (limits.upper - limits.lower),
                             limits.upper - 0.01 * (limits.upper - limits.lower),
                             0.99 * limits.velocity, 0.99 * limits.acceleration)

    def margins(x: np.ndarray) -> np.ndarray:
        return constraint_margins(_unpack(x, n, harmonics, period), inner, 4 * samples)

    result = minimize(objective, _pack(first), method="SLSQP", constraints=[{"type": "ineq", "fun": margins}],
                      options={"maxiter": iterations, "ftol": 1e-6})
    best = _unpack(result.x, n, harmonics, period)
    if np.min(constraint_margins(best, limits, 4 * samples)) < 0.0:  # SLSQP may stop outside: keep the start
        best = first
    return Excitation(best, stacked_condition(base, y_of, p, best, samples), samples, bool(result.success),
                      str(result.message))


def limits_of(lower: Sequence[float], upper: Sequence[float], velocity: Sequence[float],
              acceleration: Sequence[float], margin: float = 0.05) -> ExcitationLimits:
    """Bounds with a margin cut off each end of the position range."""
    lo, hi = np.asarray(lower, float), np.asarray(upper, float)
    span = hi - lo
    return ExcitationLimits(lo + margin * span, hi - margin * span, np.asarray(velocity, float),
                            np.asarray(acceleration, float))
