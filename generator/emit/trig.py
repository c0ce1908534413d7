"""Trigonometric reduction of kernels before CSE.

A call of ``sin``/``cos`` costs some 50-100 instructions, an arithmetic
operation one or two. The derived expressions contain sines and cosines of
joint angles and of their integer combinations (``cos(q2 + q3)``,
``cos(2 q1)`` from the Fourier tidying of small arms). Each pair
(sin, cos) of one angle is computed once, by one ``robogen_sincos`` call
of the shared header (gcc and clang do not merge libm's two calls; see
:func:`.printer.declaration_lines`), and the pair of every combination is
built from smaller ones by the addition formulas

    sin(a + b) = sin a cos b + cos a sin b,  cos(a + b) = cos a cos b - sin a sin b,

six operations instead of a call. An angle with a numeric offset
(``q + pi/2``) is one more addition with constant sin/cos. Arguments that
are not integer combinations of joint angles plus a number stay calls.
The identities are exact; rounding differs from the direct calls by a few
ulps (the code-generation tests compare at 1e-12).

The C names of the pairs follow the thesis, with joints numbered from 1:
``s1, c1`` are sin q1, cos q1; ``s23`` is sin(q2 + q3); a repeated joint is
a multiple (``s22`` = sin 2 q2), ``m`` marks a negative one (``s1m2`` =
sin(q1 - q2)). With ten joints or more the joints are separated by ``_``
(``s1_10``); an angle plus a number gets ``_o<k>`` (``s1_o1`` = sin(q1 + a)).
The SymPy symbols stay ``s0, c0, ...`` (in order of definition), so the
names change the printed text only, not the order of operations.
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

from ..derive.fastsym import atoms, xreplace

Key = tuple[tuple[int, ...], sp.Expr]  # integer coefficients per angle, numeric offset


class _Pairs:
    """Memo of the (sin, cos) symbols of every angle built so far."""

    def __init__(self, angles: Sequence[sp.Symbol]) -> None:
        self.angles = tuple(angles)
        self.prelude: list[tuple[sp.Symbol, sp.Expr]] = []
        self.names: dict[sp.Symbol, str] = {}
        self._memo: dict[Key, tuple[sp.Expr, sp.Expr]] = {}
        self._offsets: dict[tuple[int, ...], int] = {}

    def _angle_name(self, key: Key) -> str:
        """The angle part of the C names of ``key``'s pair (see the module doc)."""
        coefficients, offset = key
        tokens = [str(i + 1) for i, k in enumerate(coefficients) for _ in range(max(k, 0))]
        tokens += [f"m{i + 1}" for i, k in enumerate(coefficients) for _ in range(max(-k, 0))]
        name = ("_" if len(self.angles) >= 10 else "").join(tokens)
        if offset != 0:
            self._offsets[coefficients] = self._offsets.get(coefficients, 0) + 1
            name += f"_o{self._offsets[coefficients]}"
        return name

    def _define(self, key: Key, sin_expr: sp.Expr, cos_expr: sp.Expr) -> tuple[sp.Symbol, sp.Symbol]:
        k = len(self.prelude) // 2
        s, c = sp.Symbol(f"s{k}"), sp.Symbol(f"c{k}")
        self.prelude += [(s, sin_expr), (c, cos_expr)]
        angle = self._angle_name(key)
        self.names[s], self.names[c] = f"s{angle}", f"c{angle}"
        return s, c

    def key(self, argument: sp.Expr) -> Key | None:
        """(coefficients, offset) of an integer combination of angles plus a number."""
        coefficients = [0] * len(self.angles)
        offset = sp.S.Zero
        index = {a: i for i, a in enumerate(self.angles)}
        for term, coefficient in sp.expand(argument).as_coefficients_dict().items():
            if term == 1:
                if not coefficient.is_number:
                    return None
                offset += coefficient
            elif term in index and coefficient.is_Integer:
                coefficients[index[term]] += int(coefficient)
            elif term.is_number:
                offset += term * coefficient
            else:
                return None
        if not any(coefficients):
            return None  # a constant: leave it to the printer / folding
        return tuple(coefficients), offset

    def pair(self, key: Key) -> tuple[sp.Expr, sp.Expr]:
        """(sin, cos) of the angle ``key``, built from smaller angles."""
        if key in self._memo:
            return self._memo[key]
        coefficients, offset = key
        if offset != 0:
            s, c = self.pair((coefficients, sp.S.Zero))
            so, co = sp.sin(offset), sp.cos(offset)
            result = self._define(key, s * co + c * so, c * co - s * so)
        else:
            first = next(i for i, k in enumerate(coefficients) if k != 0)
            if coefficients[first] < 0:
                s, c = self.pair((tuple(-k for k in coefficients), sp.S.Zero))
                result = (-s, c)
            elif sum(abs(k) for k in coefficients) == 1:
                angle = self.angles[first]
                result = self._define(key, sp.sin(angle), sp.cos(angle))
            else:
                unit = tuple(1 if i == first else 0 for i in range(len(coefficients)))
                rest = tuple(k - u for k, u in zip(coefficients, unit))
                sa, ca = self.pair((unit, sp.S.Zero))
                sb, cb = self.pair((rest, sp.S.Zero))
                result = self._define(key, sa * cb + ca * sb, ca * cb - sa * sb)
        self._memo[key] = result
        return result


def reduce_trig(entries: Sequence[sp.Expr], angles: Sequence[sp.Symbol]
                ) -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr], dict[sp.Symbol, str]]:
    """Replace sines and cosines of angle combinations by prelude symbols.

    Returns:
        The prelude (symbol, expression) assignments, in dependency order,
        the rewritten entries, and the C name of every prelude symbol.
    """
    if not angles:
        return [], list(entries), {}
    pairs = _Pairs(angles)
    calls = atoms(entries, sp.sin, sp.cos)
    keyed = [(call, pairs.key(call.args[0])) for call in calls]
    keyed = [(call, key) for call, key in keyed if key is not None]
    # build in a canonical order, so that the output never depends on set order
    keyed.sort(key=lambda item: (sum(abs(k) for k in item[1][0]), item[1][0], sp.default_sort_key(item[1][1]),
                                 isinstance(item[0], sp.cos)))
    mapping = {}
    for call, key in keyed:
        s, c = pairs.pair(key)
        mapping[call] = s if isinstance(call, sp.sin) else c
    memo: dict = {}
    if len(set(pairs.names.values())) != len(pairs.names):
        raise AssertionError("two trigonometric temporaries got the same name")
    return pairs.prelude, [xreplace(e, mapping, memo) for e in entries], pairs.names
