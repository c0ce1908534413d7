"""Faster SymPy primitives that build exactly the same expressions.

Matrix products and cross products:

``A * B`` on SymPy matrices of expressions (the EXRAW domain) multiplies
every pair of non-zero entries and adds them with ``Add(*terms)``, but it
first asks, for every non-zero entry of A and of B, whether ``0 * entry``
is zero: a query of the assumption system (is the entry finite?) that
walks the whole expression and, on the large trees of a 6- or 7-DOF
recursion, costs far more than the product itself. Robot expressions are
finite, so that query always answers yes; :func:`matmul` builds the same
terms in the same way and skips it, so the products are the same
expressions as SymPy's, only cheaper to make. The derivation tests compare
the derived models entry by entry with SymPy's products.

Memoised pure functions (context managers, for the duration of one call):

* :func:`memoised_node_count`: SymPy's ``_node_count``, the first sort key
  of ``ordered``, with which ``cse(order='canonical')`` sorts the arguments
  of every Add and Mul it rebuilds. SymPy recounts the whole subtree at
  each level, which is quadratic in the depth of the recursive
  Newton-Euler trees.
* :func:`memoised_complex`: ``complex(expr)``, which SymPy's term ordering
  (``as_terms``, used by the printer and by ``sort_key``) calls on every
  term's coefficient, each time through ``evalf``.
* :func:`memoised_diff`: ``Expr.diff``. The unsimplified expressions of a
  6- or 7-DOF model are trees with much repetition; SymPy differentiates
  every repeated subtree again.

Both functions depend only on the structure of the expression, so the
memoised versions return the same values (the same numbers, the same
derivative expressions) and everything computed from them is unchanged.

DAG walks: :func:`atoms` and :func:`xreplace` are ``Basic.atoms`` and
``Basic.xreplace`` visiting each distinct subexpression once, where SymPy
walks the tree (exponential in the depth of a recursive formulation whose
subexpressions are shared).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager

import sympy as sp
import sympy.core.sorting as _sorting


def _nonzero(entry: sp.Expr) -> bool:
    """SymPy's sparsity rule for matrix storage (``entry != 0``)."""
    return entry != 0


def matmul(a: sp.MatrixBase, b: sp.MatrixBase) -> sp.Matrix:
    """``a * b`` for finite symbolic matrices (see the module docstring).

    Raises:
        ValueError: the shapes do not match.
    """
    rows, inner = a.shape
    inner_b, cols = b.shape
    if inner != inner_b:
        raise ValueError(f"cannot multiply {a.shape} by {b.shape}")
    a_rows = [[(k, e) for k, e in enumerate(a.row(i)) if _nonzero(e)] for i in range(rows)]
    b_rows = [[(j, e) for j, e in enumerate(b.row(k)) if _nonzero(e)] for k in range(inner)]
    out = []
    for i in range(rows):
        terms: list[list[sp.Expr]] = [[] for _ in range(cols)]
        for k, a_ik in a_rows[i]:
            for j, b_kj in b_rows[k]:
                terms[j].append(a_ik * b_kj)
        out.extend(sp.Add(*t) if t else sp.S.Zero for t in terms)
    return sp.Matrix(rows, cols, out)


def cross(a: sp.MatrixBase, b: sp.MatrixBase) -> sp.Matrix:
    """``a.cross(b)`` of two 3-vectors (same entries as SymPy's, which are
    ``a1 b2 - a2 b1`` etc.), with products by a zero entry taken as zero
    instead of multiplied out (0 * x queries whether x is finite)."""

    def product(x: sp.Expr, y: sp.Expr) -> sp.Expr:
        return x * y if _nonzero(x) and _nonzero(y) else sp.S.Zero

    a0, a1, a2 = a
    b0, b1, b2 = b
    entries = (product(a1, b2) - product(a2, b1),
               product(a2, b0) - product(a0, b2),
               product(a0, b1) - product(a1, b0))
    return sp.Matrix(a.rows, a.cols, entries)


def is_zero_vector(v: sp.MatrixBase) -> bool:
    """Every entry is the number zero (structurally, no assumption query)."""
    return all(not _nonzero(e) for e in v)


@contextmanager
def memoised_node_count() -> Iterator[None]:
    """Memoise ``sympy.core.sorting._node_count`` inside the block."""
    original = _sorting._node_count
    memo: dict[sp.Basic, float] = {}

    def node_count(e: sp.Basic) -> float:
        try:
            return memo[e]
        except KeyError:
            pass
        except TypeError:  # unhashable: count without the memo
            return 0.5 if e.is_Float else 1 + sum(map(node_count, e.args))
        value = 0.5 if e.is_Float else 1 + sum(map(node_count, e.args))
        memo[e] = value
        return value

    _sorting._node_count = node_count
    try:
        yield
    finally:
        _sorting._node_count = original


@contextmanager
def memoised_complex() -> Iterator[None]:
    """Memoise ``complex(expr)`` (``Expr.__complex__``: evalf, then the real
    and imaginary parts) inside the block. The printer orders the terms of
    every sum by SymPy's ``as_terms``, which converts each term's numeric
    coefficient so, and there are few distinct coefficients. Keyed by the
    expression: equal numbers (``Float(0.5) == Rational(1, 2)``) are equal
    values, so the same complex."""
    original = sp.Expr.__complex__
    memo: dict[sp.Expr, complex] = {}

    def to_complex(self: sp.Expr) -> complex:
        try:
            return memo[self]
        except KeyError:
            value = memo[self] = original(self)
            return value

    sp.Expr.__complex__ = to_complex  # type: ignore[method-assign]
    try:
        yield
    finally:
        sp.Expr.__complex__ = original  # type: ignore[method-assign]


@contextmanager
def memoised_diff() -> Iterator[None]:
    """Memoise ``Expr.diff`` (keyed by expression, variables and options)
    inside the block."""
    original = sp.Expr.diff
    memo: dict[tuple, sp.Expr] = {}

    def diff(self: sp.Expr, *symbols: object, **assumptions: object) -> sp.Expr:
        try:
            key = (self, symbols, tuple(sorted(assumptions.items())))
            return memo[key]
        except KeyError:
            pass
        except TypeError:  # unhashable argument: no memo
            return original(self, *symbols, **assumptions)
        value = original(self, *symbols, **assumptions)
        memo[key] = value
        return value

    sp.Expr.diff = diff
    try:
        yield
    finally:
        sp.Expr.diff = original


def atoms(exprs: Sequence[sp.Basic], *types: type) -> set[sp.Basic]:
    """``set().union(*(e.atoms(*types) for e in exprs))``, walking each
    distinct subexpression once (``atoms`` walks the tree, every repeated
    subtree again)."""
    found: set[sp.Basic] = set()
    seen: set[sp.Basic] = set()
    stack = [sp.sympify(e) for e in exprs]
    while stack:
        node = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        if isinstance(node, types):
            found.add(node)
        stack.extend(node.args)
    return found


def xreplace(expr: sp.Basic, rule: Mapping[sp.Basic, sp.Basic],
             memo: dict[sp.Basic, tuple[sp.Basic, bool]] | None = None) -> sp.Basic:
    """``expr.xreplace(rule)`` rebuilding each distinct subexpression once
    (pass one ``memo`` dict to share the work between expressions)."""
    memo = {} if memo is None else memo

    def walk(node: sp.Basic) -> tuple[sp.Basic, bool]:
        if node in rule:
            return rule[node], True
        if node in memo:
            return memo[node]
        args, changed = [], False
        for a in node.args:
            if hasattr(a, "_xreplace"):
                value, c = walk(a)
                args.append(value)
                changed |= c
            else:
                args.append(a)
        result = (node.func(*args), True) if changed else (node, False)
        memo[node] = result
        return result

    if not rule:
        return expr
    return walk(sp.sympify(expr))[0]
