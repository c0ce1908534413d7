"""Lagrange equations of motion in the trace form (thesis I-52..I-54).

With T_k the homogeneous transform of link k in the reference frame and
H_k its pseudo-inertia matrix (Appendix 3):

    M_ij = sum_{k >= max(i,j)} tr(dT_k/dq_j  H_k  dT_k/dq_i^T)              (I-52)
    h_i  = sum_{k >= i} tr(W_k H_k dT_k/dq_i^T),
           W_k = sum_{j,m} d2T_k/(dq_j dq_m) dq_j dq_m                      (I-53)
    g_i  = -sum_{j >= i} m_j g~^T dT_j/dq_i s^_j                            (I-54)

Cost control (the naive triple sum of I-53 is O(n^4) 4x4 products):
the derivatives dT_k/dq_j are built recursively (dT_k/dq_j = dT_{k-1}/dq_j A_k
for j < k, T_{k-1} dA_k/dq_k for j = k) and W_k, the velocity-product part
of d2T_k/dt2, by the Leibniz recursion

    W_k = W_{k-1} A_k + 2 Tdot_{k-1} dA_k dq_k + T_{k-1} d2A_k dq_k^2,

which equals the double sum of I-53 exactly (a test expands I-53 literally
for the thesis arm and compares). The Christoffel matrix is also taken in
trace form, C_ij = sum_k tr(V_kj H_k dT_k/dq_i^T) with V_kj the time
derivative of dT_k/dq_j (derivation in the code), instead of
differentiating M: a test checks it against the definition from M. Only the top three rows of a derivative
of a homogeneous transform are non-zero, so traces are taken over them.
"""

from __future__ import annotations

import sympy as sp

from ...describe.robot import RobotDescription
from ..fastsym import matmul
from ..kinematics import KinematicModel, acceleration_symbol
from ..simplify import trig_tidy
from .chain import pseudo_inertia
from .model import DynamicModel, assemble, potential_energy


def _trace_product(a: sp.Matrix, h: sp.Matrix, b: sp.Matrix) -> sp.Expr:
    """tr(a h b^T) for 4x4 matrices whose last row is zero (derivatives)."""
    ah = matmul(a[:3, :], h)
    total = sp.Integer(0)
    for r in range(3):
        for c in range(4):
            if ah[r, c] != 0 and b[r, c] != 0:
                total += ah[r, c] * b[r, c]
    return total


def link_pseudo_inertias(desc: RobotDescription) -> list[sp.Matrix]:
    """H_k of every link in its DH frame (III-18 for the thesis arm)."""
    return [
        pseudo_inertia(j.inertial.mass, sp.Matrix(j.inertial.com), j.inertial.inertia_matrix())
        for j in desc.joints
    ]


def derive_lagrange(desc: RobotDescription, kin: KinematicModel, *, simplify: bool | None = None) -> DynamicModel:
    """Equations of motion by the Lagrange trace form.

    Args:
        desc: the robot.
        kin: its kinematics (frames T_k in the reference frame).
        simplify: trigonometric simplification of every entry; default on
            for up to 3 joints (readable thesis-style forms).

    Returns:
        The :class:`DynamicModel` with method ``lagrange``.
    """
    n = desc.dof
    do_simplify = (n <= 3 and desc.exact_geometry) if simplify is None else simplify
    q, dq = kin.q, kin.dq
    ddq = tuple(acceleration_symbol(i + 1) for i in range(n))
    links = [sp.Matrix(link) for link in kin.link]
    d_links = [a.diff(qk) for a, qk in zip(links, q)]
    dd_links = [a.diff(qk, 2) for a, qk in zip(links, q)]
    H = link_pseudo_inertias(desc)
    gravity = sp.Matrix([*desc.gravity, 0])

    frames = [sp.Matrix(f) for f in kin.frames]  # T_0 (base) .. T_n
    zero = sp.zeros(4, 4)
    U: list[list[sp.Matrix]] = []  # U[k][j] = dT_{k+1}/dq_{j+1}
    V: list[list[sp.Matrix]] = []  # V[k][j] = d/dt U[k][j]
    Tdot = [zero]  # Tdot[k] for frame k (0 = base)
    W = [zero]
    for k in range(n):
        a_dot = d_links[k] * dq[k]
        row = [matmul(U[k - 1][j], links[k]) for j in range(k)] if k > 0 else []
        row.append(matmul(frames[k], d_links[k]))
        rate = [matmul(V[k - 1][j], links[k]) + matmul(U[k - 1][j], a_dot) for j in range(k)] if k > 0 else []
        rate.append(matmul(Tdot[k], d_links[k]) + matmul(frames[k], dd_links[k]) * dq[k])
        U.append(row)
        V.append(rate)
        Tdot.append(matmul(Tdot[k], links[k]) + matmul(frames[k], a_dot))
        W.append(matmul(W[k], links[k]) + matmul(2 * Tdot[k], a_dot) + matmul(frames[k], dd_links[k]) * dq[k] ** 2)

    generators = [*desc.parameter_symbols, *dq]
    tidy = (lambda e: trig_tidy(e, generators)) if do_simplify else (lambda e: e)
    M = sp.zeros(n, n)
    for i in range(n):
        for j in range(i, n):
            value = sum((_trace_product(U[k][j], H[k], U[k][i]) for k in range(j, n)), sp.Integer(0))
            M[i, j] = M[j, i] = tidy(value)
    h = sp.Matrix([
        tidy(sum((_trace_product(W[k + 1], H[k], U[k][i]) for k in range(i, n)), sp.Integer(0)))
        for i in range(n)
    ])
    g = sp.zeros(n, 1)
    for i in range(n):
        total = sp.Integer(0)
        for j in range(i, n):
            com = sp.Matrix([*desc.joints[j].inertial.com, 1])
            total += -desc.joints[j].inertial.mass * matmul(matmul(gravity.T, U[j][i]), com)[0, 0]
        g[i, 0] = tidy(total)

    kinetic = sum(
        (_trace_product(Tdot[k + 1], H[k], Tdot[k + 1]) for k in range(n)), sp.Integer(0)
    ) / 2
    potential = potential_energy(desc, frames)
    # Christoffel matrix in trace form: with M_ij = sum_l tr(U_lj H_l U_li^T),
    # Gamma_i,jk = 1/2 (d_k M_ij + d_j M_ik - d_i M_jk) = sum_l tr(U_ljk H_l U_li^T)
    # (the other terms cancel pairwise), so C_ij = sum_l tr(V_lj H_l U_li^T)
    # with V_lj = d/dt dT_l/dq_j: no derivative of M's expressions needed.
    C = sp.zeros(n, n)
    for i in range(n):
        for j in range(n):
            C[i, j] = sum((_trace_product(V[k][j], H[k], U[k][i]) for k in range(max(i, j), n)), sp.Integer(0))
    if do_simplify:
        C = C.applyfunc(tidy)
        kinetic, potential = tidy(kinetic), tidy(potential)
    return assemble(desc, "lagrange", q, dq, ddq, M=M, h=h, C=C, g=g, kinetic=kinetic, potential=potential)
