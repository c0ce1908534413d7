"""Numeric evaluation of symbolic models (the reference path).

:func:`lambdify_matrix` turns each SymPy matrix into a NumPy function of the
ordered argument vectors ``(q, dq, ..., p)``. These are the oracles the
compiled C kernels are compared with; they are slower than C but follow the
symbolic expressions exactly.

The expressions are compiled here rather than by ``sympy.lambdify``: the
expression DAG is walked once (every distinct subexpression, as SymPy's
structural equality sees it, becomes one Python statement over NumPy
values), which is linear in the size of the DAG. ``lambdify(cse=True)`` does
the same job through SymPy's general CSE, its printer and a namespace walk
of the whole tree, which cost minutes on a 7-DOF model. Anything the walker
does not know (an unusual function, a ``Piecewise``) falls back to
``sympy.lambdify`` for that matrix.

The compiled functions evaluate one state (``f(q, p)``) or a batch of states
at once (``f.batch(Q, P)`` with one row per state), which the model checks
use to evaluate every seeded state in one vectorised pass.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import sympy as sp

NumericFunction = Callable[..., np.ndarray]

#: SymPy function -> NumPy function (name in the generated code's namespace).
_FUNCTIONS: dict[type, str] = {
    sp.sin: "sin", sp.cos: "cos", sp.tan: "tan",
    sp.asin: "arcsin", sp.acos: "arccos", sp.atan: "arctan",
    sp.sinh: "sinh", sp.cosh: "cosh", sp.tanh: "tanh",
    sp.exp: "exp", sp.log: "log", sp.sign: "sign", sp.Abs: "absolute",
    sp.atan2: "arctan2",
}
_NAMESPACE = {name: getattr(np, name) for name in set(_FUNCTIONS.values())} | {"sqrt": np.sqrt}


class _Unsupported(Exception):
    """An expression node the DAG compiler does not translate."""


def _literal(value: sp.Expr) -> str:
    number = float(value)
    text = repr(number)
    if text in ("inf", "-inf", "nan"):
        return f"float('{text}')"
    return f"({text})" if number < 0 else text


def _compile_source(groups: Sequence[Sequence[sp.Symbol]], flat: Sequence[sp.Expr]) -> str:
    """Python source of ``_f(v0, v1, ...) -> [entry values]``: one statement
    per distinct non-atomic subexpression, in dependency order."""
    slots: dict[sp.Basic, str] = {}
    lines: list[str] = []
    for g, symbols in enumerate(groups):
        for i, symbol in enumerate(symbols):
            if symbol not in slots:
                name = f"a{g}_{i}"
                slots[symbol] = name
                lines.append(f"    {name} = v{g}[{i}]")
    names: dict[sp.Basic, str] = dict(slots)

    def operand(node: sp.Basic) -> str:
        if node in names:
            return names[node]
        if node.is_Number or isinstance(node, sp.NumberSymbol):
            return _literal(node)
        raise _Unsupported(f"symbol {node} is not an input")

    def statement(node: sp.Basic) -> str:
        args = node.args
        if node.is_Add:
            return " + ".join(operand(a) for a in args)
        if node.is_Mul:
            return " * ".join(operand(a) for a in args)
        if node.is_Pow:
            base, exponent = args
            b = operand(base)
            if exponent.is_Integer:
                k = int(exponent)
                if k == 2:
                    return f"{b} * {b}"
                return f"{b} ** {k}" if k > 0 else f"1.0 / ({b} ** {-k})"
            if exponent == sp.S.Half:
                return f"sqrt({b})"
            if exponent == -sp.S.Half:
                return f"1.0 / sqrt({b})"
            return f"{b} ** {operand(exponent)}"
        function = _FUNCTIONS.get(type(node))
        if function is not None:
            return f"{function}({', '.join(operand(a) for a in args)})"
        raise _Unsupported(type(node).__name__)

    # iterative post-order walk of the DAG (deep recursions would overflow)
    counter = 0
    for root in flat:
        stack = [(root, False)]
        while stack:
            node, expanded = stack.pop()
            if node in names or node.is_Atom:
                if node.is_Symbol and node not in names:
                    raise _Unsupported(f"symbol {node} is not an input")
                continue
            if not expanded:
                stack.append((node, True))
                stack.extend((a, False) for a in reversed(node.args) if a not in names and not a.is_Atom)
                continue
            name = f"t{counter}"
            counter += 1
            lines.append(f"    {name} = {statement(node)}")
            names[node] = name
    result = ", ".join(operand(e) for e in flat)
    header = f"def _f({', '.join(f'v{g}' for g in range(len(groups)))}):"
    return "\n".join([header, *lines, f"    return [{result}]", ""])


def _compile(groups: Sequence[Sequence[sp.Symbol]], flat: Sequence[sp.Expr]) -> Callable[..., list]:
    try:
        source = _compile_source(groups, flat)
    except _Unsupported:
        raw = sp.lambdify(list(groups), list(flat), modules="numpy", cse=True)
        return lambda *vectors: raw(*vectors)
    namespace = dict(_NAMESPACE)
    exec(compile(source, "<robogen numeric>", "exec"), namespace)  # noqa: S102 - our own generated source
    return namespace["_f"]


class CompiledMatrix:
    """``f(*vectors) -> ndarray``: a SymPy matrix (or scalar) evaluated by
    NumPy, one argument vector per symbol group; ``f.batch(*arrays)``
    evaluates many states at once (one row per state)."""

    def __init__(self, argument_groups: Sequence[Sequence[sp.Symbol]], matrix: sp.MatrixBase | sp.Expr) -> None:
        self.groups = [tuple(g) for g in argument_groups]
        is_matrix = isinstance(matrix, sp.MatrixBase)
        self.shape: tuple[int, ...] = tuple(matrix.shape) if is_matrix else ()
        flat = [sp.sympify(e) for e in (list(matrix) if is_matrix else [matrix])]
        self._raw = _compile(self.groups, flat)
        self._size = len(flat)

    def _arrays(self, vectors: Sequence[object], batch: bool) -> tuple[list[np.ndarray], bool, int]:
        if len(vectors) != len(self.groups):
            raise TypeError(f"expected {len(self.groups)} argument vectors, got {len(vectors)}")
        arrays, complex_input, count = [], False, 1
        for group, vec in zip(self.groups, vectors):
            arr = np.asarray(vec)
            complex_input |= np.iscomplexobj(arr)
            arr = arr.astype(complex if np.iscomplexobj(arr) else float)
            if batch:
                if arr.ndim != 2 or arr.shape[1] != len(group):
                    raise ValueError(f"expected an array of shape (states, {len(group)}), got {arr.shape}")
                count = arr.shape[0]
                arr = np.ascontiguousarray(arr.T)  # row i: symbol i at every state
            else:
                arr = arr.reshape(-1)
                if arr.size != len(group):
                    raise ValueError(f"expected a vector of {len(group)} values, got {arr.size}")
            arrays.append(arr)
        return arrays, complex_input, count

    def __call__(self, *vectors: Sequence[float]) -> np.ndarray:
        arrays, complex_input, _ = self._arrays(vectors, batch=False)
        values = self._raw(*arrays)
        if complex_input:  # complex-step differentiation: keep the imaginary parts
            out = np.array([complex(v) for v in values], dtype=complex)
        else:
            out = np.array([float(v) for v in values], dtype=float)
        return out.reshape(self.shape) if self.shape else out[0]

    def batch(self, *arrays: np.ndarray) -> np.ndarray:
        """Evaluate at ``states`` states: each argument has shape
        (states, group size); the result has shape (states, *shape)."""
        columns, complex_input, count = self._arrays(arrays, batch=True)
        values = self._raw(*columns)
        out = np.empty((self._size, count), dtype=complex if complex_input else float)
        for k, v in enumerate(values):
            out[k] = v
        return out.T.reshape((count, *self.shape))


def lambdify_matrix(
    argument_groups: Sequence[Sequence[sp.Symbol]], matrix: sp.MatrixBase | sp.Expr
) -> CompiledMatrix:
    """Compile ``matrix`` into ``f(*vectors) -> ndarray`` of the same shape.

    Args:
        argument_groups: ordered groups of symbols, e.g. ``(q, p)``; the
            returned function takes one array per group (and ``f.batch``
            one array of shape (states, group size) per group).
        matrix: a SymPy matrix or scalar expression.
    """
    return CompiledMatrix(argument_groups, matrix)


def substitute_numbers(
    matrix: sp.MatrixBase, values: dict[sp.Symbol, float]
) -> np.ndarray:
    """Evaluate by exact substitution then ``evalf`` (the slow ``subs`` rung
    of the equivalence ladder)."""
    exact = {k: sp.nsimplify(v, rational=True) if isinstance(v, float) else v for k, v in values.items()}
    evaluated = matrix.subs(exact).evalf(30)
    return np.array(evaluated.tolist(), dtype=float)
