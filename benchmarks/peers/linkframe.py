"""3-D Newton-Euler in link frames: RNEA, M by RNEA columns, M + LDL^T solve.

The textbook (Luh-Walker-Paul, Craig ch. 6) recursion with 3-vectors only,
every quantity of link i in link i's frame:

* forward, base to tip: angular velocity ``w``, angular acceleration
  ``dw``, linear acceleration ``a`` of the frame origin, then of the COM
  ``ac = a + dw x c + w x (w x c)``, and the link's inertial force
  ``F = m ac`` and moment about the COM ``N = Ic dw + w x (Ic w)``;
* backward, tip to base: ``f = F + sum R_k f_k`` and
  ``n = N + c x F + sum (R_k n_k + p_k x R_k f_k)`` over the children k,
  ``tau = z . n`` (revolute) or ``z . f`` (prismatic), plus
  ``armature * ddq``.

It is backend-generic like ``spatial.py`` (and uses its helpers, which skip
every product with an exact 0 or +-1), so the same code runs on floats
(checked against Pinocchio) and is traced by CasADi, SymForce and SymPy.
Conventions and the chain are ``spatial.py``'s (Pinocchio's): the base
acceleration is ``-gravity``, joints act about / along local z.

The mass matrix has two forms: ``spatial.crba`` (the composite-rigid-body
algorithm, which already works on the 3-D quantities ``mass``, ``m c`` and
the rotational inertia, with the 3-D force transform) and
``crba_columns`` here (column j = RNEA with dq = 0, ddq = e_j, no gravity).
Forward dynamics by ``forward_dynamics``: M and the bias
``rnea(q, dq, 0)``, then the sqrt-free Cholesky (LDL^T) solve, all traced.
"""

from __future__ import annotations

from typing import Callable, Sequence

from . import spatial
from .spatial import (Backend, Chain, Scalar, Vec3, add, cross, dot, m3_tvec, m3_vec, mul, sub,
                      v3_add, v3_scale)

_ZERO: Vec3 = (0.0, 0.0, 0.0)
_Z: Vec3 = (0.0, 0.0, 1.0)


def _z_times(s: Scalar) -> Vec3:
    """s * z."""
    return (0.0, 0.0, s)


def rnea(chain: Chain, backend: Backend, q: Sequence[Scalar], dq: Sequence[Scalar],
         ddq: Sequence[Scalar], gravity: bool = True) -> list[Scalar]:
    """Inverse dynamics tau = M ddq + C dq + g (armature included), in link frames.

    ``gravity=False`` leaves gravity out (for the columns of M).
    """
    spatial._check(chain, q, dq, ddq)
    n = chain.nv
    g = chain.gravity if gravity else _ZERO
    base_a: Vec3 = (spatial.neg(g[0]), spatial.neg(g[1]), spatial.neg(g[2]))
    rots, trans, ws, dws, accs, forces, moments = [], [], [], [], [], [], []
    for i, joint in enumerate(chain.joints):
        r, p = spatial.link_placement(joint, q[i], backend)
        if joint.parent < 0:
            w_p, dw_p, a_p = _ZERO, _ZERO, base_a
        else:
            w_p, dw_p, a_p = ws[joint.parent], dws[joint.parent], accs[joint.parent]
        # origin acceleration, parent frame: a_p + dw_p x p + w_p x (w_p x p); p is R p_child = p
        a_origin = v3_add(v3_add(a_p, cross(dw_p, p)), cross(w_p, cross(w_p, p)))
        w = m3_tvec(r, w_p)
        dw = m3_tvec(r, dw_p)
        a = m3_tvec(r, a_origin)
        if joint.kind == "revolute":
            wz = _z_times(dq[i])
            dw = v3_add(v3_add(dw, _z_times(ddq[i])), cross(w, wz))
            w = v3_add(w, wz)
        else:
            vz = _z_times(dq[i])
            a = v3_add(v3_add(a, _z_times(ddq[i])), v3_scale(2.0, cross(w, vz)))
        c = joint.com
        ac = v3_add(v3_add(a, cross(dw, c)), cross(w, cross(w, c)))
        force = v3_scale(joint.mass, ac)
        moment = v3_add(m3_vec(joint.inertia, dw), cross(w, m3_vec(joint.inertia, w)))
        rots.append(r)
        trans.append(p)
        ws.append(w)
        dws.append(dw)
        accs.append(a)
        forces.append(force)
        moments.append(v3_add(moment, cross(c, force)))  # moment about the frame origin
    tau: list[Scalar] = [0.0] * n
    for i in range(n - 1, -1, -1):
        joint = chain.joints[i]
        along = moments[i] if joint.kind == "revolute" else forces[i]
        tau[i] = add(dot(_Z, along), mul(joint.armature, ddq[i]))
        if joint.parent >= 0:
            rf = m3_vec(rots[i], forces[i])
            parent = joint.parent
            forces[parent] = v3_add(forces[parent], rf)
            moments[parent] = v3_add(moments[parent], v3_add(m3_vec(rots[i], moments[i]),
                                                              cross(trans[i], rf)))
    return tau


def crba_columns(chain: Chain, backend: Backend, q: Sequence[Scalar]) -> list[list[Scalar]]:
    """M(q) column by column: column j = rnea(q, 0, e_j) without gravity (symmetric, full)."""
    n = chain.nv
    zero = [0.0] * n
    columns = [rnea(chain, backend, q, zero, [1.0 if k == j else 0.0 for k in range(n)], gravity=False)
               for j in range(n)]
    m = [[columns[c][r] for c in range(n)] for r in range(n)]
    for r in range(n):  # the traced columns give both triangles; keep one (exact symmetry)
        for c in range(r + 1, n):
            m[r][c] = m[c][r]
    return m


MassForm = Callable[[Chain, Backend, Sequence[Scalar]], list[list[Scalar]]]
MASS_FORMS: dict[str, MassForm] = {"composite": spatial.crba, "columns": crba_columns}
"""The two ways to M(q): the composite-rigid-body algorithm, or RNEA columns."""


def ldl_solve(m: Sequence[Sequence[Scalar]], b: Sequence[Scalar]) -> list[Scalar]:
    """x with M x = b for symmetric positive definite M, by M = L D L^T (no square roots)."""
    n = len(b)
    low = [[0.0] * n for _ in range(n)]
    diag: list[Scalar] = [0.0] * n
    inv: list[Scalar] = [0.0] * n
    for j in range(n):
        d = m[j][j]
        for k in range(j):
            d = sub(d, mul(mul(low[j][k], low[j][k]), diag[k]))
        diag[j] = d
        inv[j] = 1.0 / d
        for i in range(j + 1, n):
            s = m[i][j]
            for k in range(j):
                s = sub(s, mul(mul(low[i][k], low[j][k]), diag[k]))
            low[i][j] = mul(s, inv[j])
    y = list(b)
    for i in range(n):
        for k in range(i):
            y[i] = sub(y[i], mul(low[i][k], y[k]))
    x = [mul(y[i], inv[i]) for i in range(n)]
    for i in range(n - 1, -1, -1):
        for k in range(i + 1, n):
            x[i] = sub(x[i], mul(low[k][i], x[k]))
    return x


def forward_dynamics(chain: Chain, backend: Backend, q: Sequence[Scalar], dq: Sequence[Scalar],
                     tau: Sequence[Scalar], mass_form: str = "composite") -> list[Scalar]:
    """ddq = M^-1 (tau - rnea(q, dq, 0)), M by ``MASS_FORMS[mass_form]``, LDL^T solve."""
    m = MASS_FORMS[mass_form](chain, backend, q)
    bias = rnea(chain, backend, q, dq, [0.0] * chain.nv)
    return ldl_solve(m, [sub(t, b) for t, b in zip(tau, bias)])


FORMS = ("spatial", "3d")
"""The recursions a peer is traced from: ``spatial`` (``spatial.py``'s RNEA,
CRBA, ABA) or ``3d`` (link-frame RNEA, the composite CRBA, M + LDL^T).
On the benchmark robots the composite CRBA needs fewer operations than the
RNEA columns (CasADi SX, cse: 48/318/538 against 78/470/1341 for enp3dof,
puma560, panda), and M + LDL^T fewer than the spatial ABA (217/947/1647
against 353/1731/2312), so ``3d`` uses those."""

FORM_LABELS = {
    "spatial": {"rnea": "spatial RNEA", "crba": "CRBA", "aba": "spatial ABA"},
    "3d": {"rnea": "3-D link-frame RNEA", "crba": "CRBA", "aba": "CRBA M + 3-D RNEA bias, LDL^T solve"},
}
"""What each form computes, per function (for the results table)."""


def algorithm(form: str, function: str) -> Callable[..., list]:
    """The recursion of ``function`` ('rnea', 'crba', 'aba') in ``form``.

    rnea/aba take ``(chain, backend, q, dq, x)``, crba ``(chain, backend, q)``.
    """
    if form not in FORMS:
        raise ValueError(f"unknown form {form!r}; expected one of {FORMS}")
    if function == "crba":
        return spatial.crba
    if form == "spatial":
        return {"rnea": spatial.rnea, "aba": spatial.aba}[function]
    return {"rnea": rnea, "aba": forward_dynamics}[function]
