"""Exact, affordable simplification of trigonometric polynomials.

Robot kinematics and dynamics are polynomials in the parameters and joint
rates whose coefficients are trigonometric polynomials in the joint angles.
Two tools exploit that structure:

* :func:`trig_tidy` splits an expression into (monomial in parameters and
  rates) x (trigonometric coefficient) and rewrites each small coefficient
  on its own (memoised) in Fourier form, products of sines and cosines
  turned into sines and cosines of sums of angles, instead of handing one
  large expression to ``trigsimp`` (10 to 50 times slower here).
* :func:`is_trig_zero` decides exactly whether an expression vanishes
  identically: after ``expand_trig`` it is a polynomial in s_i = sin q_i and
  c_i = cos q_i, which is zero on the torus iff its remainder modulo the
  ideal (s_i^2 + c_i^2 - 1) is zero. Those generators have pairwise coprime
  leading terms s_i^2, so they already form a Groebner basis and the
  remainder is canonical.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import lru_cache

import sympy as sp
from sympy.simplify.fu import TR8


@lru_cache(maxsize=65536)
def _fourier(expr: sp.Expr) -> sp.Expr:
    """Products of sines and cosines turned into sums (Fourier form), e.g.
    cos(q2)^2 -> cos(2 q2)/2 + 1/2: the style of the thesis' formulas."""
    return sp.expand(TR8(sp.expand(expr)))


def _by_monomial(
    expr: sp.Expr, generators: Sequence[sp.Symbol], simplify: Callable[[sp.Expr], sp.Expr]
) -> sp.Expr:
    """Group ``expr`` by monomials of ``generators`` and apply ``simplify``
    to each (small, trigonometric) coefficient on its own."""
    expanded = sp.expand(expr)
    if expanded == 0 or not expanded.has(sp.sin, sp.cos):
        return expanded
    gens = [g for g in generators if expanded.has(g)]
    if not gens:
        return simplify(expanded)
    try:
        poly = sp.Poly(expanded, *gens)
    except sp.PolynomialError:
        return simplify(expanded)
    groups: dict[sp.Expr, list[sp.Expr]] = {}
    for monom, coeff in poly.terms():
        term = sp.Mul(*[g**k for g, k in zip(gens, monom)])
        groups.setdefault(term, []).append(coeff)
    return sp.Add(*[term * simplify(sp.Add(*coeffs)) for term, coeffs in groups.items()])


def trig_tidy(expr: sp.Expr, generators: Sequence[sp.Symbol]) -> sp.Expr:
    """Readable form: group by monomials of ``generators`` (parameters and
    joint rates), Fourier form of each trigonometric coefficient.

    Args:
        expr: the expression.
        generators: symbols the expression is polynomial in.
    """
    return _by_monomial(expr, generators, _fourier)


@lru_cache(maxsize=65536)
def _trigsimp(expr: sp.Expr) -> sp.Expr:
    return sp.trigsimp(expr)


def grouped_trigsimp(expr: sp.Expr, generators: Sequence[sp.Symbol]) -> sp.Expr:
    """``trigsimp`` applied to each trigonometric coefficient of the monomials
    of ``generators`` separately (memoised): the compact sum-of-angles form
    of kinematic expressions at a fraction of trigsimp's cost on the whole."""
    return _by_monomial(expr, generators, _trigsimp)


def trig_polynomial(expr: sp.Expr, angles: Sequence[sp.Symbol]) -> tuple[sp.Expr, list[sp.Symbol], list[sp.Expr]]:
    """Rewrite ``expr`` as a polynomial in s_i, c_i (sin and cos of ``angles``).

    Returns:
        (polynomial expression, [s_1, c_1, s_2, c_2, ...], [s_i^2 + c_i^2 - 1]).
    """
    sines = [sp.Symbol(f"_s{i}", real=True) for i in range(len(angles))]
    cosines = [sp.Symbol(f"_c{i}", real=True) for i in range(len(angles))]
    mapping = {}
    for angle, s, c in zip(angles, sines, cosines):
        mapping[sp.sin(angle)] = s
        mapping[sp.cos(angle)] = c
    expanded = sp.expand(sp.expand_trig(sp.expand(expr)))
    poly_expr = expanded.xreplace(mapping)
    gens = [v for pair in zip(sines, cosines) for v in pair]
    relations = [s**2 + c**2 - 1 for s, c in zip(sines, cosines)]
    return poly_expr, gens, relations


def is_trig_zero(expr: sp.Expr, angles: Sequence[sp.Symbol]) -> bool:
    """Exactly whether ``expr`` vanishes for all values of ``angles`` (and of
    every other symbol), for expressions polynomial in sin/cos of the angles.

    Raises:
        ValueError: the expression contains a function of the angles other
            than sin and cos (the test would not be decisive).
    """
    if expr == 0:
        return True
    poly_expr, gens, relations = trig_polynomial(expr, angles)
    leftover = [a for a in angles if poly_expr.has(a)]
    if leftover:
        raise ValueError(f"not a trigonometric polynomial in {leftover}")
    if poly_expr == 0:
        return True
    others = sorted(poly_expr.free_symbols - set(gens), key=str)
    _, remainder = sp.reduced(poly_expr, relations, *gens, *others, order="lex")
    return sp.expand(remainder) == 0
