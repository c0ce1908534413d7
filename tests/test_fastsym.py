"""The fast SymPy primitives build the same expressions as SymPy, and the
DAG-compiled numeric functions evaluate the expressions they are given."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from generator.derive import fastsym
from generator.describe import load_description
from generator.derive.dynamics.lagrange import derive_lagrange
from generator.derive.dynamics.newton_euler import derive_newton_euler
from generator.derive.fastsym import (atoms, cross, matmul, memoised_complex, memoised_diff, memoised_node_count,
                                      xreplace)
from generator.derive.kinematics import derive_kinematics
from generator.derive.numeric import lambdify_matrix

from .conftest import ROBOTS_DIR

x, y, z, w = sp.symbols("x y z w", real=True)


def _matrices() -> list[tuple[sp.Matrix, sp.Matrix]]:
    a = sp.Matrix([[sp.cos(x), -sp.sin(x), 0], [sp.sin(x) * y, 0, sp.Rational(3, 7)], [0, 0, 1]])
    b = sp.Matrix([[x + y, 0], [2 * z, sp.sin(w) ** 2], [0, -1]])
    c = sp.Matrix([[1, 2, 0], [0, 0, 0], [sp.Rational(1, 2), 3, 4]])  # numbers only
    return [(a, b), (c, b), (c, c), (a, a.T), (sp.zeros(3, 3), b), (b.T, a)]


@pytest.mark.parametrize("index", range(6))
def test_matmul_is_sympys_product(index):
    a, b = _matrices()[index]
    ours, theirs = matmul(a, b), a * b
    assert ours.shape == theirs.shape
    for u, v in zip(ours, theirs):
        assert u == v and type(u) is type(v)


def test_matmul_rejects_mismatched_shapes():
    with pytest.raises(ValueError):
        matmul(sp.zeros(2, 3), sp.zeros(2, 3))


def test_cross_is_sympys_cross():
    vectors = [sp.Matrix([x, 0, y * z]), sp.Matrix([0, 0, 1]), sp.Matrix([sp.sin(w), x - y, 2]),
               sp.zeros(3, 1), sp.Matrix([sp.Rational(1, 3), 0, -2])]
    for a in vectors:
        for b in vectors:
            assert list(cross(a, b)) == list(a.cross(b))


def test_memoised_node_count_keeps_the_canonical_cse():
    exprs = [(sp.sin(x) * y + z) ** 2 * (x + y) + sp.cos(x) * (sp.sin(x) * y + z), (x + y) * w + sp.sin(x) * y]
    plain = sp.cse(exprs, symbols=sp.numbered_symbols("t"), order="canonical", optimizations=None)
    with memoised_node_count():
        memoised = sp.cse(exprs, symbols=sp.numbered_symbols("t"), order="canonical", optimizations=None)
    assert plain == memoised
    assert sp.core.sorting._node_count is not None  # restored
    assert sp.core.sorting._node_count.__module__ == "sympy.core.sorting"


def test_memoised_complex_gives_sympys_values_and_term_order():
    """complex() of numbers (equal ones share an entry: Float(0.5) and 1/2) and
    the printer's term order of sums with such coefficients, with and without
    the memo; SymPy's method is back afterwards."""
    numbers = [sp.Integer(2), sp.Rational(1, 3), sp.Float(0.5), sp.Rational(1, 2), sp.Float("0.1", 30), -sp.pi,
               sp.sqrt(2), sp.Integer(-1)]
    expr = sum(n * v for n, v in zip(numbers, (x, y, z, w, x * y, y * z, z * w, x * w))) + 3 * x**2
    plain = ([complex(n) for n in numbers], expr.as_ordered_terms(), sp.ccode(expr))
    with memoised_complex():
        memoised = ([complex(n) for n in numbers], expr.as_ordered_terms(), sp.ccode(expr))
        again = [complex(n) for n in numbers]
    assert sp.Expr.__complex__.__module__ == "sympy.core.expr"  # restored
    assert plain == memoised and again == plain[0]


def test_memoised_diff_gives_the_same_derivatives():
    shared = sp.sin(x) * y + sp.cos(z) * x
    expr = shared**2 * (shared + w) + sp.exp(shared) * x
    with memoised_diff():
        ours = [sp.diff(expr, v) for v in (x, y, z, w)] + [expr.diff(x, 2)]
    assert sp.Expr.diff.__module__ == "sympy.core.expr"  # restored
    assert ours == [sp.diff(expr, v) for v in (x, y, z, w)] + [expr.diff(x, 2)]


def test_dag_atoms_and_xreplace_equal_sympys():
    shared = sp.sin(x + y) * sp.cos(z) + sp.sin(x)
    exprs = [shared**2 * (shared + sp.cos(x + y)), sp.sin(sp.sin(w)) + shared, sp.Integer(3), w]
    assert atoms(exprs, sp.sin, sp.cos) == set().union(*(e.atoms(sp.sin, sp.cos) for e in exprs))
    assert atoms(exprs, sp.Symbol) == {x, y, z, w}
    s0, c0 = sp.symbols("s0 c0")
    rule = {sp.sin(x + y): s0, sp.cos(z): c0, sp.sin(w): sp.Integer(0)}
    memo: dict = {}
    assert [xreplace(e, rule, memo) for e in exprs] == [e.xreplace(rule) for e in exprs]
    assert xreplace(exprs[0], {}) is exprs[0]


@pytest.mark.parametrize("name", ["enp3dof", "scara", "puma560"])
def test_derivations_equal_those_with_sympys_products(monkeypatch, name):
    """NE and Lagrange built with fastsym give the same expressions as with
    SymPy's matrix and cross products."""
    desc = load_description(ROBOTS_DIR / f"{name}.yaml")
    kin = derive_kinematics(desc)
    fast = (derive_lagrange(desc, kin), derive_newton_euler(desc, kin))
    import generator.derive.dynamics.lagrange as lagrange_module
    import generator.derive.dynamics.model as model_module
    import generator.derive.dynamics.newton_euler as ne_module

    for module in (lagrange_module, model_module, ne_module):
        monkeypatch.setattr(module, "matmul", lambda a, b: a * b, raising=False)
    monkeypatch.setattr(ne_module, "cross", lambda a, b: a.cross(b))
    monkeypatch.setattr(ne_module, "is_zero_vector", lambda v: bool(v.is_zero_matrix))
    plain = (derive_lagrange(desc, kin), derive_newton_euler(desc, kin))
    for ours, theirs in zip(fast, plain):
        for field in ("M", "h", "C", "g", "armature", "viscous", "coulomb"):
            assert getattr(ours, field) == getattr(theirs, field), field
        assert ours.kinetic == theirs.kinetic and ours.potential == theirs.potential
    assert fastsym.matmul is matmul


# ------------------------------------------------------------------ numeric


def test_compiled_matrix_matches_lambdify_and_batches():
    groups = [(x, y), (z, w)]
    matrix = sp.Matrix([[sp.sin(x) * y**2 + sp.Rational(1, 3), sp.sqrt(z**2 + 1), sp.sign(w) * sp.pi],
                        [1 / (x**2 + 2), sp.Abs(y - z) + sp.exp(-w), sp.atan2(y, x + 3)]])
    f = lambdify_matrix(groups, matrix)
    reference = sp.lambdify(groups, matrix, modules="numpy")
    rng = np.random.default_rng(3)
    a, b = rng.uniform(-2, 2, (20, 2)), rng.uniform(-2, 2, (20, 2))
    batch = f.batch(a, b)
    assert batch.shape == (20, 2, 3)
    for k in range(20):
        np.testing.assert_allclose(f(a[k], b[k]), reference(a[k], b[k]), rtol=1e-14, atol=1e-15)
        np.testing.assert_allclose(batch[k], f(a[k], b[k]), rtol=1e-15, atol=0)


def test_compiled_scalar_complex_step_and_fallback():
    f = lambdify_matrix([(x,)], sp.sin(x) ** 3 * x)
    assert isinstance(f([0.5]), float)
    step = 1e-30
    derivative = np.imag(f(np.array([0.5 + 1j * step]))) / step
    assert derivative == pytest.approx(float(sp.diff(sp.sin(x) ** 3 * x, x).subs(x, 0.5)), rel=1e-14)
    piecewise = lambdify_matrix([(x,)], sp.Matrix([sp.Piecewise((x, x > 0), (-x, True))]))  # sympy fallback
    assert piecewise([-2.0])[0] == 2.0
    with pytest.raises(ValueError):
        f([1.0, 2.0])
    with pytest.raises(TypeError):
        f([1.0], [2.0])
