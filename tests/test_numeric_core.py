"""The shared numeric core of the generated C (templates/common/robogen_numeric.h),
compiled on its own with the strict flags and checked against NumPy."""

from __future__ import annotations

import ctypes
import math

import numpy as np
import pytest

from .ckernels import ROOT, compile_library, compilers

CORE = ROOT / "templates" / "common"

# thin exported wrappers: the helpers themselves are static inline
WRAPPERS = """#include "robogen_numeric.h"
int t_cholesky(int n, double *a) { return robogen_cholesky(n, a); }
void t_cholesky_solve(int n, const double *l, double *b) { robogen_cholesky_solve(n, l, b); }
int t_spd_solve(int n, double *a, double *b) { return robogen_spd_solve(n, a, b); }
double t_lu_det(int n, double *a) { return robogen_lu_det(n, a); }
void t_row_gram(int m, const int *rows, int nq, const double *jac, double diagonal, double *out)
{ robogen_row_gram(m, rows, nq, jac, diagonal, out); }
double t_saturate(double v, double limit, int *clipped) { return robogen_saturate(v, limit, clipped); }
double t_clamp(double v, double lo, double hi) { return robogen_clamp(v, lo, hi); }
double t_wrap_to_pi(double a) { return robogen_wrap_to_pi(a); }
double t_unwrap_near(double a, double reference) { return robogen_unwrap_near(a, reference); }
int t_all_finite(int n, const double *v) { return robogen_all_finite(n, v); }
int t_ldlt_status(int n, const double *pivots, const double *x) { return robogen_ldlt_status(n, pivots, x); }
double t_rotation_error(const double *rd, int ldd, const double *r, int ldr, double *e)
{ return robogen_rotation_error(rd, ldd, r, ldr, e); }
double t_norm(int n, const double *v) { return robogen_norm(n, v); }
double t_defect(const double *r, int ld, double *det) { return robogen_orthonormality_defect(r, ld, det); }
"""

_D, _I = ctypes.c_double, ctypes.c_int
_DP, _IP = ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_int)
SIGNATURES = {
    "t_cholesky": (_I, [_I, _DP]), "t_cholesky_solve": (None, [_I, _DP, _DP]), "t_spd_solve": (_I, [_I, _DP, _DP]),
    "t_lu_det": (_D, [_I, _DP]), "t_row_gram": (None, [_I, _IP, _I, _DP, _D, _DP]),
    "t_saturate": (_D, [_D, _D, _IP]), "t_clamp": (_D, [_D, _D, _D]), "t_wrap_to_pi": (_D, [_D]),
    "t_unwrap_near": (_D, [_D, _D]), "t_all_finite": (_I, [_I, _DP]),
    "t_ldlt_status": (_I, [_I, _DP, _DP]),
    "t_rotation_error": (_D, [_DP, _I, _DP, _I, _DP]),
    "t_norm": (_D, [_I, _DP]), "t_defect": (_D, [_DP, _I, _DP]),
}


@pytest.fixture(scope="module", params=compilers())
def core(request, tmp_path_factory):
    folder = tmp_path_factory.mktemp(f"core_{request.param}")
    source = folder / "wrappers.c"
    source.write_text(WRAPPERS)
    lib = ctypes.CDLL(str(compile_library([source], [CORE], folder / "libcore.so", request.param)))
    for name, (restype, argtypes) in SIGNATURES.items():
        getattr(lib, name).restype = restype
        getattr(lib, name).argtypes = argtypes
    return lib


def _col(matrix: np.ndarray) -> ctypes.Array:
    flat = np.asarray(matrix, dtype=float).reshape(-1, order="F")
    return (_D * flat.size)(*flat)


def _mat(c_array, n: int) -> np.ndarray:
    return np.array(c_array[:], dtype=float).reshape((n, n), order="F")


def test_cholesky_and_spd_solve_match_numpy(core):
    rng = np.random.default_rng(3)
    for n in (1, 2, 3, 6, 7):
        root = rng.normal(size=(n, n))
        a = root @ root.T + n * np.eye(n)
        b = rng.normal(size=n)
        factor = _col(a)
        assert core.t_cholesky(n, factor) == 0
        assert np.allclose(np.tril(_mat(factor, n)), np.linalg.cholesky(a), rtol=1e-13, atol=1e-13)
        x = (_D * n)(*b)
        core.t_cholesky_solve(n, factor, x)
        assert np.allclose(x[:], np.linalg.solve(a, b), rtol=1e-12, atol=1e-12)
        y, m = (_D * n)(*b), _col(a)
        assert core.t_spd_solve(n, m, y) == 0
        assert y[:] == x[:]  # the same operations in the same order


def test_spd_solve_rejects_an_indefinite_matrix_and_leaves_b(core):
    a = np.array([[1.0, 2.0], [2.0, 1.0]])
    b = (_D * 2)(5.0, 7.0)
    assert core.t_spd_solve(2, _col(a), b) == -1
    assert b[:] == [5.0, 7.0]
    assert core.t_cholesky(2, _col(np.zeros((2, 2)))) == -1


def test_lu_det_matches_numpy_with_pivoting(core):
    rng = np.random.default_rng(5)
    for n in (1, 2, 3, 5):
        a = rng.normal(size=(n, n))
        assert math.isclose(core.t_lu_det(n, _col(a)), np.linalg.det(a), rel_tol=1e-12, abs_tol=1e-14)
    swap = np.array([[0.0, 1.0], [1.0, 0.0]])  # needs a row exchange: det -1
    assert core.t_lu_det(2, _col(swap)) == -1.0
    assert core.t_lu_det(3, _col(np.ones((3, 3)) * [[1], [2], [0]])) == 0.0


def test_row_gram_selects_rows_and_adds_the_diagonal(core):
    rng = np.random.default_rng(11)
    nq, rows = 4, [0, 2, 5]
    jac = rng.normal(size=(6, nq))
    out = (_D * 9)()
    core.t_row_gram(3, (_I * 3)(*rows), nq, _col(jac), 0.25, out)
    expected = jac[rows] @ jac[rows].T + 0.25 * np.eye(3)
    assert np.allclose(_mat(out, 3), expected, rtol=1e-14, atol=1e-14)


def test_saturate_clamp_and_finite(core):
    clipped = _I(0)
    assert core.t_saturate(2.5, 2.0, ctypes.byref(clipped)) == 2.0 and clipped.value == 1
    clipped = _I(0)
    assert core.t_saturate(-2.5, 2.0, ctypes.byref(clipped)) == -2.0 and clipped.value == 1
    clipped = _I(0)
    assert core.t_saturate(1.5, 2.0, ctypes.byref(clipped)) == 1.5 and clipped.value == 0
    assert core.t_saturate(1e9, 0.0, ctypes.byref(clipped)) == 1e9 and clipped.value == 0  # 0: no limit
    assert [core.t_clamp(v, -1.0, 2.0) for v in (-3.0, 0.5, 3.0)] == [-1.0, 0.5, 2.0]
    assert core.t_all_finite(3, (_D * 3)(1.0, -2.0, 0.0)) == 1
    assert core.t_all_finite(3, (_D * 3)(1.0, math.nan, 0.0)) == 0
    assert core.t_all_finite(2, (_D * 2)(-math.inf, 0.0)) == 0
    assert core.t_all_finite(3, (_D * 3)(-0.0, 1e308, 5e-324)) == 1
    assert core.t_all_finite(1, (_D * 1)(math.inf)) == 0 and core.t_all_finite(0, (_D * 1)(math.nan)) == 1


def test_ldlt_status(core):
    def status(pivots, x):
        return core.t_ldlt_status(len(pivots), (_D * len(pivots))(*pivots), (_D * len(x))(*x))

    assert status([1.0, 2.0, 1e-300], [0.0, -1.0, 1e300]) == 0
    assert status([1.0, 0.0, 2.0], [0.0, 0.0, 0.0]) == 2  # a zero pivot: not positive
    assert status([1.0, -3.0, math.nan], [0.0, 0.0, 0.0]) == 2  # the first failing pivot decides
    assert status([1.0, math.inf, -3.0], [0.0, 0.0, 0.0]) == 1
    assert status([1.0, math.nan, 2.0], [0.0, 0.0, 0.0]) == 1
    assert status([1.0, 2.0, 3.0], [0.0, math.nan, 0.0]) == 1
    assert status([1.0, 2.0, 3.0], [-math.inf, 0.0, 0.0]) == 1


def test_wrap_to_pi_and_unwrap_near(core):
    for angle in (0.0, 1.0, -1.0, 3.0, 4.0, -4.0, 7.5, -20.25, math.pi, -math.pi):
        w = core.t_wrap_to_pi(angle)
        assert -math.pi < w <= math.pi
        assert math.isclose(math.cos(w), math.cos(angle), abs_tol=1e-12)
        assert math.isclose(math.sin(w), math.sin(angle), abs_tol=1e-12)
    assert core.t_wrap_to_pi(-math.pi) == math.pi
    for angle, reference in ((0.1, 6.3), (3.0, -3.0), (-3.0, 3.0), (0.5, 0.4), (1.0, -12.0)):
        u = core.t_unwrap_near(angle, reference)
        assert abs(u - reference) <= math.pi + 1e-12
        assert math.isclose(math.remainder(u - angle, 2 * math.pi), 0.0, abs_tol=1e-12)


def _rotation_error(core, desired: np.ndarray, current: np.ndarray, *, pose_layout: bool = False) -> tuple:
    """The C rotation error; with pose_layout both rotations sit in 4 x 4 poses."""
    if pose_layout:
        rd, r = np.eye(4), np.eye(4)
        rd[:3, :3], r[:3, :3] = desired, current
        ld = 4
    else:
        rd, r, ld = desired, current, 3
    e = (_D * 3)()
    angle = core.t_rotation_error(_col(rd), ld, _col(r), ld, e)
    return np.array(e[:]), angle


def test_rotation_error_is_scipys_rotation_vector_over_all_angles(core):
    """Against scipy.spatial.transform (not our code): Rd R^T as a rotation
    vector, from 1e-9 rad to within 1e-9 of pi, in both storage layouts."""
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(7)
    angles = [1e-9, 1e-6, 1e-3, 0.5, 1.0, 2.0, 3.0, math.pi - 1e-3, math.pi - 1e-6, math.pi - 1e-9]
    for angle in angles:
        for trial in range(20):
            axis = rng.normal(size=3)
            axis /= np.linalg.norm(axis)
            current = Rotation.random(random_state=int(rng.integers(1 << 31))).as_matrix()
            desired = Rotation.from_rotvec(angle * axis).as_matrix() @ current
            e, got = _rotation_error(core, desired, current, pose_layout=bool(trial % 2))
            want = Rotation.from_matrix(desired @ current.T).as_rotvec()
            if math.pi - angle < 1e-5 and float(e @ want) < 0.0:
                want = -want  # near pi the axis sign of scipy and ours may differ: both are exact
            assert got == pytest.approx(angle, rel=1e-9, abs=1e-14)
            assert np.allclose(e, want, atol=1e-14, rtol=1e-9), (angle, e, want)
            # exp([e]x) R = Rd: the defining property, whatever the sign at pi
            assert np.allclose(Rotation.from_rotvec(e).as_matrix() @ current, desired, atol=1e-12)


def test_rotation_error_at_exactly_pi_and_identity(core):
    for axis in np.eye(3):
        half_turn = 2.0 * np.outer(axis, axis) - np.eye(3)  # rotation by pi about axis
        e, angle = _rotation_error(core, half_turn, np.eye(3))
        assert angle == pytest.approx(math.pi, abs=1e-15)
        assert np.allclose(np.abs(e), math.pi * axis, atol=1e-15)
    e, angle = _rotation_error(core, np.eye(3), np.eye(3))
    assert angle == 0.0 and e.tolist() == [0.0, 0.0, 0.0]
    nan = np.full((3, 3), np.nan)
    e, _ = _rotation_error(core, nan, np.eye(3))
    assert not np.isfinite(e).any()


def test_norm_matches_numpy_and_survives_overflow(core):
    rng = np.random.default_rng(8)
    for n in (1, 3, 6):
        v = rng.normal(size=n)
        assert core.t_norm(n, (_D * n)(*v)) == pytest.approx(np.linalg.norm(v), rel=1e-15)
    big = [1e300, -2e300, 3e300]
    assert core.t_norm(3, (_D * 3)(*big)) == pytest.approx(math.sqrt(14.0) * 1e300, rel=1e-15)
    assert math.isinf(core.t_norm(2, (_D * 2)(1.0, math.inf)))
    assert math.isnan(core.t_norm(2, (_D * 2)(1.0, math.nan)))


def test_orthonormality_defect_and_determinant(core):
    from scipy.spatial.transform import Rotation

    rotation = Rotation.from_rotvec([0.3, -1.2, 2.0]).as_matrix()
    det = _D()
    for ld in (3, 4):
        stored = np.eye(ld)
        stored[:3, :3] = rotation
        assert core.t_defect(_col(stored), ld, ctypes.byref(det)) < 1e-15
        assert det.value == pytest.approx(1.0, abs=1e-15)
    skewed = rotation @ np.diag([1.0, 1.0 + 1e-6, 1.0])
    assert core.t_defect(_col(skewed), 3, ctypes.byref(det)) == pytest.approx(2e-6 + 1e-12, rel=1e-6)
    assert det.value == pytest.approx(1.0 + 1e-6, rel=1e-12)
    reflection = rotation @ np.diag([1.0, 1.0, -1.0])
    assert core.t_defect(_col(reflection), 3, ctypes.byref(det)) < 1e-15 and det.value == pytest.approx(-1.0)
    bad = rotation.copy()
    bad[1, 1] = math.nan
    assert math.isnan(core.t_defect(_col(bad), 3, ctypes.byref(det)))
