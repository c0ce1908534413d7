"""Forward dynamics as one straight-line C kernel: M and bias, then an
unrolled, square-root-free L D L^T solve of (M + Gr^2 Ma) ddq = tau - bias.

The runtime Cholesky of the generic helpers takes a square root and a
division per joint and a division per entry of its factor, in one
dependent chain, plus two divisions per joint in its solve. Unrolled for
the robot, the L D L^T factorisation needs one division per joint (the
reciprocal of each pivot, used for its whole column and the solve) and
no square root, and it skips the entries of M that are structurally zero
(a SCARA's decoupled prismatic joint), with their fill-in worked out
here. The elimination runs from the base to the tip or from the tip to
the base (Featherstone's L^T D L, which keeps the sparsity of a branched
chain), whichever needs fewer operations.

This module only lays out text: it receives the mass_matrix_bias kernel's
printed plan and returns the lines of the function body and their count.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from .plan import KernelPlan
from .printer import OperationCount, declaration_lines, wrap_statement

#: Printed C of an entry that is exactly zero.
_ZERO = ("0", "0.0", "(0.0)", "-0.0", "(-0.0)")

_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")


@dataclass(frozen=True)
class MassSolvePlan:
    """The body of the straight-line forward dynamics.

    Attributes:
        lines: C statements, indented four columns: the bindings and
            temporaries of M and bias that the lower triangle and the bias
            need, the entries as locals, the factorisation, the solve into
            ``out[]`` and ``pivots[]`` (the pivots in elimination order).
        order: ``"base to tip"`` or ``"tip to base"``.
        factor_operations: operations of the factorisation and the solve
            (beyond M and bias).
        operations: all operations of the body.
        fill: entries of L below the diagonal that are not zero.
    """

    lines: tuple[str, ...]
    order: str
    factor_operations: OperationCount
    operations: OperationCount
    fill: int


def lower_pattern(n: int, zero: frozenset[tuple[int, int]], order: Sequence[int]) -> list[list[bool]]:
    """The non-zero structure of L below the diagonal, in elimination
    positions: ``pattern[i][j]`` (i > j) when L's entry can be non-zero,
    given the structurally zero entries ``zero`` of M (joint indices,
    either order)."""
    def nonzero(a: int, b: int) -> bool:
        return (a, b) not in zero and (b, a) not in zero

    pattern = [[False] * n for _ in range(n)]
    for j in range(n):
        for i in range(j + 1, n):
            pattern[i][j] = nonzero(order[i], order[j]) or any(
                pattern[i][k] and pattern[j][k] for k in range(j))
    return pattern


def _sum(lead: str, terms: Sequence[str]) -> str:
    """``lead - t1 - t2 ...`` (``lead`` may be empty: ``-t1 - t2``)."""
    text = lead
    for t in terms:
        text = f"{text} - {t}" if text else f"-{t}"
    return text or "0.0"


def factor_statements(n: int, zero: frozenset[tuple[int, int]], order: Sequence[int], entry, rhs
            ) -> tuple[list[tuple[str, str]], OperationCount, int]:
    """``(local, expression)`` statements of L D L^T and the solve, in
    elimination ``order``; ``entry(a, b)`` is M's entry (joint indices),
    ``rhs(a)`` tau - bias of joint a. The solution is in ``fd_ddq<a>``."""
    pattern = lower_pattern(n, zero, order)
    statements: list[tuple[str, str]] = []
    add = mul = div = 0
    name = [str(a) for a in order]
    for j in range(n):
        a = name[j]
        terms = [f"fd_t{a}_{name[k]}*fd_l{a}_{name[k]}" for k in range(j) if pattern[j][k]]
        statements.append((f"fd_d{a}", _sum(entry(order[j], order[j]), terms)))
        statements.append((f"fd_r{a}", f"1.0/fd_d{a}"))
        add, mul, div = add + len(terms), mul + len(terms), div + 1
        for i in range(j + 1, n):
            if not pattern[i][j]:
                continue
            b = name[i]
            both = [k for k in range(j) if pattern[i][k] and pattern[j][k]]
            direct = "" if (order[i], order[j]) in zero or (order[j], order[i]) in zero \
                else entry(order[i], order[j])
            statements.append((f"fd_t{b}_{a}", _sum(direct, [f"fd_t{b}_{name[k]}*fd_l{a}_{name[k]}" for k in both])))
            statements.append((f"fd_l{b}_{a}", f"fd_t{b}_{a}*fd_r{a}"))
            add, mul = add + len(both), mul + len(both) + 1
    for i in range(n):  # L y = b
        terms = [f"fd_l{name[i]}_{name[k]}*fd_y{name[k]}" for k in range(i) if pattern[i][k]]
        statements.append((f"fd_y{name[i]}", _sum(rhs(order[i]), terms)))
        add, mul = add + len(terms) + 1, mul + len(terms)
    for i in reversed(range(n)):  # D L^T x = y
        terms = [f"fd_l{name[k]}_{name[i]}*fd_ddq{name[k]}" for k in range(i + 1, n) if pattern[k][i]]
        statements.append((f"fd_ddq{name[i]}", _sum(f"fd_y{name[i]}*fd_r{name[i]}", terms)))
        add, mul = add + len(terms), mul + len(terms) + 1
    fill = sum(pattern[i][j] for i in range(n) for j in range(i))
    return statements, OperationCount(add=add, mul=mul, div=div), fill


def _needed(statements: Sequence[tuple[str, str]], wanted: set[str]) -> list[tuple[str, str]]:
    """The statements that ``wanted`` depends on, in their order."""
    keep: list[tuple[str, str]] = []
    for target, expression in reversed(statements):
        if target in wanted:
            keep.append((target, expression))
            wanted |= set(_IDENTIFIER.findall(expression))
    return keep[::-1]


def mass_solve_plan(mass_bias: KernelPlan, n: int) -> MassSolvePlan:
    """The forward-dynamics body from the ``mass_matrix_bias`` plan of an
    ``n``-joint robot (its ``out[i + n*j]``, column ``n`` the bias)."""
    printed = {int(a.target[4:-1]): a.expression for a in mass_bias.outputs}
    zero = frozenset((i, j) for j in range(n) for i in range(j, n) if printed[i + n * j] in _ZERO)

    def entry(a: int, b: int) -> str:
        return f"fd_m{max(a, b)}_{min(a, b)}"

    def rhs(a: int) -> str:
        return f"tau[{a}] - fd_h{a}"

    candidates = []
    for label, order in (("base to tip", list(range(n))), ("tip to base", list(range(n))[::-1])):
        statements, ops, fill = factor_statements(n, zero, order, entry, rhs)
        candidates.append((ops.total, label, order, statements, ops, fill))
    _, label, order, factor, factor_ops, fill = min(candidates, key=lambda c: c[0])
    entries = [(f"fd_m{i}_{j}", printed[i + n * j]) for j in range(n) for i in range(j, n)
               if (i, j) not in zero]
    entries += [(f"fd_h{i}", printed[i + n * n]) for i in range(n)]
    used = {t for _, e in factor for t in _IDENTIFIER.findall(e)}
    inputs = [(a.target, a.expression) for a in (*mass_bias.bindings, *mass_bias.temporaries)]
    head = _needed([*inputs, *entries], used)
    lines = declaration_lines(head + factor)
    for a in range(n):
        lines.append(f"    out[{a}] = fd_ddq{a};")
    for k, a in enumerate(order):
        lines.append(f"    pivots[{k}] = fd_d{a};")
    operations = mass_bias.operations + factor_ops
    return MassSolvePlan(tuple(lines), label, factor_ops, operations, fill)
