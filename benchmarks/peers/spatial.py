"""Backend-generic rigid-body recursions: RNEA, CRBA and ABA.

One implementation, three uses: it runs on plain Python floats (checked
against Pinocchio), and it is traced with ``casadi.SX`` and with SymForce
symbols to generate code. Any scalar type that supports ``+ - * /`` and
unary ``-`` works; the backend supplies ``sin`` and ``cos``.

Conventions are Pinocchio's (Featherstone's algorithms in local joint
frames):

* a spatial motion is ``(linear, angular)``, a spatial force is
  ``(force, moment)``, both as pairs of 3-tuples;
* a placement ``(R, p)`` maps child coordinates to parent coordinates,
  ``x_parent = R x_child + p``; the joint frame of body i relative to its
  parent is ``placement_i * joint_motion(q_i)``;
* joints turn about (revolute) or slide along (prismatic) their local z;
* gravity enters as the base acceleration ``a_0 = -gravity``;
* ``armature`` (reflected rotor inertia) is added to the diagonal of M, to
  ``tau`` in RNEA as ``armature * ddq``, and to ``D_i`` in ABA.

Vectors and matrices are tuples of scalars. The helpers below fold
constants and skip every product with an exact ``0.0`` (and with ``1.0`` or
``-1.0``), so a symbolic trace contains no operation on a structural zero:
the model's constant sparsity (``cos(pi/2) = 0`` in DH placements, unit
motion subspaces, zero COM entries) is exploited by construction. Exact
zeros only arise from constants, so entries of the chain with
``|x| < 1e-14`` must be stored as ``0.0`` (``chain_from_json`` and the
extraction from a ``pin.Model`` do that).

This module imports only the standard library: it also runs in a separate
virtual environment that has neither NumPy nor Pinocchio.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any, Callable, Sequence

Scalar = Any
"""A float, a ``casadi.SX`` element or a SymForce/SymEngine expression."""

Vec3 = tuple[Scalar, Scalar, Scalar]
Mat3 = tuple[Vec3, Vec3, Vec3]
"""A 3x3 matrix as a tuple of rows."""

Spatial = tuple[Vec3, Vec3]
"""A spatial motion (linear, angular) or force (force, moment)."""

Mat6 = tuple[tuple[Scalar, ...], ...]
"""A 6x6 matrix as a tuple of rows, acting on (linear, angular) stacks."""

Placement = tuple[Mat3, Vec3]
"""A rigid transform (R, p): x_parent = R x_child + p."""

ZERO_TOLERANCE = 1e-14
"""Chain entries below this magnitude are taken as exact zeros."""


# ---------------------------------------------------------------- backends


@dataclass(frozen=True)
class Backend:
    """The transcendental functions of a scalar type."""

    name: str
    sin: Callable[[Scalar], Scalar]
    cos: Callable[[Scalar], Scalar]


FLOAT = Backend("float", math.sin, math.cos)
"""Plain Python floats."""


# ------------------------------------------------------------------- model


@dataclass(frozen=True)
class Joint:
    """One joint and the body it carries, in Pinocchio's terms.

    ``parent`` is the 0-based index of the parent joint, -1 for the base.
    ``rotation``/``translation`` are the constant joint placement in the
    parent's frame; ``com`` and ``inertia`` (about the COM) are expressed in
    this joint's frame.
    """

    parent: int
    kind: str  # "revolute" (about z) or "prismatic" (along z)
    rotation: Mat3
    translation: Vec3
    mass: float
    com: Vec3
    inertia: Mat3
    armature: float


@dataclass(frozen=True)
class Chain:
    """A kinematic tree of 1-DOF z-axis joints, parents before children."""

    name: str
    joints: tuple[Joint, ...]
    gravity: Vec3

    @property
    def nv(self) -> int:
        """Number of degrees of freedom."""
        return len(self.joints)


def clean(x: float) -> float:
    """``float(x)``, with ``|x| < ZERO_TOLERANCE`` replaced by exact 0.0."""
    value = float(x)
    return 0.0 if abs(value) < ZERO_TOLERANCE else value


def _vec(values: Sequence[float]) -> Vec3:
    a, b, c = (clean(v) for v in values)
    return (a, b, c)


def _mat(rows: Sequence[Sequence[float]]) -> Mat3:
    r0, r1, r2 = (_vec(row) for row in rows)
    return (r0, r1, r2)


def make_joint(parent: int, kind: str, rotation: Sequence[Sequence[float]],
               translation: Sequence[float], mass: float, com: Sequence[float],
               inertia: Sequence[Sequence[float]], armature: float) -> Joint:
    """A ``Joint`` with every entry cleaned by ``clean``."""
    if kind not in ("revolute", "prismatic"):
        raise ValueError(f"unsupported joint kind {kind!r}")
    return Joint(parent=int(parent), kind=kind, rotation=_mat(rotation),
                 translation=_vec(translation), mass=clean(mass), com=_vec(com),
                 inertia=_mat(inertia), armature=clean(armature))


def chain_to_json(chain: Chain) -> str:
    """The chain as JSON (floats round-trip exactly)."""
    return json.dumps({
        "name": chain.name,
        "gravity": list(chain.gravity),
        "joints": [{
            "parent": j.parent, "kind": j.kind,
            "rotation": [list(r) for r in j.rotation],
            "translation": list(j.translation), "mass": j.mass, "com": list(j.com),
            "inertia": [list(r) for r in j.inertia], "armature": j.armature,
        } for j in chain.joints],
    }, indent=1)


def chain_from_json(text: str) -> Chain:
    """Inverse of ``chain_to_json``."""
    data = json.loads(text)
    joints = tuple(make_joint(j["parent"], j["kind"], j["rotation"], j["translation"],
                              j["mass"], j["com"], j["inertia"], j["armature"])
                   for j in data["joints"])
    return Chain(name=data["name"], joints=joints, gravity=_vec(data["gravity"]))


# ---------------------------------------------------- scalar helpers


def is_const(x: Scalar) -> bool:
    """True for a Python number (a model constant or a folded one)."""
    return isinstance(x, (int, float))


def is_zero(x: Scalar) -> bool:
    """True only for an exact numeric zero (never for a symbol)."""
    return is_const(x) and x == 0


def neg(a: Scalar) -> Scalar:
    """-a."""
    return -a


def add(a: Scalar, b: Scalar) -> Scalar:
    """a + b, skipping exact zeros and folding constants."""
    if is_zero(a):
        return b
    if is_zero(b):
        return a
    return a + b


def sub(a: Scalar, b: Scalar) -> Scalar:
    """a - b, skipping exact zeros and folding constants."""
    if is_zero(b):
        return a
    if is_zero(a):
        return neg(b)
    return a - b


def mul(a: Scalar, b: Scalar) -> Scalar:
    """a * b; 0.0 if either is an exact zero, no product for +-1."""
    if is_zero(a) or is_zero(b):
        return 0.0
    if is_const(a):
        if a == 1:
            return b
        if a == -1:
            return neg(b)
    if is_const(b):
        if b == 1:
            return a
        if b == -1:
            return neg(a)
    return a * b


def total(terms: Sequence[Scalar]) -> Scalar:
    """The sum of terms, skipping exact zeros (0.0 for none)."""
    result: Scalar = 0.0
    for term in terms:
        result = add(result, term)
    return result


def dot(a: Sequence[Scalar], b: Sequence[Scalar]) -> Scalar:
    """Inner product of two equal-length sequences."""
    return total([mul(x, y) for x, y in zip(a, b)])


# ---------------------------------------------------- 3-vectors, 3x3


def v3_add(a: Vec3, b: Vec3) -> Vec3:
    """a + b."""
    return (add(a[0], b[0]), add(a[1], b[1]), add(a[2], b[2]))


def v3_sub(a: Vec3, b: Vec3) -> Vec3:
    """a - b."""
    return (sub(a[0], b[0]), sub(a[1], b[1]), sub(a[2], b[2]))


def v3_scale(s: Scalar, a: Vec3) -> Vec3:
    """s * a."""
    return (mul(s, a[0]), mul(s, a[1]), mul(s, a[2]))


def cross(a: Vec3, b: Vec3) -> Vec3:
    """a x b."""
    return (sub(mul(a[1], b[2]), mul(a[2], b[1])),
            sub(mul(a[2], b[0]), mul(a[0], b[2])),
            sub(mul(a[0], b[1]), mul(a[1], b[0])))


def m3_vec(m: Mat3, v: Vec3) -> Vec3:
    """m v."""
    return (dot(m[0], v), dot(m[1], v), dot(m[2], v))


def m3_tvec(m: Mat3, v: Vec3) -> Vec3:
    """m^T v."""
    return tuple(total([mul(m[r][c], v[r]) for r in range(3)]) for c in range(3))  # type: ignore[return-value]


def m3_transpose(m: Mat3) -> Mat3:
    """m^T."""
    return ((m[0][0], m[1][0], m[2][0]), (m[0][1], m[1][1], m[2][1]),
            (m[0][2], m[1][2], m[2][2]))


def m3_mul(a: Mat3, b: Mat3) -> Mat3:
    """a b."""
    bt = m3_transpose(b)
    return tuple(tuple(dot(a[r], bt[c]) for c in range(3)) for r in range(3))  # type: ignore[return-value]


def m3_add(a: Mat3, b: Mat3) -> Mat3:
    """a + b."""
    return (v3_add(a[0], b[0]), v3_add(a[1], b[1]), v3_add(a[2], b[2]))


def m3_outer_sym(a: Vec3, b: Vec3) -> Mat3:
    """a b^T + b a^T."""
    return tuple(tuple(add(mul(a[r], b[c]), mul(b[r], a[c])) for c in range(3))  # type: ignore[return-value]
                 for r in range(3))


def m3_sub_diag(m: Mat3, s: Scalar) -> Mat3:
    """m - s I."""
    return tuple(tuple(sub(m[r][c], s) if r == c else m[r][c] for c in range(3))  # type: ignore[return-value]
                 for r in range(3))


def skew(a: Vec3) -> Mat3:
    """The matrix S(a) with S(a) b = a x b."""
    return ((0.0, neg(a[2]), a[1]), (a[2], 0.0, neg(a[0])), (neg(a[1]), a[0], 0.0))


# ---------------------------------------------------- placements


def joint_transform(kind: str, q: Scalar, backend: Backend) -> Placement:
    """The joint's own motion: Rz(q) (revolute) or a z translation (prismatic)."""
    if kind == "revolute":
        c, s = backend.cos(q), backend.sin(q)
        return (((c, neg(s), 0.0), (s, c, 0.0), (0.0, 0.0, 1.0)), (0.0, 0.0, 0.0))
    return (((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)), (0.0, 0.0, q))


def compose(a: Placement, b: Placement) -> Placement:
    """a * b: (Ra Rb, pa + Ra pb)."""
    return (m3_mul(a[0], b[0]), v3_add(a[1], m3_vec(a[0], b[1])))


def link_placement(joint: Joint, q: Scalar, backend: Backend) -> Placement:
    """Body i's frame in its parent's: placement_i * joint_motion(q_i)."""
    return compose((joint.rotation, joint.translation), joint_transform(joint.kind, q, backend))


def motion_subspace(kind: str) -> Spatial:
    """S: angular z (revolute) or linear z (prismatic), as constants."""
    if kind == "revolute":
        return ((0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    return ((0.0, 0.0, 1.0), (0.0, 0.0, 0.0))


# ---------------------------------------------------- spatial algebra


def sp_add(a: Spatial, b: Spatial) -> Spatial:
    """a + b."""
    return (v3_add(a[0], b[0]), v3_add(a[1], b[1]))


def sp_scale(s: Scalar, a: Spatial) -> Spatial:
    """s * a."""
    return (v3_scale(s, a[0]), v3_scale(s, a[1]))


def sp_dot(a: Spatial, b: Spatial) -> Scalar:
    """<a, b> over the six components (e.g. S^T f)."""
    return add(dot(a[0], b[0]), dot(a[1], b[1]))


def flat(a: Spatial) -> tuple[Scalar, ...]:
    """The six components (linear/force first)."""
    return a[0] + a[1]


def unflat(x: Sequence[Scalar]) -> Spatial:
    """Inverse of ``flat``."""
    return ((x[0], x[1], x[2]), (x[3], x[4], x[5]))


def motion_act_inv(x: Placement, v: Spatial) -> Spatial:
    """A parent-frame motion in the child's frame: (R^T (v - p x w), R^T w)."""
    r, p = x
    lin, ang = v
    return (m3_tvec(r, v3_sub(lin, cross(p, ang))), m3_tvec(r, ang))


def force_act(x: Placement, f: Spatial) -> Spatial:
    """A child-frame force in the parent's frame: (R f, R n + p x R f)."""
    r, p = x
    lin = m3_vec(r, f[0])
    return (lin, v3_add(m3_vec(r, f[1]), cross(p, lin)))


def motion_cross(v: Spatial, m: Spatial) -> Spatial:
    """v x m: (w x m_lin + v_lin x m_ang, w x m_ang)."""
    lin, ang = v
    return (v3_add(cross(ang, m[0]), cross(lin, m[1])), cross(ang, m[1]))


def force_cross(v: Spatial, f: Spatial) -> Spatial:
    """v x* f: (w x f, w x n + v_lin x f)."""
    lin, ang = v
    return (cross(ang, f[0]), v3_add(cross(ang, f[1]), cross(lin, f[0])))


# ---------------------------------------------------- rigid inertia


@dataclass(frozen=True)
class Inertia:
    """A rigid (or composite) body inertia about the frame origin.

    ``mass``, first moment ``h = mass * com`` and rotational inertia ``rot``
    about the origin (not the COM).
    """

    mass: Scalar
    h: Vec3
    rot: Mat3


def body_inertia(joint: Joint) -> Inertia:
    """The body's inertia about its joint frame origin (parallel axis)."""
    m, c = joint.mass, joint.com
    h = v3_scale(m, c)
    # I_O = I_c + m (|c|^2 I - c c^T) = I_c - S(c) S(m c)
    shift = m3_mul(skew(c), skew(h))
    rot = tuple(tuple(sub(joint.inertia[r][k], shift[r][k]) for k in range(3))  # type: ignore[misc]
                for r in range(3))
    return Inertia(m, h, rot)  # type: ignore[arg-type]


def inertia_apply(inertia: Inertia, v: Spatial) -> Spatial:
    """I v: (m v_lin - h x w, I_O w + h x v_lin)."""
    lin, ang = v
    return (v3_sub(v3_scale(inertia.mass, lin), cross(inertia.h, ang)),
            v3_add(m3_vec(inertia.rot, ang), cross(inertia.h, lin)))


def inertia_add(a: Inertia, b: Inertia) -> Inertia:
    """a + b (same frame)."""
    return Inertia(add(a.mass, b.mass), v3_add(a.h, b.h), m3_add(a.rot, b.rot))


def inertia_act(x: Placement, inertia: Inertia) -> Inertia:
    """A child-frame inertia in the parent's frame.

    Rotate (h_r = R h, I_r = R I R^T), then move the origin by p:
    I' = I_r - S(h_r) S(p) - S(p) S(h_r + m p)
       = I_r + (h_r . p + p . h') I - (p h_r^T + h' p^T), h' = h_r + m p.
    """
    r, p = x
    m = inertia.mass
    h_r = m3_vec(r, inertia.h)
    rot_r = m3_mul(m3_mul(r, inertia.rot), m3_transpose(r))
    h_new = v3_add(h_r, v3_scale(m, p))
    # p h_r^T + h' p^T = (p h_r^T + h_r p^T) + m p p^T, symmetric
    outer = m3_add(m3_outer_sym(p, h_r), tuple(tuple(mul(m, mul(p[a], p[b])) for b in range(3))  # type: ignore[arg-type]
                                            for a in range(3)))
    diag = add(mul(2.0, dot(h_r, p)), mul(m, dot(p, p)))
    rot = m3_sub_diag(tuple(tuple(sub(rot_r[a][b], outer[a][b]) for b in range(3))  # type: ignore[arg-type]
                            for a in range(3)), neg(diag))
    return Inertia(m, h_new, rot)


def inertia_matrix(inertia: Inertia) -> Mat6:
    """The 6x6 matrix [[m I, -S(h)], [S(h), I_O]] (linear first)."""
    m, s = inertia.mass, skew(inertia.h)
    rows = []
    for r in range(3):
        rows.append(tuple(m if c == r else 0.0 for c in range(3)) + tuple(neg(s[r][c]) for c in range(3)))
    for r in range(3):
        rows.append(tuple(s[r]) + tuple(inertia.rot[r]))
    return tuple(rows)


# ---------------------------------------------------- 6x6 helpers


def m6_vec(m: Mat6, v: Spatial) -> Spatial:
    """m v for a 6x6 matrix and a spatial vector."""
    x = flat(v)
    return unflat([dot(row, x) for row in m])


def m6_add(a: Mat6, b: Mat6) -> Mat6:
    """a + b."""
    return tuple(tuple(add(x, y) for x, y in zip(ra, rb)) for ra, rb in zip(a, b))


def m6_sub_outer(a: Mat6, u: Spatial, w: Spatial, s: Scalar) -> Mat6:
    """a - s u w^T."""
    uf, wf = flat(u), flat(w)
    return tuple(tuple(sub(a[r][c], mul(s, mul(uf[r], wf[c]))) for c in range(6)) for r in range(6))


def m6_act(x: Placement, a: Mat6) -> Mat6:
    """A child-frame (articulated) inertia in the parent frame: X^T a X.

    X is the motion transform parent -> child (``motion_act_inv``); X^T is
    ``force_act``. With C = X^T a (``force_act`` of a's columns), X^T a X
    = (X^T C^T)^T, i.e. ``force_act`` of C's rows; the result is symmetric,
    so those vectors are its rows.
    """
    columns = [force_act(x, unflat([a[r][c] for r in range(6)])) for c in range(6)]
    c_rows = [[flat(columns[c])[r] for c in range(6)] for r in range(6)]
    return tuple(flat(force_act(x, unflat(row))) for row in c_rows)


# ---------------------------------------------------- the algorithms


def _check(chain: Chain, *vectors: Sequence[Scalar]) -> None:
    for v in vectors:
        if len(v) != chain.nv:
            raise ValueError(f"expected {chain.nv} values, got {len(v)}")
    for i, joint in enumerate(chain.joints):
        if not -1 <= joint.parent < i:
            raise ValueError("joints must be ordered parents first")


def _base_acceleration(chain: Chain) -> Spatial:
    """a_0 = -gravity (linear part), as in Pinocchio."""
    return ((neg(chain.gravity[0]), neg(chain.gravity[1]), neg(chain.gravity[2])), (0.0, 0.0, 0.0))


_REST: Spatial = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))


def rnea(chain: Chain, backend: Backend, q: Sequence[Scalar], dq: Sequence[Scalar],
         ddq: Sequence[Scalar]) -> list[Scalar]:
    """Inverse dynamics tau = M(q) ddq + C(q, dq) dq + g(q) (armature included)."""
    _check(chain, q, dq, ddq)
    n = chain.nv
    xs, vs, forces = [], [], []
    base_a = _base_acceleration(chain)
    accs: list[Spatial] = []
    for i, joint in enumerate(chain.joints):
        x = link_placement(joint, q[i], backend)
        s = motion_subspace(joint.kind)
        v_parent = _REST if joint.parent < 0 else vs[joint.parent]
        a_parent = base_a if joint.parent < 0 else accs[joint.parent]
        vj = sp_scale(dq[i], s)
        v = sp_add(motion_act_inv(x, v_parent), vj)
        a = sp_add(sp_add(motion_act_inv(x, a_parent), sp_scale(ddq[i], s)), motion_cross(v, vj))
        inertia = body_inertia(joint)
        f = sp_add(inertia_apply(inertia, a), force_cross(v, inertia_apply(inertia, v)))
        xs.append(x)
        vs.append(v)
        accs.append(a)
        forces.append(f)
    tau: list[Scalar] = [0.0] * n
    for i in range(n - 1, -1, -1):
        joint = chain.joints[i]
        tau[i] = add(sp_dot(motion_subspace(joint.kind), forces[i]), mul(joint.armature, ddq[i]))
        if joint.parent >= 0:
            forces[joint.parent] = sp_add(forces[joint.parent], force_act(xs[i], forces[i]))
    return tau


def crba(chain: Chain, backend: Backend, q: Sequence[Scalar]) -> list[list[Scalar]]:
    """The joint-space inertia matrix M(q), full and symmetric (armature on the diagonal)."""
    _check(chain, q)
    n = chain.nv
    xs = [link_placement(joint, q[i], backend) for i, joint in enumerate(chain.joints)]
    composite = [body_inertia(joint) for joint in chain.joints]
    m: list[list[Scalar]] = [[0.0] * n for _ in range(n)]
    for i in range(n - 1, -1, -1):
        joint = chain.joints[i]
        f = inertia_apply(composite[i], motion_subspace(joint.kind))
        m[i][i] = add(sp_dot(motion_subspace(joint.kind), f), joint.armature)
        j = i
        while chain.joints[j].parent >= 0:
            f = force_act(xs[j], f)
            j = chain.joints[j].parent
            m[j][i] = m[i][j] = sp_dot(motion_subspace(chain.joints[j].kind), f)
        if joint.parent >= 0:
            composite[joint.parent] = inertia_add(composite[joint.parent],
                                                  inertia_act(xs[i], composite[i]))
    return m


def aba(chain: Chain, backend: Backend, q: Sequence[Scalar], dq: Sequence[Scalar],
        tau: Sequence[Scalar]) -> list[Scalar]:
    """Forward dynamics ddq = M(q)^-1 (tau - C(q, dq) dq - g(q)), armature included."""
    _check(chain, q, dq, tau)
    n = chain.nv
    xs, vs, bias_acc, art, bias_force = [], [], [], [], []
    for i, joint in enumerate(chain.joints):
        x = link_placement(joint, q[i], backend)
        vj = sp_scale(dq[i], motion_subspace(joint.kind))
        v_parent = _REST if joint.parent < 0 else vs[joint.parent]
        v = sp_add(motion_act_inv(x, v_parent), vj)
        inertia = body_inertia(joint)
        xs.append(x)
        vs.append(v)
        bias_acc.append(motion_cross(v, vj))
        art.append(inertia_matrix(inertia))
        bias_force.append(force_cross(v, inertia_apply(inertia, v)))
    u_vecs: list[Spatial] = [_REST] * n
    inv_d: list[Scalar] = [0.0] * n
    u_res: list[Scalar] = [0.0] * n
    for i in range(n - 1, -1, -1):
        joint = chain.joints[i]
        s = motion_subspace(joint.kind)
        u_vec = m6_vec(art[i], s)
        d_inv = 1.0 / add(sp_dot(s, u_vec), joint.armature)
        u = sub(tau[i], sp_dot(s, bias_force[i]))
        u_vecs[i], inv_d[i], u_res[i] = u_vec, d_inv, u
        if joint.parent >= 0:
            art_a = m6_sub_outer(art[i], u_vec, u_vec, d_inv)
            pa = sp_add(sp_add(bias_force[i], m6_vec(art_a, bias_acc[i])),
                        sp_scale(mul(u, d_inv), u_vec))
            p = joint.parent
            art[p] = m6_add(art[p], m6_act(xs[i], art_a))
            bias_force[p] = sp_add(bias_force[p], force_act(xs[i], pa))
    ddq: list[Scalar] = [0.0] * n
    accs: list[Spatial] = []
    base_a = _base_acceleration(chain)
    for i, joint in enumerate(chain.joints):
        a_parent = base_a if joint.parent < 0 else accs[joint.parent]
        a = sp_add(motion_act_inv(xs[i], a_parent), bias_acc[i])
        ddq[i] = mul(inv_d[i], sub(u_res[i], sp_dot(u_vecs[i], a)))
        accs.append(sp_add(a, sp_scale(ddq[i], motion_subspace(joint.kind))))
    return ddq
