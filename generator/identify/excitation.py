"""Exciting trajectories for identification (issue 13): the coefficients
of a finite Fourier series per joint (:mod:`.fourier`; Swevers et al. 1997)
that minimise the condition number of the base regressor stacked over one
period, subject to the joint position, velocity and acceleration limits at
every sample (SciPy's SLSQP; the objective is log cond, smooth where the
stack has full rank). The series is periodic, so a run can average periods,
and band-limited to L harmonics.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from .base import BaseParameters
from .fourier import FourierTrajectory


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


def rest_residuals(tr: FourierTrajectory) -> np.ndarray:
    """dq(0) and ddq(0) of every joint: zero for a series that starts at rest
    (sum_l a_jl = 0 and sum_l l b_jl = 0), so that a plant at rest at q(0)
    is on the trajectory from its first sample."""
    orders = np.arange(1, tr.harmonics + 1)
    return np.concatenate([tr.a.sum(axis=1), tr.b @ orders])


def _to_rest(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The nearest coefficients (least squares, per joint) that start at rest."""
    orders = np.arange(1, a.shape[1] + 1, dtype=float)
    a = a - a.mean(axis=1, keepdims=True)
    b = b - np.outer(b @ orders, orders) / float(orders @ orders)
    return a, b


def random_feasible(limits: ExcitationLimits, harmonics: int, period: float, rng: np.random.Generator,
                    samples: int, rest_start: bool = False) -> FourierTrajectory:
    """A random trajectory scaled into the limits (the baseline to compare
    with); with ``rest_start``, one that starts at rest (needs 2 harmonics)."""
    n = len(limits.lower)
    centre = (limits.lower + limits.upper) / 2.0
    a, b = rng.normal(size=(n, harmonics)), rng.normal(size=(n, harmonics))
    if rest_start:
        if harmonics < 2:
            raise ValueError("a series that starts at rest needs at least 2 harmonics")
        a, b = _to_rest(a, b)
    tr = FourierTrajectory(period, centre.copy(), a, b)
    for _ in range(60):
        if np.all(constraint_margins(tr, limits, samples) >= 0.0):
            return tr
        tr = FourierTrajectory(period, centre.copy(), tr.a * 0.8, tr.b * 0.8)
    raise ValueError("no random trajectory fits these limits")


def optimise_excitation(base: BaseParameters, y_of: Callable[..., np.ndarray], p: np.ndarray,
                        limits: ExcitationLimits, *, harmonics: int = 5, period: float = 10.0,
                        samples: int = 100, seed: int = 0, iterations: int = 60,
                        start: FourierTrajectory | None = None, rest_start: bool = False) -> Excitation:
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
        rest_start: constrain dq(0) = ddq(0) = 0 (:func:`rest_residuals`).
    """
    n = len(limits.lower)
    rng = np.random.default_rng(seed)
    first = start if start is not None else random_feasible(limits, harmonics, period, rng, samples, rest_start)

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

    constraints = [{"type": "ineq", "fun": margins}]
    if rest_start:
        constraints.append({"type": "eq", "fun": lambda x: rest_residuals(_unpack(x, n, harmonics, period))})
    result = minimize(objective, _pack(first), method="SLSQP", constraints=constraints,
                      options={"maxiter": iterations, "ftol": 1e-6})
    best = _unpack(result.x, n, harmonics, period)
    if rest_start:  # exactly at rest (SLSQP meets equalities to its tolerance only)
        a, b = _to_rest(best.a, best.b)
        best = FourierTrajectory(period, best.q0, a, b)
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
