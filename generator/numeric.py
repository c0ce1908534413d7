"""Numeric evaluation of symbolic models (the reference path).

``lambdify`` turns each SymPy matrix into a NumPy function of the ordered
argument vectors ``(q, dq, ..., p)``. These are the oracles the compiled C
kernels are compared with; they are slower than C but follow the symbolic
expressions exactly.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import sympy as sp

NumericFunction = Callable[..., np.ndarray]


def lambdify_matrix(
    argument_groups: Sequence[Sequence[sp.Symbol]], matrix: sp.MatrixBase | sp.Expr
) -> NumericFunction:
    """Compile ``matrix`` into ``f(*vectors) -> ndarray`` of the same shape.

    Args:
        argument_groups: ordered groups of symbols, e.g. ``(q, p)``; the
            returned function takes one array per group.
        matrix: a SymPy matrix or scalar expression.
    """
    groups = [tuple(g) for g in argument_groups]
    is_matrix = isinstance(matrix, sp.MatrixBase)
    shape = matrix.shape if is_matrix else ()
    flat = list(matrix) if is_matrix else [matrix]
    raw = sp.lambdify(groups, flat, modules="numpy", cse=True)

    def evaluate(*vectors: Sequence[float]) -> np.ndarray:
        if len(vectors) != len(groups):
            raise TypeError(f"expected {len(groups)} argument vectors, got {len(vectors)}")
        arrays = []
        complex_input = False
        for group, vec in zip(groups, vectors):
            arr = np.asarray(vec)
            complex_input |= np.iscomplexobj(arr)
            arr = arr.astype(complex if np.iscomplexobj(arr) else float).reshape(-1)
            if arr.size != len(group):
                raise ValueError(f"expected a vector of {len(group)} values, got {arr.size}")
            arrays.append(arr)
        values = raw(*arrays)
        if complex_input:  # complex-step differentiation: keep the imaginary parts
            out = np.array([complex(v) for v in values], dtype=complex)
        else:
            out = np.array([float(v) for v in values], dtype=float)
        return out.reshape(shape) if shape else out[0]

    return evaluate


def substitute_numbers(
    matrix: sp.MatrixBase, values: dict[sp.Symbol, float]
) -> np.ndarray:
    """Evaluate by exact substitution then ``evalf`` (the slow ``subs`` rung
    of the equivalence ladder)."""
    exact = {k: sp.nsimplify(v, rational=True) if isinstance(v, float) else v for k, v in values.items()}
    evaluated = matrix.subs(exact).evalf(30)
    return np.array(evaluated.tolist(), dtype=float)
