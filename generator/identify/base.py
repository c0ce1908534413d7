"""Base (minimal identifiable) parameters of a regressor (issue 13), by
Gautier's numerical method: the regressor stacked over random states,
W = [Y(x_1); ...; Y(x_N)], is factorised by QR in the regressor's own
column order (link 1 first, drives last). A column whose R_kk vanishes
is a combination of the columns before it, W_k = W_I beta_k, and its
parameter is absorbed into theirs:

    pi_base = pi_I + beta pi_D,        tau = Y_I pi_base.

The column order makes the grouping read as in the literature: the mass of
link 2 goes into the first moment and the zz of link 1 (zz1R = zz1 + l1^2 m2
on the planar 2R), the rotor inertia of joint 1 into zz1R. A column that is
zero at every state (a parameter no torque sees) is listed as unidentifiable.

For small models the coefficients beta are also found exactly, as
expressions of the robot's geometric parameters: the regressor evaluated at
states whose sines and cosines are rational (q = 2 atan(t)), with the
parameters kept symbolic, and the linear system solved with exact
arithmetic. That gives readable groupings (``zz1 + l1**2*m2``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..derive.dynamics.regressor import Regressor

#: |R_kk| below this fraction of the column's norm: the column depends on the previous ones
DEPENDENCE = 1e-8
#: symbolic groupings are solved exactly up to this many base parameters (the exact
#: solves of a 6-DOF arm, 50+ of them with polynomial entries, take minutes: numeric there)
SYMBOLIC_LIMIT = 24


@dataclass(frozen=True)
class BaseParameters:
    """The minimal identifiable parameter set of a regressor.

    Attributes:
        names: every standard parameter (the regressor's columns).
        independent: indices of the columns kept (the base parameters).
        dependent: indices of the columns absorbed into them.
        unidentifiable: the dependent columns that are zero (absorbed nowhere).
        beta: (len(independent), len(dependent)): W_D = W_I beta.
        grouping: per base parameter, pi_base as a SymPy expression of the
            standard parameters' symbols (exact coefficients when the model
            is small, else the numeric beta rounded to 12 digits).
        exact: whether the grouping's coefficients are exact.
        condition: condition number of the stacked W_I (column-scaled).
    """

    names: tuple[str, ...]
    independent: tuple[int, ...]
    dependent: tuple[int, ...]
    unidentifiable: tuple[int, ...]
    beta: np.ndarray
    grouping: tuple[sp.Expr, ...]
    exact: bool
    condition: float

    @property
    def count(self) -> int:
        return len(self.independent)

    @property
    def base_names(self) -> tuple[str, ...]:
        """``zz1R``-style names: R marks a parameter that absorbed others."""
        symbols = standard_symbols(self.names)
        return tuple(self.names[i] + ("R" if sp.expand(g - symbols[i]) != 0 else "")
                     for i, g in zip(self.independent, self.grouping))

    def values(self, pi: np.ndarray) -> np.ndarray:
        """pi_base from the standard parameters pi (numbers)."""
        pi = np.asarray(pi, float)
        return pi[list(self.independent)] + self.beta @ pi[list(self.dependent)]

    def columns(self, y: np.ndarray) -> np.ndarray:
        """Y_base from a regressor (n, len(names)) or a stack of them (..., n, len(names))."""
        return np.asarray(y)[..., list(self.independent)]

    @property
    def absorbed_names(self) -> tuple[str, ...]:
        """The standard parameters absorbed into base ones."""
        return tuple(self.names[j] for j in self.dependent if j not in self.unidentifiable)

    @property
    def unidentifiable_names(self) -> tuple[str, ...]:
        """The standard parameters no torque depends on."""
        return tuple(self.names[j] for j in self.unidentifiable)


def standard_symbols(names: Sequence[str]) -> list[sp.Symbol]:
    return [sp.Symbol(name) for name in names]


def random_states(n: int, count: int, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q, dq, ddq), each (count, n): uniform in [-pi, pi], [-2, 2], [-5, 5]."""
    rng = np.random.default_rng(seed)
    return (rng.uniform(-np.pi, np.pi, (count, n)), rng.uniform(-2.0, 2.0, (count, n)),
            rng.uniform(-5.0, 5.0, (count, n)))


def stacked(y_of: Callable[..., np.ndarray], p: np.ndarray, states) -> np.ndarray:
    """W: the regressor at each state, stacked, (count * n, columns)."""
    return np.vstack([y_of(q, dq, ddq, p) for q, dq, ddq in zip(*states)])


def split_columns(w: np.ndarray) -> tuple[list[int], list[int], list[int]]:
    """(independent, dependent, zero) columns of W, greedily in column order."""
    if w.shape[0] < w.shape[1]:
        raise ValueError(f"{w.shape[0]} stacked rows cannot show {w.shape[1]} parameters: stack more states")
    norms = np.linalg.norm(w, axis=0)
    largest = float(norms.max()) if norms.size else 0.0
    r = np.linalg.qr(w, mode="r")
    independent, dependent, zero = [], [], []
    for k in range(w.shape[1]):
        if norms[k] <= 1e-13 * largest:
            dependent.append(k)
            zero.append(k)
        elif abs(r[k, k]) <= DEPENDENCE * norms[k]:
            dependent.append(k)
        else:
            independent.append(k)
    return independent, dependent, zero


@dataclass(frozen=True)
class Symbols:
    """The regressor's arguments: joint positions, rates and accelerations, robot parameters."""

    q: tuple[sp.Symbol, ...]
    dq: tuple[sp.Symbol, ...]
    ddq: tuple[sp.Symbol, ...]
    p: tuple[sp.Symbol, ...]


def base_parameters(reg: Regressor, y_of: Callable[..., np.ndarray], p: np.ndarray, symbols: Symbols, *,
                    samples: int | None = None, seed: int = 0,
                    symbolic: bool | None = None) -> BaseParameters:
    """The base parameters of ``reg`` at the robot parameters ``p``.

    Args:
        reg: the symbolic regressor (for names and the exact grouping).
        y_of: its compiled form, (q, dq, ddq, p) -> (n, columns).
        p: the robot's parameters (the geometry fixes the grouping).
        symbols: the regressor's argument symbols.
        samples: states stacked (default: enough for 4x as many rows as columns).
        seed: of the random states.
        symbolic: exact coefficients (default: when at most SYMBOLIC_LIMIT base parameters).
    """
    n = reg.matrix.shape[0]
    columns = reg.matrix.shape[1]
    count = samples if samples is not None else max(40, 4 * columns // n + 1)
    states = random_states(n, count, seed)
    w = stacked(y_of, p, states)
    independent, dependent, zero = split_columns(w)
    w_i, w_d = w[:, independent], w[:, dependent]
    beta = np.linalg.lstsq(w_i, w_d, rcond=None)[0] if dependent else np.zeros((len(independent), 0))
    beta[np.abs(beta) < 1e-12 * max(1.0, float(np.abs(beta).max(initial=0.0)))] = 0.0
    scale = np.linalg.norm(w_i, axis=0)
    condition = float(np.linalg.cond(w_i / scale))
    names = reg.names
    standard = standard_symbols(names)
    exact = (len(independent) <= SYMBOLIC_LIMIT) if symbolic is None else symbolic
    coefficients = None
    if exact and dependent:
        coefficients = exact_beta(reg, symbols, independent, dependent, beta, seed)
        if coefficients is not None:  # trusted only where it reproduces the numeric beta at p
            at_p = np.array(coefficients.xreplace(dict(zip(symbols.p, map(float, p)))).evalf().tolist(),
                            dtype=float)
            if not np.allclose(at_p, beta, rtol=1e-7, atol=1e-9 * max(1.0, float(np.abs(beta).max()))):
                coefficients = None
        exact = coefficients is not None
    grouping = []
    for row, i in enumerate(independent):
        total = standard[i]
        for col, j in enumerate(dependent):
            c = coefficients[row, col] if coefficients is not None else _rounded(beta[row, col])
            if c != 0:
                total += c * standard[j]
        grouping.append(total)
    return BaseParameters(names, tuple(independent), tuple(dependent), tuple(zero), beta, tuple(grouping),
                          bool(exact), condition)


def _rounded(value: float) -> sp.Expr:
    return sp.Float(float(f"{value:.12g}")) if value != 0.0 else sp.Integer(0)


def exact_beta(reg: Regressor, symbols: Symbols, independent: list[int], dependent: list[int],
               numeric: np.ndarray, seed: int) -> sp.Matrix | None:
    """beta with exact coefficients in the robot's parameters, or None when
    the regressor has a form the rational substitution does not reach.

    Each dependent column is solved on the support the numeric beta gives
    it (a few base columns as a rule), so every exact system is small."""
    y = sp.Matrix(reg.matrix)
    rng = np.random.default_rng(seed + 1)
    rows = []
    widest = max((int(np.count_nonzero(numeric[:, c])) for c in range(numeric.shape[1])), default=0)
    for _ in range(3 * widest // len(symbols.q) + 3):
        values = {}
        for s in symbols.q:
            t = sp.Rational(int(rng.integers(-9, 10)), int(rng.integers(1, 10)))
            values[sp.sin(s)] = 2 * t / (1 + t**2)
            values[sp.cos(s)] = (1 - t**2) / (1 + t**2)
        for s in (*symbols.dq, *symbols.ddq):
            values[s] = sp.Rational(int(rng.integers(-9, 10)) or 1, int(rng.integers(1, 5)))
        state = y.xreplace(values)
        if state.free_symbols & set(symbols.q):
            return None  # e.g. sin(q + c) with a symbolic offset
        rows.extend(state[i, :] for i in range(state.rows))
    a = sp.Matrix.vstack(*rows)
    probe = {s: sp.Rational(int(rng.integers(3, 17)), 7) for s in a.free_symbols}
    probed = np.array(a.xreplace(probe).tolist(), dtype=float)
    solution = sp.zeros(len(independent), len(dependent))
    for col, j in enumerate(dependent):
        support = [k for k in range(len(independent)) if numeric[k, col] != 0.0]
        if not support:
            continue
        columns = [independent[k] for k in support]
        chosen: list[int] = []
        for r in range(probed.shape[0]):
            trial = probed[chosen + [r]][:, columns]
            if np.linalg.matrix_rank(trial, tol=1e-9 * max(1.0, np.abs(trial).max())) == len(chosen) + 1:
                chosen.append(r)
            if len(chosen) == len(columns):
                break
        if len(chosen) < len(columns):
            return None
        x = a[chosen, columns].LUsolve(a[chosen, j])
        for k, value in zip(support, x):
            solution[k, col] = sp.factor(sp.cancel(value))
    return solution
