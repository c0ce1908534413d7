"""The unrolled L D L^T of forward dynamics (generator.emit.ldlt), run as
Python on random sparse SPD matrices: the solution equals SciPy's, the
structurally zero entries of M are never read, and the fill-in is exactly
where Gaussian elimination puts non-zeros."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import scipy.linalg

from generator.emit.ldlt import factor_statements, lower_pattern


def _random_problem(rng: np.random.Generator, n: int, density: float):
    """An SPD matrix with random structural zeros (a sparse lower factor
    times its transpose keeps them only where no fill reaches; so zero
    entries of M are chosen first and M built to honour them)."""
    zero = frozenset((i, j) for i in range(n) for j in range(i) if rng.random() > density)
    while True:
        a = rng.normal(size=(n, n))
        m = a @ a.T + n * np.eye(n)
        for i, j in zero:
            m[i, j] = m[j, i] = 0.0
        if np.all(np.linalg.eigvalsh(m) > 1e-3):
            return m, zero


def _run(n, zero, order, m, b):
    statements, ops, fill = factor_statements(
        n, zero, order, lambda a, c: f"M[{max(a, c)}][{min(a, c)}]", lambda a: f"B[{a}]")
    env = {"M": _Guard(m, zero), "B": b}
    for target, expression in statements:  # the guard raises if a zero entry is read
        env[target] = eval(expression, {"__builtins__": {}}, env)  # noqa: S307
    return np.array([env[f"fd_ddq{a}"] for a in range(n)]), ops, fill, env


class _Guard:
    """M's lower triangle; reading a structurally zero entry fails."""

    def __init__(self, m, zero):
        self.m, self.zero = m, zero

    def __getitem__(self, i):
        return _Row(self, i)


class _Row:
    def __init__(self, guard, i):
        self.guard, self.i = guard, i

    def __getitem__(self, j):
        assert (self.i, j) not in self.guard.zero, f"read the zero entry ({self.i}, {j})"
        return float(self.guard.m[self.i, j])


@pytest.mark.parametrize("n", [1, 2, 3, 6, 7, 10])
@pytest.mark.parametrize("density", [0.3, 0.7, 1.0])
def test_solution_equals_scipy(n, density):
    rng = np.random.default_rng(1000 * n + int(10 * density))
    for _ in range(20):
        m, zero = _random_problem(rng, n, density)
        b = rng.normal(size=n)
        expected = scipy.linalg.solve(m, b, assume_a="pos")
        for order in (list(range(n)), list(range(n))[::-1]):
            x, _, _, env = _run(n, zero, order, m, b)
            assert np.allclose(x, expected, rtol=1e-12, atol=1e-12 * np.abs(expected).max())
            # D is the pivots of Gaussian elimination in that order (LDL^T of the permuted M)
            perm = m[np.ix_(order, order)]
            lu, d, _ = scipy.linalg.ldl(perm, lower=True)
            pivots = [env[f"fd_d{a}"] for a in order]
            assert np.allclose(pivots, np.diag(d), rtol=1e-12)


@pytest.mark.parametrize("n", [4, 6, 8])
def test_fill_is_where_elimination_puts_non_zeros(n):
    rng = np.random.default_rng(n)
    for _ in range(30):
        m, zero = _random_problem(rng, n, 0.4)
        for order in (list(range(n)), list(range(n))[::-1]):
            pattern = lower_pattern(n, zero, order)
            perm = m[np.ix_(order, order)]
            chol = np.linalg.cholesky(perm)  # generic values: a structural zero of L is a numeric zero
            for i, j in itertools.combinations(range(n), 2):
                i, j = max(i, j), min(i, j)
                assert pattern[i][j] == (abs(chol[i, j]) > 1e-14 * abs(chol).max()), (order, i, j)


def test_dense_counts():
    """Dense n x n: n divisions, n(n-1)/2 entries of L, and the textbook
    count of multiply-adds of the factorisation and the two triangular solves."""
    for n in (3, 6, 7):
        _, ops, fill = factor_statements(n, frozenset(), list(range(n)), lambda a, c: "m", lambda a: "b")
        assert ops.div == n and fill == n * (n - 1) // 2
        factor_mul = sum(j + (n - 1 - j) * (j + 1) for j in range(n))  # d_j, then t_ij and l_ij
        solve_mul = n * (n - 1) + n
        assert ops.mul == factor_mul + solve_mul, (n, ops)
        assert math.isfinite(ops.total)
