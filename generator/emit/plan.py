"""Emission planning: checked model -> printed kernels (strings and records).

A :class:`KernelPlan` is everything a template needs to lay out one C
function: its name, documented inputs, the CSE temporaries and the output
assignments as (target, C expression) strings, and the operation count.
Temporaries are numbered per kernel (``x0, x1, ...``) so that adding a
kernel never renumbers another; ``cse(order='canonical')`` keeps the output
independent of hash seeds. SymPy's extra CSE "optimizations" are off: on
these recursive trees they cost 50x the time and give more operations.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import sympy as sp

from .printer import KernelPrinter, OperationCount, count_operations

#: C array name and SymPy symbols of each kernel input.
InputGroups = Mapping[str, Sequence[sp.Symbol]]


@dataclass(frozen=True)
class Assignment:
    """``target = expression;`` as printed C."""

    target: str
    expression: str


@dataclass(frozen=True)
class KernelPlan:
    """One generated C function computing a matrix."""

    name: str
    inputs: tuple[str, ...]
    unused_inputs: tuple[str, ...]
    rows: int
    cols: int
    temporaries: tuple[Assignment, ...]
    outputs: tuple[Assignment, ...]
    operations: OperationCount
    doc: str
    unit: str


def _flatten_column_major(matrix: sp.MatrixBase) -> list[sp.Expr]:
    rows, cols = matrix.shape
    return [matrix[i, j] for j in range(cols) for i in range(rows)]


def slot_map(groups: InputGroups) -> dict[sp.Symbol, str]:
    """Symbol -> ``array[index]`` for every input group."""
    slots: dict[sp.Symbol, str] = {}
    for array, symbols in groups.items():
        for index, symbol in enumerate(symbols):
            slots[symbol] = f"{array}[{index}]"
    return slots


def plan_kernel(
    name: str,
    matrix: sp.MatrixBase,
    groups: InputGroups,
    *,
    prefix: str,
    doc: str,
    unit: str,
    output: str = "out",
    substitutions: Mapping[sp.Symbol, sp.Expr] | None = None,
) -> KernelPlan:
    """CSE and print one matrix-valued kernel.

    Args:
        name: kernel name (without the robot prefix).
        matrix: the SymPy matrix; stored column-major into ``output``.
        groups: ordered input arrays and their symbols (e.g. q, dq, p).
        prefix: robot name (prefix of helper functions).
        doc, unit: documentation of the output.
        output: name of the output array.
        substitutions: symbol -> value applied first (e.g. parameters
            folded in as constants for the specialised form).
    """
    entries = _flatten_column_major(sp.Matrix(matrix))
    if substitutions:
        entries = [sp.sympify(e).xreplace(dict(substitutions)) for e in entries]
    replacements, reduced = sp.cse(
        entries, symbols=sp.numbered_symbols("x"), order="canonical", optimizations=None
    )
    slots = slot_map(groups)
    for tmp, _ in replacements:
        slots[tmp] = str(tmp)
    printer = KernelPrinter(slots, prefix)
    temporaries = tuple(Assignment(str(tmp), printer.doprint(rhs)) for tmp, rhs in replacements)
    outputs = tuple(Assignment(f"{output}[{k}]", printer.doprint(e)) for k, e in enumerate(reduced))
    ops = OperationCount()
    for _, rhs in replacements:
        ops = ops + count_operations(rhs)
    for e in reduced:
        ops = ops + count_operations(e)
    used: set[sp.Symbol] = set()
    for _, rhs in replacements:
        used |= rhs.free_symbols
    for e in reduced:
        used |= sp.sympify(e).free_symbols
    unused = tuple(array for array, symbols in groups.items() if not (set(symbols) & used))
    rows, cols = sp.Matrix(matrix).shape
    return KernelPlan(name=name, inputs=tuple(groups), unused_inputs=unused, rows=rows, cols=cols,
                      temporaries=temporaries, outputs=outputs, operations=ops, doc=doc, unit=unit)
