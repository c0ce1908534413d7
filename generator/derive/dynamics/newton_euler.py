"""Recursive Newton-Euler equations of motion (thesis I-55..I-64).

The recursion runs on the joint frames of :mod:`.chain` (z = joint axis,
origin on the axis), which is the thesis' own setting for the modified DH
convention and a constant re-expression of the link data for the standard
one. All vectors of link i are expressed in its joint frame.

Forward (base to tip), with R = {i-1}R_i and p^ = {i-1}p^_i:

    w_i   = R^T w_{i-1} + e_z dq_i                                   (I-55, R)
    dw_i  = R^T dw_{i-1} + e_z ddq_i + (R^T w_{i-1}) x e_z dq_i       (I-56, R)
    ddp_i = R^T [ddp_{i-1} + dw_{i-1} x p^ + w_{i-1} x (w_{i-1} x p^)]
            (+ 2 (R^T w_{i-1}) x e_z dq_i + e_z ddq_i for prismatic)  (I-57)
    dds_i = ddp_i + dw_i x s_i + w_i x (w_i x s_i)                   (I-58)
    f^_i = m_i dds_i,  n^_i = I_i dw_i + w_i x (I_i w_i)               (I-59, I-60)

Backward (tip to base), with the load (f_load, n_load) exerted by the tool
on its environment, in the tool frame, as boundary condition:

    f_i = R_{i+1} f_{i+1} + f^_i                                      (I-61)
    n_i = R_{i+1} n_{i+1} + n^_i + s_i x f^_i + p^_{i+1} x (R_{i+1} f_{i+1})  (I-62)
    tau_i = e_z . n_i (revolute) or e_z . f_i (prismatic)              (I-63)

Gravity enters as the base acceleration ddp_0 = -g~. Friction (I-64) and
the drives are added by :class:`DynamicModel`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import sympy as sp

from ...describe.robot import RobotDescription
from ..fastsym import cross, is_zero_vector, matmul
from ..kinematics import KinematicModel, acceleration_symbol
from ..simplify import trig_tidy
from .chain import JointFrame, joint_frames, tool_from_last_joint
from .model import DynamicModel, assemble, potential_energy

E_Z = sp.Matrix([0, 0, 1])


@dataclass(frozen=True)
class RecursionResult:
    """Output of one Newton-Euler pass."""

    tau: sp.Matrix
    omega: tuple[sp.Matrix, ...]
    com_velocity: tuple[sp.Matrix, ...]


def _zero_aware_cross(a: sp.Matrix, b: sp.Matrix) -> sp.Matrix:
    if is_zero_vector(a) or is_zero_vector(b):
        return sp.zeros(3, 1)
    return cross(a, b)


@dataclass(frozen=True)
class LinkMotion:
    """The forward recursion's state of link i, in joint frame i.

    Attributes:
        rotation, offset: {i-1}R_i and {i-1}p^_i of the joint's transform.
        omega, domega: angular velocity and acceleration (I-55, I-56).
        ddp: linear acceleration of the frame origin, gravity included (I-57).
        velocity: linear velocity of the frame origin.
    """

    rotation: sp.Matrix
    offset: sp.Matrix
    omega: sp.Matrix
    domega: sp.Matrix
    ddp: sp.Matrix
    velocity: sp.Matrix


def forward_pass(
    frames: Sequence[JointFrame],
    dq: Sequence[sp.Expr],
    ddq: Sequence[sp.Expr],
    gravity: sp.Matrix,
) -> tuple[LinkMotion, ...]:
    """The base-to-tip recursion I-55..I-57 (q enters through the frames'
    motion; zeros in dq, ddq prune terms as they are built)."""
    omega = sp.zeros(3, 1)
    domega = sp.zeros(3, 1)
    ddp = -sp.Matrix(gravity)
    velocity = sp.zeros(3, 1)
    links = []
    for i, frame in enumerate(frames):
        transform = matmul(frame.pre, frame.motion)
        R = transform[:3, :3]
        p_hat = transform[:3, 3]
        Rt = R.T
        omega_in = matmul(Rt, omega)
        carried = matmul(Rt, ddp + _zero_aware_cross(domega, p_hat)
                         + _zero_aware_cross(omega, _zero_aware_cross(omega, p_hat)))
        if frame.type == "revolute":
            new_omega = omega_in + E_Z * dq[i]
            new_domega = matmul(Rt, domega) + E_Z * ddq[i] + _zero_aware_cross(omega_in, E_Z * dq[i])
            new_ddp = carried
            new_velocity = matmul(Rt, velocity + _zero_aware_cross(omega, p_hat))
        else:
            new_omega = omega_in
            new_domega = matmul(Rt, domega)
            new_ddp = carried + 2 * _zero_aware_cross(omega_in, E_Z * dq[i]) + E_Z * ddq[i]
            new_velocity = matmul(Rt, velocity + _zero_aware_cross(omega, p_hat)) + E_Z * dq[i]
        omega, domega, ddp, velocity = new_omega, new_domega, new_ddp, new_velocity
        links.append(LinkMotion(R, p_hat, omega, domega, ddp, velocity))
    return tuple(links)


def newton_euler(
    frames: Sequence[JointFrame],
    q: Sequence[sp.Expr],
    dq: Sequence[sp.Expr],
    ddq: Sequence[sp.Expr],
    gravity: sp.Matrix,
    *,
    tool: sp.Matrix | None = None,
    f_load: sp.Matrix | None = None,
    n_load: sp.Matrix | None = None,
    bodies: Sequence[object] | None = None,
) -> RecursionResult:
    """One recursive Newton-Euler pass (I-55..I-63).

    Args:
        frames: the chain in joint-frame form.
        q, dq, ddq: joint positions, velocities, accelerations (symbols or
            numbers; zeros prune terms as the expressions are built).
        gravity: g~ in the reference frame, (3, 1).
        tool: transform from the last joint frame to the tool frame (needed
            with a load).
        f_load, n_load: force and moment exerted by the tool on the
            environment, in the tool frame, moment about the tool origin.

        bodies: per link, its mass, first moment m c and inertia about the
            joint frame's origin (``.crba.Composite`` records), in place of
            the frames' inertial data: the link wrench is then taken about the
            origin, f^ = m ddp + dw x h + w x (w x h), n^ = I_o dw + w x (I_o w)
            + h x ddp (the base-parameter form of :mod:`.base_form`; tau only).

    Returns:
        Joint torques/forces, and link angular and COM velocities (in the
        joint frames) for the kinetic energy (not with ``bodies``).
    """
    links = forward_pass(frames, dq, ddq, gravity)
    f_hat, n_hat, com_velocities = [], [], []
    if bodies is not None:
        for body, link in zip(bodies, links):
            w, dw, h = link.omega, link.domega, body.moment
            f_hat.append(body.mass * link.ddp + _zero_aware_cross(dw, h)
                         + _zero_aware_cross(w, _zero_aware_cross(w, h)))
            n_hat.append(matmul(body.inertia, dw) + _zero_aware_cross(w, matmul(body.inertia, w))
                         + _zero_aware_cross(h, link.ddp))
        frames = [replace(frame, com=sp.zeros(3, 1)) for frame in frames]  # wrenches about the origins
    else:
        for frame, link in zip(frames, links):
            s = frame.com
            omega, domega = link.omega, link.domega
            dds = link.ddp + _zero_aware_cross(domega, s) + _zero_aware_cross(omega, _zero_aware_cross(omega, s))
            f_hat.append(frame.mass * dds)
            n_hat.append(matmul(frame.inertia, domega) + _zero_aware_cross(omega, matmul(frame.inertia, omega)))
            com_velocities.append(link.velocity + _zero_aware_cross(omega, s))

    if f_load is not None or n_load is not None:
        if tool is None:
            raise ValueError("a load needs the tool transform")
        load = (tool, sp.Matrix(f_load) if f_load is not None else sp.zeros(3, 1),
                sp.Matrix(n_load) if n_load is not None else sp.zeros(3, 1))
    else:
        load = None
    tau = _backward(frames, [link.rotation for link in links], [link.offset for link in links], f_hat, n_hat, load)
    return RecursionResult(tau=tau, omega=tuple(link.omega for link in links), com_velocity=tuple(com_velocities))


def _backward(
    frames: Sequence[JointFrame],
    rotations: Sequence[sp.Matrix],
    offsets: Sequence[sp.Matrix],
    f_hat: Sequence[sp.Matrix],
    n_hat: Sequence[sp.Matrix],
    load: tuple[sp.Matrix, sp.Matrix, sp.Matrix] | None = None,
) -> sp.Matrix:
    """The tip-to-base recursion I-61..I-63: joint torques/forces from the
    link forces f^_i, moments n^_i and an optional (tool, f_load, n_load)."""
    if load is not None:
        tool, force_next, moment_next = load
        R_next, p_next = tool[:3, :3], tool[:3, 3]
    else:
        R_next, p_next = sp.eye(3), sp.zeros(3, 1)
        force_next, moment_next = sp.zeros(3, 1), sp.zeros(3, 1)
    tau = sp.zeros(len(frames), 1)
    for i in reversed(range(len(frames))):
        transmitted = matmul(R_next, force_next)
        force = transmitted + f_hat[i]
        moment = (matmul(R_next, moment_next) + n_hat[i] + _zero_aware_cross(frames[i].com, f_hat[i])
                  + _zero_aware_cross(p_next, transmitted))
        tau[i, 0] = moment[2, 0] if frames[i].type == "revolute" else force[2, 0]
        force_next, moment_next = force, moment
        R_next, p_next = rotations[i], offsets[i]
    return tau


def newton_euler_bilinear(
    frames: Sequence[JointFrame], x: Sequence[sp.Expr], y: Sequence[sp.Expr]
) -> sp.Matrix:
    """The symmetric bilinear form B(x, y) of the velocity terms: B(dq, dq) = h.

    A Newton-Euler pass without gravity and acceleration in which every
    product of two velocities (the centripetal, Coriolis and gyroscopic terms
    of I-56..I-60) is replaced by its symmetrised product of the velocities
    of x and of y. Then C_ij = 1/2 dh_i/d(dq_j) = B_i(dq, e_j) is the
    Christoffel matrix, one compact pass per column.
    """

    def sym(a1: sp.Matrix, b1: sp.Matrix, a2: sp.Matrix, b2: sp.Matrix) -> sp.Matrix:
        return (_zero_aware_cross(a1, b1) + _zero_aware_cross(a2, b2)) / 2

    w_x = sp.zeros(3, 1)
    w_y = sp.zeros(3, 1)
    dw = sp.zeros(3, 1)
    ddp = sp.zeros(3, 1)
    rotations, offsets, f_hat, n_hat = [], [], [], []
    for i, frame in enumerate(frames):
        transform = matmul(frame.pre, frame.motion)
        R, p_hat = transform[:3, :3], transform[:3, 3]
        Rt = R.T
        in_x, in_y = matmul(Rt, w_x), matmul(Rt, w_y)
        centripetal = sym(w_x, _zero_aware_cross(w_y, p_hat), w_y, _zero_aware_cross(w_x, p_hat))
        base = matmul(Rt, ddp + _zero_aware_cross(dw, p_hat) + centripetal)
        if frame.type == "revolute":
            new_wx, new_wy = in_x + E_Z * x[i], in_y + E_Z * y[i]
            new_dw = matmul(Rt, dw) + sym(in_x, E_Z * y[i], in_y, E_Z * x[i])
            new_ddp = base
        else:
            new_wx, new_wy = in_x, in_y
            new_dw = matmul(Rt, dw)
            new_ddp = base + 2 * sym(in_x, E_Z * y[i], in_y, E_Z * x[i])
        w_x, w_y, dw, ddp = new_wx, new_wy, new_dw, new_ddp
        s = frame.com
        dds = ddp + _zero_aware_cross(dw, s) + sym(w_x, _zero_aware_cross(w_y, s), w_y, _zero_aware_cross(w_x, s))
        f_hat.append(frame.mass * dds)
        n_hat.append(matmul(frame.inertia, dw) + sym(w_x, matmul(frame.inertia, w_y), w_y, matmul(frame.inertia, w_x)))
        rotations.append(R)
        offsets.append(p_hat)
    return _backward(frames, rotations, offsets, f_hat, n_hat)


def derive_newton_euler(desc: RobotDescription, kin: KinematicModel, *, simplify: bool | None = None) -> DynamicModel:
    """Equations of motion by recursive Newton-Euler.

    M is rebuilt column by column from passes with unit accelerations and no
    gravity or velocity (ddq = e_j), g from a pass at rest, h from a pass
    with velocities, no acceleration and no gravity (SymPyBotics/Pinocchio
    style), and the Christoffel matrix C_ij = 1/2 dh_i/d(dq_j) from one
    bilinear pass per column (:func:`newton_euler_bilinear`).

    Args:
        desc: the robot.
        kin: its kinematics (for the joint symbols).
        simplify: Fourier-form tidying of every entry; default on for up to
            3 joints.

    Returns:
        The :class:`DynamicModel` with method ``newton-euler``.
    """
    n = desc.dof
    do_simplify = (n <= 3 and desc.exact_geometry) if simplify is None else simplify
    q, dq = kin.q, kin.dq
    ddq = tuple(acceleration_symbol(i + 1) for i in range(n))
    frames = joint_frames(desc)
    zeros = [sp.Integer(0)] * n
    no_gravity = sp.zeros(3, 1)
    gravity = sp.Matrix(desc.gravity)
    generators = [*desc.parameter_symbols, *dq]
    tidy = (lambda e: trig_tidy(e, generators)) if do_simplify else (lambda e: e)

    M = sp.zeros(n, n)
    for j in range(n):
        unit = [sp.Integer(1) if k == j else sp.Integer(0) for k in range(n)]
        column = newton_euler(frames, q, zeros, unit, no_gravity).tau
        for i in range(n):
            M[i, j] = tidy(column[i, 0])
    g = newton_euler(frames, q, zeros, zeros, gravity).tau.applyfunc(tidy)
    moving = newton_euler(frames, q, dq, zeros, no_gravity)
    h = moving.tau.applyfunc(tidy)

    kinetic = sp.Integer(0)
    for frame, w, v in zip(frames, moving.omega, moving.com_velocity):
        kinetic += (frame.mass * matmul(v.T, v)[0, 0] + matmul(matmul(w.T, frame.inertia), w)[0, 0]) / 2
    potential = potential_energy(desc, kin.frames)
    # h_i = sum_jk Gamma_ijk dq_j dq_k = B_i(dq, dq) with B symmetric
    # bilinear, hence C_ij = 1/2 dh_i/ddq_j = B_i(dq, e_j): one bilinear
    # recursive pass per column, no differentiation of expressions.
    C = sp.zeros(n, n)
    for j in range(n):
        unit = [sp.Integer(1) if k == j else sp.Integer(0) for k in range(n)]
        C[:, j] = newton_euler_bilinear(frames, dq, unit)
    if do_simplify:
        C = C.applyfunc(tidy)
        kinetic, potential = tidy(kinetic), tidy(potential)
    return assemble(desc, "newton-euler", q, dq, ddq, M=M, h=h, C=C, g=g, kinetic=kinetic, potential=potential)


def inverse_dynamics_with_load(
    desc: RobotDescription,
    kin: KinematicModel,
    f_load: sp.Matrix,
    n_load: sp.Matrix,
) -> sp.Matrix:
    """Rigid-body tau(q, dq, ddq) with a tool load (I-61, I-62 boundary
    condition), gravity included, friction and drives excluded.

    Args:
        f_load, n_load: force and moment (about the tool origin) exerted by
            the tool on its environment, in the tool frame, (3, 1) each.
    """
    n = desc.dof
    frames = joint_frames(desc)
    ddq = tuple(acceleration_symbol(i + 1) for i in range(n))
    return newton_euler(frames, kin.q, kin.dq, ddq, sp.Matrix(desc.gravity),
                        tool=tool_from_last_joint(desc, frames), f_load=f_load, n_load=n_load).tau
