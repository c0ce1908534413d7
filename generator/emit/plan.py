"""Emission planning: checked model -> printed kernels (strings and records).

A :class:`KernelPlan` is everything a template needs to lay out one C
function: its name, documented inputs, the parameter bindings, the CSE
temporaries and the output assignments as (target, C expression) strings,
the same as wrapped lines of C, and the operation count.
Temporaries are numbered per kernel (``x0, x1, ...``) so that adding a
kernel never renumbers another; ``cse(order='canonical')`` keeps the output
independent of hash seeds. SymPy's extra CSE "optimizations" are off: on
these recursive trees they cost 50x the time and give more operations.

For the reader of the C: sines and cosines are named after their joints
(``s1 = sin(q[0])``, see :mod:`.trig`); each parameter a kernel uses is
bound at its top to a local of its own name (``const double l2 =
p[ROBOT_P_L2];``), and the description rejects parameter names that could
be taken for another local (``generator.describe.names``); statements are
wrapped at 100 columns. Names and line breaks change the text only: the
SymPy expressions, their order of evaluation and the counts are the same.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import sympy as sp

from ..derive.fastsym import memoised_complex, memoised_node_count
from .printer import KernelPrinter, OperationCount, c_double, count_operations, declaration_lines, wrap_statement
from .trig import reduce_trig

#: C array name and SymPy symbols of each kernel input.
InputGroups = Mapping[str, Sequence[sp.Symbol]]

#: Per input array bound by name: (local name, index expression) of each slot.
Bindings = Mapping[str, Sequence[tuple[str, str]]]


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
    bindings: tuple[Assignment, ...]
    temporaries: tuple[Assignment, ...]
    outputs: tuple[Assignment, ...]
    operations: OperationCount
    doc: str
    unit: str

    @property
    def body(self) -> tuple[str, ...]:
        """The statements of the function body as lines of C (indented
        four columns, wrapped at :data:`~.printer.LINE_WIDTH`)."""
        lines = declaration_lines([(a.target, a.expression) for a in (*self.bindings, *self.temporaries)])
        for a in self.outputs:
            lines += wrap_statement(f"    {a.target} = ", a.expression)
        return tuple(lines)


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


def _literal(value: float) -> str:
    """A C double literal (parenthesised when negative, so that ``-p`` and
    ``a - p`` stay well-formed after substitution)."""
    text = c_double(value)
    return f"({text})" if text.startswith("-") else text


#: :class:`_Folder`'s memo of an expression that folds to itself.
_UNCHANGED = object()


class _Folder:
    """Constant folding of CSE output for the specialised form.

    Symbols with known values (parameters, and temporaries that depend on
    them only) are evaluated at generation time (30 digits, rounded once to
    double). Inside a sum or product, the constant operands are combined
    into one placeholder symbol printed as a literal, so ``m3*l3*x5`` costs
    one multiplication, not two, and SymPy never sees a bare number times a
    sum (which it would distribute, adding operations).
    """

    def __init__(self, constants: Mapping[sp.Symbol, float]) -> None:
        self.values: dict[sp.Symbol, sp.Float] = {s: sp.Float(v, 30) for s, v in constants.items()}
        self.literals: dict[sp.Symbol, float] = {}
        self._by_value: dict[float, sp.Symbol] = {}
        # Memos by expression. A symbol becomes known (a constant temporary, a
        # placeholder) before any expression that contains it is seen, so an
        # entry never goes stale.
        self._constness: dict[sp.Basic, bool] = {}
        self._folded: dict[sp.Basic, object] = {}  # the folded expression, or _UNCHANGED

    def _constant(self, expr: sp.Basic) -> bool:
        """Whether every free symbol of ``expr`` has a known value (a number
        is constant); the free symbols of a node are those of its arguments."""
        if expr.is_Atom:
            return expr.free_symbols <= self.values.keys()
        known = self._constness.get(expr)
        if known is None:
            known = self._constness[expr] = all(self._constant(a) for a in expr.args)
        return known

    def _evaluate(self, expr: sp.Expr, what: str) -> sp.Float:
        value = sp.sympify(expr).xreplace(self.values).evalf(30)
        if not (value.is_real and value.is_finite):
            raise ValueError(f"folding the parameters gives a non-finite value in {what}")
        return sp.Float(value, 30)

    def placeholder(self, value: int | sp.Float) -> sp.Expr:
        """A symbol standing for ``value`` (0 and +-1 stay numbers: they cost
        no multiplication, while any other number SymPy would distribute
        over a sum)."""
        number = float(value)
        if number in (0.0, 1.0, -1.0):
            return sp.Integer(int(number))
        if number < 0:
            return -self.placeholder(sp.Float(-value, 30))
        if number not in self._by_value:
            symbol = sp.Symbol(f"_k{len(self.literals)}")
            self.literals[symbol] = number
            self.values[symbol] = sp.Float(number, 30)
            self._by_value[number] = symbol
        return self._by_value[number]

    def fold(self, expr: sp.Expr, what: str) -> sp.Expr:
        """``expr`` with its constant parts evaluated (the same object when
        nothing in it folds: a rebuilt tree would cost SymPy's constructors)."""
        expr = sp.sympify(expr)
        if expr.is_Atom:
            return expr if expr.is_Number or not self._constant(expr) else self.placeholder(self.values[expr])
        done = self._folded.get(expr)
        if done is None:
            folded = self._fold_node(expr, what)
            done = self._folded[expr] = _UNCHANGED if folded is expr else folded
        return expr if done is _UNCHANGED else done  # type: ignore[return-value]

    def _fold_node(self, expr: sp.Expr, what: str) -> sp.Expr:
        if self._constant(expr):
            return self.placeholder(self._evaluate(expr, what))
        if isinstance(expr, sp.Add):
            return self._fold_sum(expr, what)
        args = [self.fold(a, what) for a in expr.args]
        if isinstance(expr, sp.Mul):
            const = [a for a in args if self._constant(a)]
            if len(const) <= 1 and all(f is a for f, a in zip(args, expr.args)):
                return expr
            rest = [a for a in args if not self._constant(a)]
            if len(const) > 1:
                const = [self.placeholder(self._evaluate(sp.Mul(*const), what))]
            return sp.Mul(*const, *rest)
        if all(f is a for f, a in zip(args, expr.args)):
            return expr
        return expr.func(*args)

    def _coefficient(self, const: list[sp.Expr], what: str) -> int | sp.Float:
        """The value of a term's constant factors: 1 or -1 as ints (most terms),
        a known symbol's value as it is, else evaluated (30 digits)."""
        if not const:
            return 1
        if len(const) == 1:
            if const[0] is sp.S.NegativeOne:
                return -1
            if const[0] in self.values:
                return self.values[const[0]]
        return self._evaluate(sp.Mul(*const), what)

    def _fold_sum(self, expr: sp.Add, what: str) -> sp.Expr:
        """A sum with the coefficients of equal terms added (``a*x + b*x -> (a+b)*x``).

        Coefficients are 30-digit Floats; 1 and -1 and their integer sums stay
        ints (an int added to a Float is exact, so the sums are those of Floats
        throughout, without SymPy's constructors for the terms with no constant
        factor)."""
        coefficients: dict[sp.Expr, int | sp.Float] = {}
        order: list[sp.Expr] = []
        same = True  # no constant factor but -1: only the terms' bodies can change
        for term in expr.args:
            factors = sp.Mul.make_args(term)
            const = [f for f in factors if self._constant(f)]
            if not const:
                rest = term
            else:
                same = same and len(const) == 1 and const[0] is sp.S.NegativeOne
                rest = sp.Mul(*[f for f in factors if not self._constant(f)])
            value = self._coefficient(const, what)
            if rest not in coefficients:
                coefficients[rest] = value
                order.append(rest)
                continue
            total = coefficients[rest] + value  # ints add as ints, a Float with anything as Floats
            coefficients[rest] = total if isinstance(total, int) else sp.Float(total, 30)
        same = same and len(order) == len(expr.args)
        terms = []
        for rest in order:
            value = coefficients[rest]
            if float(value) == 0.0:
                same = False
                continue
            body = sp.Integer(1) if rest == 1 else self.fold(rest, what)
            same = same and body is rest
            factor = self.placeholder(value)
            terms.append(body if factor is sp.S.One else factor * body)
        return expr if same else sp.Add(*terms)

    def temporary(self, tmp: sp.Symbol, rhs: sp.Expr) -> sp.Expr | None:
        """Fold one temporary; None when it is a constant (then known)."""
        if self._constant(rhs):
            self.values[tmp] = self._evaluate(rhs, str(tmp))
            return None
        return self.fold(rhs, str(tmp))


def _live(replacements: Sequence[tuple[sp.Symbol, sp.Expr]], outputs: Sequence[sp.Expr]
          ) -> list[tuple[sp.Symbol, sp.Expr]]:
    """The temporaries the outputs need, directly or through others (the
    trigonometric prelude defines sine and cosine pairs, not all used)."""
    needed: set[sp.Symbol] = set()
    for e in outputs:
        needed |= sp.sympify(e).free_symbols
    kept = []
    for tmp, rhs in reversed(replacements):
        if tmp in needed:
            kept.append((tmp, rhs))
            needed |= rhs.free_symbols
    return kept[::-1]


def plan_kernel(
    name: str,
    matrix: sp.MatrixBase,
    groups: InputGroups,
    *,
    prefix: str,
    doc: str,
    unit: str,
    output: str = "out",
    constants: Mapping[sp.Symbol, float] | None = None,
    bind: Bindings | None = None,
) -> KernelPlan:
    """CSE and print one matrix-valued kernel.

    Args:
        name: kernel name (without the robot prefix).
        matrix: the SymPy matrix; stored column-major into ``output``.
        groups: ordered input arrays and their symbols (e.g. q, dq, p).
        prefix: robot name (prefix of helper functions).
        doc, unit: documentation of the output.
        output: name of the output array.
        constants: symbol -> value folded in (the specialised form).
            Zero values are substituted exactly before CSE (their terms
            vanish); the others stay symbols through CSE, so that SymPy
            does not distribute numeric factors over sums, and are then
            printed as literals, with the temporaries that depend on
            constants only evaluated at generation time. The folded kernel
            therefore never has more operations than the runtime one.
        bind: input arrays whose used slots are bound to named locals at
            the top of the kernel (``const double l2 = p[ROBOT_P_L2];``,
            in slot order) and printed by that name.

    Raises:
        ValueError: two locals of the kernel would have the same name.
    """
    constants = dict(constants or {})
    entries = _flatten_column_major(sp.Matrix(matrix))
    zeros = {s: sp.Integer(0) for s, v in constants.items() if v == 0.0}
    if zeros:
        entries = [sp.sympify(e).xreplace(zeros) for e in entries]
    prelude, entries, trig_names = reduce_trig(entries, groups.get("q", ()))
    # SymPy's canonical ordering recounts subtrees at every level; the
    # memoised count is the same number (fastsym), so the CSE is unchanged
    # (sort keys also order terms by their coefficients: memoised_complex)
    with memoised_node_count(), memoised_complex():
        replacements, reduced = sp.cse(
            entries, symbols=sp.numbered_symbols("x"), order="canonical", optimizations=None
        )
    replacements = [*prelude, *replacements]
    if constants:
        folder = _Folder(constants)
        replacements = [(tmp, folded) for tmp, rhs in replacements
                        if (folded := folder.temporary(tmp, rhs)) is not None]
        reduced = [folder.fold(e, f"{name} entry {k}") for k, e in enumerate(reduced)]
        literals = folder.literals
    else:
        literals = {}
    replacements = _live(replacements, reduced)
    used: set[sp.Symbol] = set()
    for _, rhs in replacements:
        used |= rhs.free_symbols
    for e in reduced:
        used |= sp.sympify(e).free_symbols
    used -= literals.keys()
    slots = slot_map(groups)
    bindings = []
    for array, names in (bind or {}).items():
        for symbol, (local, index) in zip(groups.get(array, ()), names, strict=True):
            if symbol in used:
                bindings.append(Assignment(local, f"{array}[{index}]"))
                slots[symbol] = local
    for tmp, _ in replacements:
        slots[tmp] = trig_names.get(tmp, str(tmp))
    for symbol, value in literals.items():
        slots[symbol] = _literal(value)
    locals_ = [output, *groups, *(b.target for b in bindings), *(slots[tmp] for tmp, _ in replacements)]
    clashes = sorted(n for n, k in Counter(locals_).items() if k > 1)
    if clashes:
        raise ValueError(f"kernel {name}: the local name(s) {', '.join(clashes)} would be defined twice")
    printer = KernelPrinter(slots, prefix)
    with memoised_complex():  # the printer orders every sum's terms by their coefficients
        temporaries = tuple(Assignment(slots[tmp], printer.doprint(rhs)) for tmp, rhs in replacements)
        outputs = tuple(Assignment(f"{output}[{k}]", printer.doprint(e)) for k, e in enumerate(reduced))
    ops = OperationCount()
    for _, rhs in replacements:
        ops = ops + count_operations(rhs)
    for e in reduced:
        ops = ops + count_operations(e)
    unused = tuple(array for array, symbols in groups.items() if not (set(symbols) & used))
    rows, cols = sp.Matrix(matrix).shape
    return KernelPlan(name=name, inputs=tuple(groups), unused_inputs=unused, rows=rows, cols=cols,
                      bindings=tuple(bindings), temporaries=temporaries, outputs=outputs, operations=ops,
                      doc=doc, unit=unit)
