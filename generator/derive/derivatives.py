"""Forward-mode differentiation of expression DAGs.

The unsimplified Newton-Euler torques of a 6- or 7-DOF arm are expression
DAGs: every subexpression is shared by many others (the recursion reuses
each link's velocities and forces). ``sympy.diff`` walks them as trees and
rebuilds every repeated subtree again. :func:`jacobian_of` differentiates
each distinct subexpression once per variable (memoised by structural
equality), which is forward-mode automatic differentiation of the
straight-line program that CSE would make of the DAG:
``d(a + b) = da + db``, ``d(a b c) = da b c + a db c + a b dc``,
``d(b^e) = e b^(e - 1) db`` (numeric ``e``), ``d f(a) = f'(a) da``.
The derivatives share the original subexpressions, so the CSE of the
emitter finds the same temporaries in the value and in its derivatives.

``sign`` (the Coulomb friction law of the model) has derivative 0: the
derivative away from zero velocity; at exactly zero the law is not
differentiable and the kernels return 0 there too.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import sympy as sp

_ZERO = sp.S.Zero


def _derivative(expr: sp.Expr, seeds: Mapping[sp.Basic, sp.Expr], memo: dict[sp.Basic, sp.Expr]) -> sp.Expr:
    """The derivative of ``expr`` along ``seeds`` (the derivative of each
    variable; any other atom's is 0), each distinct node once (iterative
    post-order): d/dq_k with seeds {q_k: 1}, d/dt along dq with {q_k: dq_k}."""
    stack: list[tuple[sp.Basic, bool]] = [(expr, False)]
    while stack:
        node, ready = stack.pop()
        if node in memo:
            continue
        if node.is_Atom:
            memo[node] = seeds.get(node, _ZERO)
            continue
        if not ready:
            stack.append((node, True))
            stack.extend((a, False) for a in node.args if a not in memo)
            continue
        memo[node] = _node_derivative(node, [memo[a] for a in node.args])
    return memo[expr]


def _node_derivative(node: sp.Basic, d_args: list[sp.Expr]) -> sp.Expr:
    """The derivative of ``node`` from the derivatives of its arguments."""
    args = node.args
    if all(d == 0 for d in d_args):
        return _ZERO
    if isinstance(node, sp.Add):
        return sp.Add(*[d for d in d_args if d != 0])
    if isinstance(node, sp.Mul):
        terms = []
        for i, d in enumerate(d_args):
            if d != 0:
                terms.append(sp.Mul(*args[:i], d, *args[i + 1:]))
        return sp.Add(*terms)
    if isinstance(node, sp.Pow):
        base, exponent = args
        if d_args[1] != 0:
            raise ValueError(f"cannot differentiate {node}: the exponent depends on the variable")
        return exponent * base ** (exponent - 1) * d_args[0]
    if isinstance(node, sp.sign):
        return _ZERO  # the derivative away from 0 (see the module docstring)
    if isinstance(node, sp.Function):
        return sp.Add(*[node.fdiff(i + 1) * d for i, d in enumerate(d_args) if d != 0])
    raise ValueError(f"cannot differentiate a {type(node).__name__} node")


def jacobian_of(entries: Sequence[sp.Expr], variables: Sequence[sp.Symbol]) -> list[list[sp.Expr]]:
    """``[[d entries[i] / d variables[k] for k] for i]``, forward mode over the DAG.

    Raises:
        ValueError: a node it does not know how to differentiate (a variable
            exponent, a Piecewise, ...).
    """
    exprs = [sp.sympify(e) for e in entries]
    columns = []
    for variable in variables:
        memo: dict[sp.Basic, sp.Expr] = {}
        columns.append([_derivative(e, {variable: sp.S.One}, memo) for e in exprs])
    return [[columns[k][i] for k in range(len(variables))] for i in range(len(exprs))]


def time_derivative_of(entries: Sequence[sp.Expr], q: Sequence[sp.Symbol], dq: Sequence[sp.Symbol]
                       ) -> list[sp.Expr]:
    """``[sum_k d entries[i] / d q[k] * dq[k] for i]``: the time derivative along
    ``dq``, in one forward-mode pass over the DAG (the tangent of every node
    once, not one derivative per joint).

    Raises:
        ValueError: as :func:`jacobian_of`.
    """
    seeds: dict[sp.Basic, sp.Expr] = dict(zip(q, dq, strict=True))
    memo: dict[sp.Basic, sp.Expr] = {}
    return [_derivative(sp.sympify(e), seeds, memo) for e in entries]


def jacobian_derivatives_matrix(jacobian: sp.MatrixBase, q: Sequence[sp.Symbol]) -> sp.Matrix:
    """d J / d q_k of a (rows, n) Jacobian as one (rows, n n) matrix: block k
    (columns k n .. k n + n - 1) is d J / d q_k, so entry (i, j + n k) is
    d J_ij / d q_k."""
    rows, n = jacobian.shape
    flat = [jacobian[i, j] for j in range(n) for i in range(rows)]
    d = jacobian_of(flat, q)
    return sp.Matrix(rows, n * len(q), lambda i, c: d[i + rows * (c % n)][c // n])


def inverse_dynamics_derivatives_matrix(tau: sp.MatrixBase, q: Sequence[sp.Symbol],
                                        dq: Sequence[sp.Symbol]) -> sp.Matrix:
    """[d tau / d q, d tau / d dq] of an (n, 1) torque vector, (n, 2 n)."""
    d = jacobian_of(list(tau), [*q, *dq])
    return sp.Matrix(d)
