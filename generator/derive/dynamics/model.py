"""The dynamic model record shared by both formulations, and the parts of
it that do not depend on the formulation (drives, friction, Christoffel).

Equation of motion (thesis I-51, I-71, I-75)::

    tau = (M(q) + Gr^2 Ma) ddq + h(q, dq) + g(q) + (V + Gr^2 Va) dq + tau_c(dq)

with M the rigid-body mass matrix, h the Coriolis/centrifugal vector, g the
gravity vector, Gr^2 Ma the reflected rotor inertia ("armature"), V + Gr^2 Va
the joint plus reflected rotor viscous damping, and tau_c the Coulomb
friction (separate levels for positive and negative velocity).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

from ...describe.robot import RobotDescription
from ..fastsym import matmul


@dataclass(frozen=True)
class DynamicModel:
    """Equations of motion of a serial chain (one formulation).

    Attributes:
        method: ``lagrange`` or ``newton-euler``.
        q, dq, ddq: ordered joint symbols.
        M: rigid-body mass matrix, (n, n).
        h: Coriolis and centrifugal vector h(q, dq), (n, 1).
        C: Christoffel Coriolis matrix, C(q, dq) dq = h, (n, n).
        g: gravity vector g(q), (n, 1).
        armature: reflected rotor inertia Gr^2 Ma per joint, (n, 1).
        viscous: viscous coefficient V + Gr^2 Va per joint, (n, 1).
        coulomb: Coulomb friction torque tau_c(dq), (n, 1).
        kinetic: kinetic energy of the links (rotors excluded), scalar.
        potential: gravitational potential energy, scalar.
    """

    method: str
    q: tuple[sp.Symbol, ...]
    dq: tuple[sp.Symbol, ...]
    ddq: tuple[sp.Symbol, ...]
    M: sp.ImmutableMatrix
    h: sp.ImmutableMatrix
    C: sp.ImmutableMatrix
    g: sp.ImmutableMatrix
    armature: sp.ImmutableMatrix
    viscous: sp.ImmutableMatrix
    coulomb: sp.ImmutableMatrix
    kinetic: sp.Expr
    potential: sp.Expr

    @property
    def dof(self) -> int:
        return len(self.q)

    @property
    def mass_matrix(self) -> sp.Matrix:
        """M(q) + diag(Gr^2 Ma): the mass matrix the joint torques see."""
        return sp.Matrix(self.M) + sp.diag(*list(self.armature))

    @property
    def friction(self) -> sp.Matrix:
        """Joint friction torque (V + Gr^2 Va) dq + tau_c(dq)."""
        return sp.Matrix([v * d for v, d in zip(self.viscous, self.dq)]) + sp.Matrix(self.coulomb)

    @property
    def inverse_dynamics(self) -> sp.Matrix:
        """tau(q, dq, ddq) of I-75 (drives and friction included)."""
        return matmul(self.mass_matrix, sp.Matrix(self.ddq)) + sp.Matrix(self.h) + sp.Matrix(self.g) + self.friction

    @property
    def rigid_inverse_dynamics(self) -> sp.Matrix:
        """tau = M ddq + h + g of the links alone (I-51), as Pinocchio's RNEA."""
        return matmul(sp.Matrix(self.M), sp.Matrix(self.ddq)) + sp.Matrix(self.h) + sp.Matrix(self.g)


def assemble(
    desc: RobotDescription,
    method: str,
    q: Sequence[sp.Symbol],
    dq: Sequence[sp.Symbol],
    ddq: Sequence[sp.Symbol],
    *,
    M: sp.Matrix,
    h: sp.Matrix,
    C: sp.Matrix,
    g: sp.Matrix,
    kinetic: sp.Expr,
    potential: sp.Expr,
) -> DynamicModel:
    """The record of one formulation: its rigid-body terms plus the drive and
    friction terms, which do not depend on the formulation."""
    armature, viscous = drive_terms(desc)
    return DynamicModel(
        method=method, q=tuple(q), dq=tuple(dq), ddq=tuple(ddq),
        M=sp.ImmutableMatrix(M), h=sp.ImmutableMatrix(h), C=sp.ImmutableMatrix(C),
        g=sp.ImmutableMatrix(g), armature=sp.ImmutableMatrix(armature),
        viscous=sp.ImmutableMatrix(viscous), coulomb=sp.ImmutableMatrix(coulomb_terms(desc, dq)),
        kinetic=kinetic, potential=potential,
    )


def potential_energy(desc: RobotDescription, frames: Sequence[sp.MatrixBase]) -> sp.Expr:
    """V = -sum_k m_k g~^T (R T_k s^_k), with frames[k] = R T_k (k = 0 the base)."""
    gravity = sp.Matrix([*desc.gravity, 0])
    total = sp.Integer(0)
    for k, joint in enumerate(desc.joints):
        com = sp.Matrix([*joint.inertial.com, 1])
        total += -joint.inertial.mass * matmul(matmul(gravity.T, sp.Matrix(frames[k + 1])), com)[0, 0]
    return total


def drive_terms(desc: RobotDescription) -> tuple[sp.Matrix, sp.Matrix]:
    """Reflected rotor inertia Gr^2 Ma and total viscous coefficient V + Gr^2 Va."""
    armature, viscous = [], []
    for joint in desc.joints:
        drive = joint.drive
        if drive is None:
            armature.append(sp.Integer(0))
            viscous.append(joint.friction.viscous)
        else:
            ratio2 = drive.gear_ratio**2
            armature.append(ratio2 * drive.rotor_inertia)
            viscous.append(joint.friction.viscous + ratio2 * drive.rotor_damping)
    return sp.Matrix(armature), sp.Matrix(viscous)


def coulomb_terms(desc: RobotDescription, dq: Sequence[sp.Symbol]) -> sp.Matrix:
    """Coulomb friction: +c_plus for dq > 0, -c_minus for dq < 0, 0 at rest."""
    terms = []
    for joint, rate in zip(desc.joints, dq):
        plus, minus = joint.friction.coulomb_positive, joint.friction.coulomb_negative
        if plus == 0 and minus == 0:
            terms.append(sp.Integer(0))
            continue
        sign = sp.sign(rate)
        # (c+ + c-)/2 sign + (c+ - c-)/2 sign^2 is c+ for sign 1, -c- for sign -1, 0 for 0
        terms.append((plus + minus) / 2 * sign + (plus - minus) / 2 * sign**2)
    return sp.Matrix(terms)


def christoffel_matrix(M: sp.Matrix, q: Sequence[sp.Symbol], dq: Sequence[sp.Symbol]) -> sp.Matrix:
    """Coriolis matrix from the Christoffel symbols of the first kind:
    C_ij = sum_k 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) dq_k.

    Then C dq = h and dM/dt - 2C is skew-symmetric.
    """
    n = len(q)
    dM = [sp.Matrix(M).diff(qk) for qk in q]  # dM[k][i, j] = dM_ij/dq_k
    C = sp.zeros(n, n)
    for i in range(n):
        for j in range(n):
            total = sp.Integer(0)
            for k in range(n):
                total += (dM[k][i, j] + dM[j][i, k] - dM[i][j, k]) * dq[k]
            C[i, j] = total / 2
    return C
