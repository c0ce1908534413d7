"""Mass matrix by the composite rigid body algorithm (Featherstone's CRBA),
symbolically, on the joint frames of :mod:`.chain`.

The n unit-acceleration Newton-Euler passes that define M in
:func:`.newton_euler.derive_newton_euler` repeat the whole forward
recursion per column; the CRBA computes, from tip to base, the composite
body of links i..n (mass, first moment, inertia about the origin of joint
frame i), then each column from the composite's response to a unit
acceleration of joint i carried down to the base. Its expressions are far
smaller after CSE (PUMA 560: about half the operations), and it is exactly
the same M (the code-generation tests compare it with the model's M).

Composite of links i..n in joint frame J_i, about its origin:

    m_i = m_i + m_{i+1},   h_i = m_i s_i + m_{i+1} p + R h_{i+1}
    I_i = I_i - m_i S(s_i)^2 + R I_{i+1} R^T - m_{i+1} S(p)^2 - S(p) S(R h_{i+1}) - S(R h_{i+1}) S(p)

with (R, p) = pose of J_{i+1} in J_i and S(.) the cross-product matrix.
A unit acceleration of joint i exerts on the composite the moment and force
(I_i e_z, e_z x h_i) (revolute) or (h_i x e_z, m_i e_z) (prismatic); moved
to J_j (n <- R n + p x R f, f <- R f), their joint-axis component is M_ji.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

from ..fastsym import cross, matmul
from .chain import JointFrame
from .newton_euler import E_Z


@dataclass(frozen=True)
class Composite:
    """A composite rigid body in one joint frame."""

    mass: sp.Expr
    moment: sp.Matrix  # first moment m * c, (3, 1)
    inertia: sp.Matrix  # about the frame origin, (3, 3)


def _skew_square_term(a: sp.Matrix, b: sp.Matrix) -> sp.Matrix:
    """S(a) S(b) = b a^T - (a . b) E, without building S."""
    dot = sum((x * y for x, y in zip(a, b)), sp.S.Zero)
    return matmul(b, a.T) - dot * sp.eye(3)


def _mirror(matrix: sp.Matrix) -> sp.Matrix:
    """The symmetric matrix with ``matrix``'s upper triangle: the lower
    entries are then the same expressions, so CSE computes each once."""
    return sp.Matrix(3, 3, lambda i, j: matrix[min(i, j), max(i, j)])


def _body(frame: JointFrame) -> Composite:
    s = frame.com
    return Composite(frame.mass, frame.mass * s, _mirror(frame.inertia - frame.mass * _skew_square_term(s, s)))


def _carry(child: Composite, rotation: sp.Matrix, offset: sp.Matrix) -> Composite:
    """``child`` expressed in its parent's frame and about its origin."""
    moment = matmul(rotation, child.moment)
    inertia = (matmul(matmul(rotation, child.inertia), rotation.T)
               - child.mass * _skew_square_term(offset, offset)
               - _skew_square_term(offset, moment) - _skew_square_term(moment, offset))
    return Composite(child.mass, child.mass * offset + moment, _mirror(inertia))


def _add(a: Composite, b: Composite) -> Composite:
    return Composite(a.mass + b.mass, a.moment + b.moment, a.inertia + b.inertia)


def crba_mass_matrix(frames: Sequence[JointFrame], armature: Sequence[sp.Expr] | None = None,
                     bodies: Sequence[Composite] | None = None) -> sp.Matrix:
    """M(q) (+ reflected rotor inertia on the diagonal) by the CRBA.

    ``bodies`` replaces the links' inertial data of ``frames`` (each link's
    mass, first moment and inertia about its joint frame's origin): the
    base-parameter form of :mod:`.base_form`."""
    n = len(frames)
    poses = [matmul(f.pre, f.motion) for f in frames]
    rotations = [T[:3, :3] for T in poses]
    offsets = [T[:3, 3] for T in poses]
    composites: list[Composite] = ([_body(f) for f in frames] if bodies is None
                                   else [Composite(b.mass, b.moment, _mirror(b.inertia)) for b in bodies])
    for i in range(n - 2, -1, -1):
        composites[i] = _add(composites[i], _carry(composites[i + 1], rotations[i + 1], offsets[i + 1]))
    M = sp.zeros(n, n)
    for i, (frame, body) in enumerate(zip(frames, composites)):
        if frame.type == "revolute":
            moment, force = body.inertia[:, 2], cross(E_Z, body.moment)
        else:
            moment, force = cross(body.moment, E_Z), body.mass * E_Z
        M[i, i] = (moment if frame.type == "revolute" else force)[2]
        for j in range(i - 1, -1, -1):
            force_j = matmul(rotations[j + 1], force)
            moment = matmul(rotations[j + 1], moment) + cross(offsets[j + 1], force_j)
            force = force_j
            M[j, i] = M[i, j] = (moment if frames[j].type == "revolute" else force)[2]
    if armature is not None:
        for i, a in enumerate(armature):
            M[i, i] += a
    return M
