"""C99 expression printer for generated kernels.

Turns a SymPy expression into a C expression string:

* symbols map to array slots (``q1 -> q[0]``, parameter ``l2 -> p[2]``) or
  to CSE temporaries (``x0``); any other symbol is an error (nothing
  unexpected can leak into C code);
* integer powers become products (``x**3 -> x*x*x``, ``x**-2 -> 1.0/(x*x)``),
  ``x**(1/2)`` becomes ``sqrt(x)``;
* ``pi`` becomes a literal (``M_PI`` is not in strict C99);
* ``sign(x)`` becomes ``PREFIX_sign(x)``, a static inline helper of the
  generated file;
* ``sin``/``cos`` become ``robogen_sin``/``robogen_cos`` of the shared header
  (one argument reduction for both, half the cost of libm's pair), and
  :func:`declaration_lines` computes the sine and cosine of one argument
  by one ``robogen_sincos`` call;
* floats print with 17 significant digits (round-trip exact).

An operation counter that mirrors the printed form is included, so that the
counts in headers and MANIFEST.json are the operations the C code performs,
and :func:`wrap_statement`, which breaks a long statement into lines.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import sympy as sp
from sympy.printing.c import C99CodePrinter

PI_LITERAL = "3.14159265358979323846"


def c_double(value: float) -> str:
    """A double literal that round-trips exactly."""
    text = repr(float(value))
    if text in ("inf", "-inf", "nan"):
        raise ValueError("non-finite value cannot be emitted")
    return text if ("e" in text or "." in text) else text + ".0"


class KernelPrinter(C99CodePrinter):
    """C99 printer with a fixed symbol-to-slot mapping."""

    def __init__(self, slots: Mapping[sp.Symbol, str], prefix: str) -> None:
        super().__init__({"strict": False})
        self._slots = dict(slots)
        self._prefix = prefix

    def _print_Symbol(self, expr: sp.Symbol) -> str:
        if expr in self._slots:
            return self._slots[expr]
        raise ValueError(f"symbol {expr} has no slot in this kernel")

    def _print_Pi(self, expr: sp.Expr) -> str:
        return PI_LITERAL

    def _print_Float(self, expr: sp.Float) -> str:
        text = repr(float(expr))
        return text if ("e" in text or "." in text) else text + ".0"

    def _print_Integer(self, expr: sp.Integer) -> str:
        return f"{int(expr)}.0" if abs(int(expr)) < 2**53 else repr(float(expr))

    def _print_Rational(self, expr: sp.Rational) -> str:
        return f"({int(expr.p)}.0/{int(expr.q)}.0)"

    def _print_sin(self, expr: sp.Expr) -> str:
        return f"robogen_sin({self._print(expr.args[0])})"

    def _print_cos(self, expr: sp.Expr) -> str:
        return f"robogen_cos({self._print(expr.args[0])})"

    def _print_sign(self, expr: sp.Expr) -> str:
        return f"{self._prefix}_sign({self._print(expr.args[0])})"

    def _print_Pow(self, expr: sp.Pow) -> str:
        base, exponent = expr.args
        if exponent.is_Integer:
            power = int(exponent)
            if 1 <= abs(power) <= 8:
                text = self.parenthesize(base, 50)  # higher than Mul: (a+b)*(a+b)
                product = "*".join([text] * abs(power))
                return product if power > 0 else f"1.0/({product})"
        if exponent == sp.Rational(1, 2):
            return f"sqrt({self._print(base)})"
        if exponent == -sp.Rational(1, 2):
            return f"1.0/sqrt({self._print(base)})"
        return f"pow({self._print(base)}, {self._print(exponent)})"


#: Column limit of wrapped statements.
LINE_WIDTH = 100


def _break_points(text: str) -> list[tuple[int, int, bool]]:
    """Where a printed expression may be broken: (end of this line, start
    of the next, preferred). Before a binary ``+``/``-`` (the printer puts
    spaces around them and none after a unary minus) and after ``, ``
    are preferred; after ``*`` or ``/`` only when nothing else fits."""
    points = []
    for i, ch in enumerate(text):
        if ch == " " and text[i + 1:i + 3] in ("+ ", "- "):
            points.append((i, i + 1, True))
        elif ch == "," and text[i + 1:i + 2] == " ":
            points.append((i + 1, i + 2, True))
        elif ch in "*/" and i + 1 < len(text):
            points.append((i + 1, i + 1, False))
    return points


def wrap_statement(lead: str, expression: str, end: str = ";", width: int = LINE_WIDTH) -> list[str]:
    """``lead + expression + end`` as lines of at most ``width`` columns.

    ``lead`` carries the indentation (``"    out[3] = "``); continuation
    lines are indented four columns further and start with the operator
    they continue with. Each line is filled as far as it goes (at a
    ``+``/``-``/``,`` if one fits, else after a ``*``/``/``); a single
    token longer than a line stays whole. The text is unchanged apart from
    the spaces at the breaks, so the C means the same.
    """
    indent = " " * (len(lead) - len(lead.lstrip(" ")) + 4)
    points = _break_points(expression)
    lines: list[str] = []
    start, prefix = 0, lead
    while len(prefix) + len(expression) - start + len(end) > width:
        room = width - len(prefix)
        fitting = [p for p in points if start < p[0] and p[0] - start <= room]
        preferred = [p for p in fitting if p[2]]
        chosen = (preferred or fitting or [p for p in points if p[0] > start][:1])
        if not chosen:
            break
        stop, resume, _ = chosen[-1]
        lines.append(prefix + expression[start:stop])
        start, prefix = resume, indent
    lines.append(prefix + expression[start:] + end)
    return lines


def _call_argument(function: str, expression: str) -> str | None:
    """``E`` if ``expression`` is the single call ``function(E)``, else None."""
    lead = function + "("
    if not (expression.startswith(lead) and expression.endswith(")")):
        return None
    depth = 0
    for position, char in enumerate(expression[len(function):]):
        depth += {"(": 1, ")": -1}.get(char, 0)
        if depth == 0 and position < len(expression) - len(function) - 1:
            return None  # the first call closes before the end: robogen_sin(a)*robogen_sin(b)
    return expression[len(lead):-1]


def declaration_lines(assignments: Sequence[tuple[str, str]], indent: str = "    ") -> list[str]:
    """``const double target = expression;`` for each (target, expression),
    wrapped; a sine directly followed by the cosine of the same argument
    (the kernels' trigonometric prelude) becomes one call::

        double s2, c2;
        robogen_sincos(q[1], &s2, &c2);
    """
    lines: list[str] = []
    k = 0
    while k < len(assignments):
        target, expression = assignments[k]
        argument = _call_argument("robogen_sin", expression)
        if argument is not None and k + 1 < len(assignments):
            cosine, other = assignments[k + 1]
            if _call_argument("robogen_cos", other) == argument:
                lines.append(f"{indent}double {target}, {cosine};")
                lines += wrap_statement(f"{indent}robogen_sincos(", f"{argument}, &{target}, &{cosine}", ");")
                k += 2
                continue
        lines += wrap_statement(f"{indent}const double {target} = ", expression)
        k += 1
    return lines


@dataclass(frozen=True)
class OperationCount:
    """Floating-point operations of printed code."""

    add: int = 0
    mul: int = 0
    div: int = 0
    call: int = 0

    def __add__(self, other: "OperationCount") -> "OperationCount":
        return OperationCount(self.add + other.add, self.mul + other.mul,
                              self.div + other.div, self.call + other.call)

    @property
    def total(self) -> int:
        return self.add + self.mul + self.div + self.call

    def as_dict(self) -> dict[str, int]:
        return {"add": self.add, "mul": self.mul, "div": self.div, "call": self.call,
                "total": self.total}


def count_operations(expr: sp.Expr) -> OperationCount:
    """Operations of ``expr`` as :class:`KernelPrinter` prints it (a Mul
    with a negative integer power counts as a division; negation is free)."""
    if expr.is_Atom:
        return OperationCount()
    count = OperationCount()
    for arg in expr.args:
        count = count + count_operations(arg)
    if expr.is_Add:
        return count + OperationCount(add=len(expr.args) - 1)
    if expr.is_Mul:
        factors = [a for a in expr.args if a not in (sp.S.NegativeOne,)]
        divisions = sum(1 for a in factors if a.is_Pow and a.exp.is_Integer and a.exp < 0)
        return count + OperationCount(mul=max(len(factors) - 1 - divisions, 0), div=divisions)
    if expr.is_Pow:
        exponent = expr.exp
        if exponent.is_Integer and 1 <= abs(int(exponent)) <= 8:
            extra = OperationCount(mul=abs(int(exponent)) - 1, div=1 if exponent < 0 else 0)
            return count + extra
        return count + OperationCount(call=1)
    if isinstance(expr, sp.Function):
        return count + OperationCount(call=1)
    return count
