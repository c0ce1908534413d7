"""Exciting trajectories by CasADi and IPOPT (issue 13): the same Fourier
series and bounds as :func:`.excitation.optimise_excitation` (SciPy's SLSQP
on log cond with finite differences), solved as one nonlinear programme on
exact derivatives, optionally with the tool kept above a floor.

The objective. cond(W) = sigma_max / sigma_min of the stacked base regressor
W (N n x b) is not differentiable where the extreme singular values cross,
and an eigen-decomposition has no closed-form derivative CasADi can build.
With A = W^T W (eigenvalues lambda_1..b = sigma^2) we minimise instead

    f_k(x) = (log tr(A^k) + log tr(A^-k)) / k,        k = ORDER = 32,

the log of a Schatten-k condition number (squared): a smooth function of the
entries of A wherever W has full rank, invariant to the scale of W as cond is,
and as tight as one likes, since lambda_max^k <= tr(A^k) <= b lambda_max^k
and likewise for 1/lambda_min:

    2 log cond(W) <= f_k(x) <= 2 log cond(W) + (2/k) log b.

k = 1 is the Frobenius condition number ||W||_F ||W^+||_F; on the thesis arm
it stops 10-25 % above the cond SLSQP reaches on log cond itself, k = 32
within 2 % (b = 19: the bound's gap is 0.18 in log cond^2). The alternatives a
field expert weighs: the D-optimal -log det(A) (Swevers et al. 1997) rewards
amplitude rather than balance, and an epigraph on the extreme eigenvalues
needs semidefinite constraints IPOPT cannot take. tr(A^-1) comes from CasADi's
symbolic Cholesky factor (A = R^T R, tr(A^-1) = ||R^-1||_F^2), so the
gradient is exact; IPOPT approximates the Hessian (L-BFGS). The true cond(W)
of the result is what is reported (:func:`.excitation.stacked_condition`).

The constraints. The series is linear in its coefficients x = (q0, a, b), so
q, dq and ddq at the samples are constant matrices times x: the position,
velocity and acceleration bounds, 1 % inside (as the SLSQP route), on a
grid fine enough that no peak between its points can cross them
(:func:`bound_grid`), are linear rows; the start at rest (dq(0) = ddq(0) = 0,
:func:`.excitation.rest_residuals`) is linear equalities; the floor is the
tool's height z(q(t)) >= floor + FLOOR_MARGIN at the same grid (the model's
``position``, translated from SymPy into CasADi). The result is checked on
a grid CHECK times finer than the samples before it is kept.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import casadi as ca
import numpy as np
import sympy as sp

from ..export.casadi import sympy_function
from .base import BaseParameters, Symbols
from .excitation import (Excitation, ExcitationLimits, _pack, _to_rest, _unpack, constraint_margins,
                         random_feasible, stacked_condition)
from .fourier import FourierTrajectory

#: the bounds are imposed at least this many times per harmonic and period (see bound_grid)
PER_HARMONIC = 32
#: the result is checked at CHECK times the samples
CHECK = 50
#: the floor is imposed this far above the height asked for (m)
FLOOR_MARGIN = 1e-3
#: k of the objective (log tr A^k + log tr A^-k) / k: within (2/k) log b of 2 log cond
ORDER = 32
#: IPOPT's wall-time bound per solve (s)
TIME_LIMIT = 300.0


@dataclass(frozen=True)
class CasadiRegressor:
    """The model pieces the programme is built from.

    Attributes:
        regressor: (q, dq, ddq, p) -> Y_base (n, b): the base columns of the
            regressor, in the order of ``BaseParameters.independent``.
        height: (q, p) -> the tool's z in the base frame (m), (1, 1); None
            when the robot has no z in its task space.
    """

    regressor: ca.Function
    height: ca.Function | None


def casadi_regressor(matrix: sp.Matrix, base: BaseParameters, symbols: Symbols,
                     position: sp.Matrix | None = None) -> CasadiRegressor:
    """CasADi Functions of the base regressor and of the tool height.

    Args:
        matrix: the standard regressor (n, columns) in the symbols below.
        base: which columns are the base parameters.
        symbols: q, dq, ddq, p of ``matrix``.
        position: the tool position (3, 1) in q and p, or None (no floor).
    """
    columns = sp.Matrix(matrix)[:, list(base.independent)]
    groups = [symbols.q, symbols.dq, symbols.ddq, symbols.p]
    regressor = sympy_function("base_regressor", columns, groups, ["q", "dq", "ddq", "p"])
    height = None
    if position is not None:
        height = sympy_function("height", sp.Matrix(position)[2:3, :], [symbols.q, symbols.p], ["q", "p"])
    return CasadiRegressor(regressor, height)


def bound_grid(samples: int, harmonics: int) -> int:
    """Times per period at which the bounds are imposed: enough that a series
    with L harmonics cannot peak more than 0.5 % of its amplitude above its
    largest sampled value. At a peak t* the slope vanishes, so the nearest
    sample (at most h/2 away) lies within |f''| h^2/8 of it, and Bernstein's
    inequality |f''| <= (w L)^2 max|f| bounds that by (pi L / G)^2 / 2 of the
    amplitude, 0.48 % for G = 32 L: below the 1 % the bounds are tightened by."""
    return max(samples, PER_HARMONIC * harmonics)


def fourier_maps(n: int, harmonics: int, period: float, t: np.ndarray) -> tuple[np.ndarray, ...]:
    """The matrices Q, DQ, DDQ (len(t) n, n + 2 n L) with q(t_k)_j = (Q x)[k n + j]
    for x packed as (q0, a row by row, b row by row); q0 enters Q only."""
    w = 2.0 * np.pi / period
    wl = w * np.arange(1, harmonics + 1)
    s, c = np.sin(np.outer(t, wl)), np.cos(np.outer(t, wl))
    size = n + 2 * n * harmonics
    maps = [np.zeros((len(t), n, size)) for _ in range(3)]
    for j in range(n):
        a = slice(n + j * harmonics, n + (j + 1) * harmonics)
        b = slice(n + n * harmonics + j * harmonics, n + n * harmonics + (j + 1) * harmonics)
        maps[0][:, j, j] = 1.0
        maps[0][:, j, a], maps[0][:, j, b] = s / wl, -c / wl
        maps[1][:, j, a], maps[1][:, j, b] = c, s
        maps[2][:, j, a], maps[2][:, j, b] = -s * wl, c * wl
    return tuple(m.reshape(len(t) * n, size) for m in maps)


def _spectral_log(b: int, order: int) -> ca.Function:
    """A (b, b) symmetric positive definite -> (log tr(A^k) + log tr(A^-k)) / k
    for k = ``order`` (1, 2, 4, ...), by CasADi's SX Cholesky factor A = R^T R
    and A^-1 = R^-1 R^-T (so tr(A^-1) = ||R^-1||_F^2).

    Written as log tr(A) + log tr(A^-1) + (log tr(B^k) + log tr(C^k)) / k
    with B = A / tr(A) and C = A^-1 / tr(A^-1), whose eigenvalues lie in
    (0, 1]: no power overflows whatever the scale or conditioning of A."""
    a = ca.SX.sym("A", b, b)
    r_inv = ca.solve(ca.chol(a), ca.SX.eye(b))
    trace, trace_inverse = ca.trace(a), ca.sumsqr(r_inv)
    value = ca.log(trace) + ca.log(trace_inverse)
    if order > 1:
        powers = [a / trace, ca.mtimes(r_inv, r_inv.T) / trace_inverse]  # B, C
        k = 2
        while k < order:  # tr(M^2k) = ||M^k||_F^2 for M symmetric
            powers = [ca.mtimes(m, m) for m in powers]
            k *= 2
        value += (ca.log(ca.sumsqr(powers[0])) + ca.log(ca.sumsqr(powers[1]))) / order
    return ca.Function("spectral_log", [a], [value], ["A"], ["f"])


def objective_function(model: CasadiRegressor, p: np.ndarray, n: int, harmonics: int, period: float,
                       samples: int, order: int = ORDER) -> ca.Function:
    """x -> f_k(x) = (log tr(A^k) + log tr(A^-k)) / k, A = W^T W, W the base
    regressor stacked over ``samples`` evenly spaced times of one period and
    k = ``order``; x packed as :func:`fourier_maps` says."""
    t = np.arange(samples) * period / samples
    q_map, dq_map, ddq_map = fourier_maps(n, harmonics, period, t)
    x = ca.MX.sym("x", q_map.shape[1])
    qs, dqs, ddqs = (ca.reshape(ca.mtimes(ca.DM(m), x), n, samples) for m in (q_map, dq_map, ddq_map))
    q, dq, ddq = (ca.SX.sym(name, n) for name in ("q", "dq", "ddq"))
    transposed = ca.Function("yt", [q, dq, ddq], [model.regressor(q, dq, ddq, ca.DM(p)).T])
    wt = transposed.map(samples)(qs, dqs, ddqs)  # [Y_1^T ... Y_N^T] = W^T, (b, N n)
    b = wt.shape[0]
    return ca.Function("excitation_objective", [x], [_spectral_log(b, order)(ca.mtimes(wt, wt.T))], ["x"], ["f"])


def _inner(limits: ExcitationLimits) -> ExcitationLimits:
    span = limits.upper - limits.lower
    return ExcitationLimits(limits.lower + 0.01 * span, limits.upper - 0.01 * span, 0.99 * limits.velocity,
                            0.99 * limits.acceleration)


def _constraints(model: CasadiRegressor, p: np.ndarray, limits: ExcitationLimits, harmonics: int,
                 period: float, samples: int, x: ca.MX, rest_start: bool,
                 floor: float | None) -> tuple[ca.MX, np.ndarray, np.ndarray]:
    """(g(x), lbg, ubg): the bounds and the floor on the :func:`bound_grid`,
    the rest equalities."""
    n = len(limits.lower)
    inner = _inner(limits)
    grid = bound_grid(samples, harmonics)
    t = np.arange(grid) * period / grid
    q_map, dq_map, ddq_map = fourier_maps(n, harmonics, period, t)
    rows = [q_map, dq_map, ddq_map]
    lower = [np.tile(inner.lower, grid), np.tile(-inner.velocity, grid), np.tile(-inner.acceleration, grid)]
    upper = [np.tile(inner.upper, grid), np.tile(inner.velocity, grid), np.tile(inner.acceleration, grid)]
    if rest_start:
        rest = fourier_maps(n, harmonics, period, np.zeros(1))
        rows += [rest[1], rest[2]]
        lower += [np.zeros(2 * n)]
        upper += [np.zeros(2 * n)]
    g = [ca.mtimes(ca.DM(np.vstack(rows)), x)]
    if floor is not None:
        if model.height is None:
            raise ValueError("a floor needs the tool's height z in the task space")
        q = ca.SX.sym("q", n)
        height = ca.Function("z", [q], [model.height(q, ca.DM(p))]).map(grid)
        g.append(height(ca.reshape(ca.mtimes(ca.DM(q_map), x), n, grid)).T)
        lower.append(np.full(grid, floor + FLOOR_MARGIN))
        upper.append(np.full(grid, np.inf))
    return ca.vertcat(*g), np.concatenate(lower), np.concatenate(upper)


def tool_heights(model: CasadiRegressor, p: np.ndarray, tr: FourierTrajectory, samples: int) -> np.ndarray:
    """The tool's z (m) at ``samples`` evenly spaced times of one period."""
    if model.height is None:
        raise ValueError("the robot has no tool height z in its task space")
    q, _, _ = tr.evaluate(np.arange(samples) * tr.period / samples)
    return np.array([float(model.height(row, p)) for row in q])


def feasible(model: CasadiRegressor, p: np.ndarray, tr: FourierTrajectory, limits: ExcitationLimits,
             samples: int, floor: float | None) -> bool:
    """Every bound (and the floor) holds at CHECK times the samples."""
    if np.min(constraint_margins(tr, limits, CHECK * samples)) < 0.0:
        return False
    return floor is None or float(np.min(tool_heights(model, p, tr, CHECK * samples))) >= floor


def _options(iterations: int, time_limit: float, exact: bool) -> dict:
    return {"ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False, "ipopt.max_iter": iterations,
            "ipopt.max_wall_time": time_limit, "ipopt.print_user_options": "no",
            "ipopt.hessian_approximation": "exact" if exact else "limited-memory"}


def above_floor(model: CasadiRegressor, p: np.ndarray, tr: FourierTrajectory, limits: ExcitationLimits,
                samples: int, floor: float, rest_start: bool = False,
                time_limit: float = TIME_LIMIT) -> FourierTrajectory:
    """``tr`` if it keeps the tool above ``floor``, else the nearest series
    (least squares in the coefficients) that does within the limits.

    Raises:
        ValueError: no such series found (the floor is out of reach).
    """
    if feasible(model, p, tr, limits, samples, floor):
        return tr
    n = len(limits.lower)
    x = ca.MX.sym("x", n + 2 * n * tr.harmonics)
    g, lbg, ubg = _constraints(model, p, limits, tr.harmonics, tr.period, samples, x, rest_start, floor)
    start = _pack(tr)
    solver = ca.nlpsol("above_floor", "ipopt", {"x": x, "f": ca.sumsqr(x - ca.DM(start)), "g": g},
                       _options(200, time_limit, True))
    result = solver(x0=start, lbg=lbg, ubg=ubg)
    moved = _unpack(np.asarray(result["x"]).ravel(), n, tr.harmonics, tr.period)
    if rest_start:
        moved = FourierTrajectory(tr.period, moved.q0, *_to_rest(moved.a, moved.b))
    if not feasible(model, p, moved, limits, samples, floor):
        lowest = float(np.min(tool_heights(model, p, moved, CHECK * samples)))
        raise ValueError(f"no trajectory within the limits keeps the tool above the floor z >= {floor:g} m "
                         f"(the nearest found dips to {lowest:.4g} m)")
    return moved


def random_above_floor(model: CasadiRegressor, p: np.ndarray, limits: ExcitationLimits, harmonics: int,
                       period: float, rng: np.random.Generator, samples: int, rest_start: bool,
                       floor: float | None) -> FourierTrajectory:
    """:func:`.excitation.random_feasible`, moved above the floor if one is given."""
    tr = random_feasible(limits, harmonics, period, rng, samples, rest_start)
    return tr if floor is None else above_floor(model, p, tr, limits, samples, floor, rest_start)


def optimise_excitation_ipopt(base: BaseParameters, y_of: Callable[..., np.ndarray], p: np.ndarray,
                              limits: ExcitationLimits, model: CasadiRegressor, *, harmonics: int = 5,
                              period: float = 10.0, samples: int = 100, seed: int = 0, iterations: int = 60,
                              start: FourierTrajectory | None = None, rest_start: bool = False,
                              floor: float | None = None, time_limit: float = TIME_LIMIT,
                              order: int = ORDER) -> Excitation:
    """Fourier coefficients minimising the Schatten-k condition number of the
    stacked base regressor (the module's f_k) within ``limits`` (and above
    ``floor``), by IPOPT.

    Args:
        base, y_of, p: as :func:`.excitation.optimise_excitation` (the true
            cond reported is computed from ``y_of``).
        limits: position, velocity and acceleration bounds per joint.
        model: the CasADi regressor and tool height (:func:`casadi_regressor`).
        harmonics, period: L and T (s) of the series.
        samples: times per period of the stack (the bounds: :func:`bound_grid`).
        seed: of the random feasible start (when ``start`` is not given).
        iterations: IPOPT's iteration bound.
        rest_start: constrain dq(0) = ddq(0) = 0.
        floor: the least tool height z (m), or None.
        time_limit: IPOPT's wall-time bound (s); the result is deterministic
            when the iteration bound is met first.
        order: k of the objective f_k (1, 2, 4, ...).

    Returns:
        The better (by true cond) of IPOPT's point and the start, the point
        kept only when feasible on a grid CHECK times finer than the samples.

    Raises:
        ValueError: no random series fits the limits, or the floor is out of reach.
    """
    n = len(limits.lower)
    rng = np.random.default_rng(seed)
    first = start if start is not None else random_feasible(limits, harmonics, period, rng, samples, rest_start)
    if floor is not None:
        first = above_floor(model, p, first, limits, samples, floor, rest_start, time_limit)
    objective = objective_function(model, p, n, harmonics, period, samples, order)
    x = ca.MX.sym("x", objective.size1_in(0))
    g, lbg, ubg = _constraints(model, p, limits, harmonics, period, samples, x, rest_start, floor)
    solver = ca.nlpsol("excitation", "ipopt", {"x": x, "f": objective(x), "g": g},
                       _options(iterations, time_limit, False))
    result = solver(x0=_pack(first), lbg=lbg, ubg=ubg)
    stats = solver.stats()
    best = _unpack(np.asarray(result["x"]).ravel(), n, harmonics, period)
    if rest_start:  # exactly at rest (IPOPT meets equalities to its tolerance only)
        best = FourierTrajectory(period, best.q0, *_to_rest(best.a, best.b))
    condition = stacked_condition(base, y_of, p, best, samples)
    start_condition = stacked_condition(base, y_of, p, first, samples)
    if not (feasible(model, p, best, limits, samples, floor) and np.isfinite(condition)
            and condition <= start_condition):
        best, condition = first, start_condition
    return Excitation(best, condition, samples, bool(stats.get("success", False)),
                      str(stats.get("return_status", "")))
