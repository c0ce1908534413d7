"""Geometry shared by the dynamic formulations.

``joint_frames`` rewrites any DH chain, modified or standard, as a chain of
*joint frames* whose z axis is the joint axis and whose origin lies on it:

    J_i = J_{i-1} * P_i * Z_i(q_i),   Z_i = Tz(d_i) Rz(theta_i)

where P_i is constant. Link i's body (DH) frame is J_i * F_i with constant
F_i. For the modified convention P_i = Tx(a_{i-1}) Rx(alpha_{i-1}) and
F_i = I (the thesis' form, I-10); for the standard one P_1 = I,
P_i = Tx(a_{i-1}) Rx(alpha_{i-1}) of the previous row, F_i = Tx(a_i) Rx(alpha_i).
For the origin (URDF) form, joint i is O_i Rot(a_i, q_i) = (O_i A_i) Rz(q_i) A_i^T
with a constant rotation A_i taking z onto the axis a_i: P_i = F_{i-1} O_i A_i and
F_i = A_i^T (the URDF link frame). The base transform is folded into P_1. This is exactly the structure of the
thesis' Newton-Euler recursion (I-55..I-63), and also that of Pinocchio's
joint placements.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...describe.robot import Joint, RobotDescription, joint_symbol
from ..kinematics import rot_x, rot_z, trans


@dataclass(frozen=True)
class JointFrame:
    """One joint of the chain in joint-frame form.

    Attributes:
        type: ``revolute`` or ``prismatic``.
        pre: constant transform P_i from J_{i-1} to the joint's fixed frame.
        motion: Z_i(q_i) = Tz(d_i) Rz(theta_i), the joint motion along/about z.
        post: constant transform F_i from J_i to link i's DH frame.
        mass: link mass.
        com: centre of mass in J_i, (3, 1).
        inertia: inertia tensor about the COM in J_i's axes, (3, 3).
    """

    type: str
    pre: sp.Matrix
    motion: sp.Matrix
    post: sp.Matrix
    mass: sp.Expr
    com: sp.Matrix
    inertia: sp.Matrix


def joint_frames(desc: RobotDescription) -> tuple[JointFrame, ...]:
    """The chain of ``desc`` in joint-frame form (see module docstring)."""
    frames = []
    previous_post = sp.Matrix(desc.base)
    for index, joint in enumerate(desc.joints):
        if desc.convention == "urdf":
            # O_i Rot(a, q) = (O_i A) Rz(q) A^T with A taking z onto the axis a
            align = axis_alignment(joint.placement.axis)
            q = joint_symbol(index + 1)
            motion = rot_z(q) if joint.type == "revolute" else trans(0, 0, q)
            pre = previous_post * sp.Matrix(joint.placement.origin()) * align
            post = align.T
            previous_post = post
            frames.append(_frame(joint, pre, motion, post))
            continue
        row = joint.dh
        motion = trans(0, 0, row.d) * rot_z(row.theta)
        if desc.convention == "modified":
            pre = previous_post * trans(row.a, 0, 0) * rot_x(row.alpha)
            post = sp.eye(4)
            previous_post = sp.eye(4)
        else:
            pre = previous_post
            post = trans(row.a, 0, 0) * rot_x(row.alpha)
            previous_post = post
        frames.append(_frame(joint, pre, motion, post))
    return tuple(frames)


def _frame(joint: Joint, pre: sp.Matrix, motion: sp.Matrix, post: sp.Matrix) -> JointFrame:
    """The joint's frame record, its link's inertial data moved from the link frame into J_i."""
    rot = post[:3, :3]
    com = rot * sp.Matrix(joint.inertial.com) + post[:3, 3]
    inertia = rot * joint.inertial.inertia_matrix() * rot.T
    return JointFrame(type=joint.type, pre=pre, motion=motion, post=post,
                      mass=joint.inertial.mass, com=com, inertia=inertia)


def axis_alignment(axis: tuple[sp.Expr, sp.Expr, sp.Expr]) -> sp.Matrix:
    """A rotation A (homogeneous, 4 x 4) with A z = ``axis`` (a unit vector):
    the identity for +z, a half turn about x for -z, else the shortest rotation."""
    x, y, z = axis
    out = sp.eye(4)
    if (x, y) == (0, 0):
        if z != 1:
            out[1, 1] = out[2, 2] = -1
        return out
    v = sp.Matrix([-y, x, 0])  # z cross axis
    skew = sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    out[:3, :3] = sp.eye(3) + skew + skew * skew / (1 + z)
    return out if all(c.is_Rational for c in axis) else out.applyfunc(sp.simplify)


def tool_from_last_joint(desc: RobotDescription, frames: tuple[JointFrame, ...]) -> sp.Matrix:
    """Transform from the last joint frame J_n to the tool frame E."""
    return frames[-1].post * sp.Matrix(desc.tool)


def pseudo_inertia(mass: sp.Expr, com: sp.Matrix, inertia: sp.Matrix) -> sp.Matrix:
    """Pseudo-inertia matrix H = integral of [r; 1][r; 1]^T dm over the link,
    in the link frame (thesis Appendix 3, A3-1..A3-6; III-18).

    Args:
        mass: link mass m.
        com: centre of mass s in the link frame, (3, 1).
        inertia: inertia tensor about the COM in the link frame's axes, (3, 3).

    Returns:
        The symmetric 4x4 matrix [[Sigma_o, m s], [m s^T, m]] where
        Sigma_o = tr(I)/2 * E - I + m s s^T is the second moment about the
        frame origin.
    """
    second_moment = sp.eye(3) * (inertia.trace() / 2) - inertia + mass * com * com.T
    H = sp.zeros(4, 4)
    H[:3, :3] = second_moment
    H[:3, 3] = mass * com
    H[3, :3] = (mass * com).T
    H[3, 3] = mass
    return H
