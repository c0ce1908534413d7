"""Symbolic kinematics of serial chains (thesis Sections I.2.3 to I.2.10).

All functions are pure: they take a :class:`RobotDescription` (or parts of
it) and return SymPy matrices. Frames are expressed in the reference frame
Sigma_R of I-12, that is after the base transform ``base``; with an identity
base this is the thesis' Sigma_0.

Conventions:
    * ``modified`` (Craig, thesis I-10):
      ``i-1 T_i = Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i) Rz(theta_i)``;
      joint i moves along/about z_i of frame i.
    * ``standard`` (Paul):
      ``i-1 T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``;
      joint i moves along/about z_{i-1} of frame i-1.
    * ``urdf`` (origin and axis, as URDF):
      ``i-1 T_i = O_i * Rot(a_i, q_i)`` (revolute) or ``O_i * Trans(a_i q_i)``
      (prismatic), O_i the fixed origin and a_i the unit axis in frame i;
      joint i moves along/about a_i of frame i.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

from ..describe.robot import DHRow, Joint, RobotDescription, joint_symbol
from .derivatives import time_derivative_of
from .simplify import grouped_trigsimp

TASK_ROWS = ("x", "y", "z", "rx", "ry", "rz")


def rot_x(angle: sp.Expr) -> sp.Matrix:
    """Homogeneous rotation about x. Shape (4, 4)."""
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.Matrix([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])


def rot_z(angle: sp.Expr) -> sp.Matrix:
    """Homogeneous rotation about z. Shape (4, 4)."""
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.Matrix([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def trans(x: sp.Expr, y: sp.Expr, z: sp.Expr) -> sp.Matrix:
    """Homogeneous translation. Shape (4, 4)."""
    return sp.Matrix([[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]])


def dh_transform(row: DHRow, convention: str) -> sp.Matrix:
    """Homogeneous transform of one DH row, ``i-1 T_i``. Shape (4, 4). Units: m, rad."""
    if convention == "modified":
        return trans(row.a, 0, 0) * rot_x(row.alpha) * trans(0, 0, row.d) * rot_z(row.theta)
    if convention == "standard":
        return rot_z(row.theta) * trans(0, 0, row.d) * trans(row.a, 0, 0) * rot_x(row.alpha)
    raise ValueError(f"unknown DH convention {convention!r}")


def axis_rotation(axis: Sequence[sp.Expr], angle: sp.Expr) -> sp.Matrix:
    """Homogeneous rotation by ``angle`` about the unit ``axis`` (Rodrigues). Shape (4, 4)."""
    x, y, z = axis
    if (x, y) == (0, 0):
        return rot_z(angle if z == 1 else -angle)
    if (y, z) == (0, 0):
        return rot_x(angle if x == 1 else -angle)
    c, s = sp.cos(angle), sp.sin(angle)
    a = sp.Matrix(axis)
    skew = sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    rotation = sp.eye(3) * c + (1 - c) * a * a.T + s * skew
    out = sp.eye(4)
    out[:3, :3] = rotation
    return out


def joint_transform(joint: Joint, convention: str, index: int) -> sp.Matrix:
    """``i-1 T_i`` of joint ``index`` (1-based) in the robot's convention. Shape (4, 4)."""
    if convention != "urdf":
        return dh_transform(joint.dh, convention)
    placement = joint.placement
    q = joint_symbol(index)
    if joint.type == "revolute":
        motion = axis_rotation(placement.axis, q)
    else:
        motion = trans(*(a * q for a in placement.axis))
    return sp.Matrix(placement.origin()) * motion


@dataclass(frozen=True)
class KinematicModel:
    """Frames and Jacobians of a robot, all in the reference frame.

    Attributes:
        q: joint symbols (q1..qn).
        dq: joint velocity symbols (dq1..dqn).
        link: ``i-1 T_i`` for i = 1..n (DH row transforms).
        frames: ``R T_i`` for i = 0..n (frame 0 = base), shape (4, 4) each.
        tool_pose: ``R T_E`` = base * 0T_n * tool, shape (4, 4).
        position: tool position, shape (3, 1).
        axes: joint axis unit vectors z of each joint in R, shape (3, 1) each.
        axis_points: a point on each joint axis (frame origin), shape (3, 1).
        jacobian: geometric Jacobian [J_v; J_w] (I-31..I-35), shape (6, n).
        analytic_jacobian: d position / d q^T (I-17), shape (3, n).
        jacobian_dot_dq: d/dt(J) * dq, shape (6, 1).
        task_rows: indices (into x, y, z, rx, ry, rz) of the task space.
        task_jacobian: the task rows of ``jacobian``.
        jacobian_det: det of the task Jacobian if it is square and small
            enough to expand symbolically, else None.
    """

    q: tuple[sp.Symbol, ...]
    dq: tuple[sp.Symbol, ...]
    link: tuple[sp.ImmutableMatrix, ...]
    frames: tuple[sp.ImmutableMatrix, ...]
    tool_pose: sp.ImmutableMatrix
    position: sp.ImmutableMatrix
    axes: tuple[sp.ImmutableMatrix, ...]
    axis_points: tuple[sp.ImmutableMatrix, ...]
    jacobian: sp.ImmutableMatrix
    analytic_jacobian: sp.ImmutableMatrix
    jacobian_dot_dq: sp.ImmutableMatrix
    task_rows: tuple[int, ...]
    task_jacobian: sp.ImmutableMatrix
    jacobian_det: sp.Expr | None


def velocity_symbol(index: int) -> sp.Symbol:
    """Joint velocity symbol of joint ``index`` (1-based)."""
    return sp.Symbol(f"dq{index}", real=True)


def acceleration_symbol(index: int) -> sp.Symbol:
    """Joint acceleration symbol of joint ``index`` (1-based)."""
    return sp.Symbol(f"ddq{index}", real=True)


def default_task_rows(dof: int) -> tuple[int, ...]:
    """The task space used for det J and manipulability when the robot file
    does not say: the plane for 2 joints, the position for 3, the full pose
    for 6 or more; 4 joints: position and rotation about z (SCARA-like);
    5 joints: position and rotations about x and z."""
    table = {1: (0,), 2: (0, 1), 3: (0, 1, 2), 4: (0, 1, 2, 5), 5: (0, 1, 2, 3, 5)}
    return table.get(dof, (0, 1, 2, 3, 4, 5))


def chain_frames(desc: RobotDescription) -> tuple[list[sp.Matrix], list[sp.Matrix]]:
    """Link transforms ``i-1 T_i`` and cumulative frames ``R T_i`` (i = 0..n)."""
    links = [joint_transform(j, desc.convention, i + 1) for i, j in enumerate(desc.joints)]
    frames = [sp.Matrix(desc.base)]
    for link in links:
        frames.append(frames[-1] * link)
    return links, frames


def joint_axes(desc: RobotDescription, frames: Sequence[sp.Matrix]) -> tuple[list[sp.Matrix], list[sp.Matrix]]:
    """Axis direction and a point on the axis for every joint, in R."""
    axes, points = [], []
    for i, joint in enumerate(desc.joints):
        frame = frames[i] if desc.convention == "standard" else frames[i + 1]
        if desc.convention == "urdf":
            axes.append(frame[:3, :3] * sp.Matrix(joint.placement.axis))
        else:
            axes.append(frame[:3, 2])
        points.append(frame[:3, 3])
    return axes, points


def geometric_jacobian(
    desc: RobotDescription,
    axes: Sequence[sp.Matrix],
    points: Sequence[sp.Matrix],
    end_point: sp.Matrix,
) -> sp.Matrix:
    """Geometric Jacobian by the cross-product construction (I-31..I-35).

    Column i is [z_i x (p_E - p_i); z_i] for a revolute joint and [z_i; 0]
    for a prismatic one. Shape (6, n); rows: v_x, v_y, v_z, w_x, w_y, w_z.
    """
    columns = []
    for joint, z, p in zip(desc.joints, axes, points):
        if joint.type == "revolute":
            columns.append(sp.Matrix.vstack(z.cross(end_point - p), z))
        else:
            columns.append(sp.Matrix.vstack(z, sp.zeros(3, 1)))
    return sp.Matrix.hstack(*columns)


def time_derivative(expr: sp.Matrix, q: Sequence[sp.Symbol], dq: Sequence[sp.Symbol]) -> sp.Matrix:
    """d/dt of an expression in q along dq: sum_k d(expr)/dq_k * dq_k, by one
    forward-mode pass over the expression DAG (``sympy.diff`` per joint walked the
    10-joint chain's J dq as a tree: 32 s)."""
    rows, cols = expr.shape
    flat = time_derivative_of([expr[i, j] for i in range(rows) for j in range(cols)], q, dq)
    return sp.Matrix(rows, cols, flat)


def derive_kinematics(
    desc: RobotDescription,
    *,
    task_rows: Sequence[int] | None = None,
    simplify: bool | None = None,
) -> KinematicModel:
    """Derive frames, tool pose and Jacobians of a robot.

    Args:
        desc: the robot.
        task_rows: indices into (x, y, z, rx, ry, rz) spanning the task space
            for det J and manipulability; default :func:`default_task_rows`.
        simplify: trigonometric simplification of every entry (readable
            forms); default on for up to 4 joints, off above (expressions
            are then kept as the product structure, which CSE handles well).

    Returns:
        The :class:`KinematicModel`.
    """
    n = desc.dof
    do_simplify = (n <= 4 and desc.exact_geometry) if simplify is None else simplify
    generators = [*desc.parameter_symbols, *(velocity_symbol(i + 1) for i in range(n))]

    def tidy(matrix: sp.Matrix) -> sp.Matrix:
        """Each entry trig-simplified, or the matrix itself when simplification is off."""
        return matrix.applyfunc(lambda e: grouped_trigsimp(e, generators)) if do_simplify else matrix

    q = desc.joint_symbols
    dq = tuple(velocity_symbol(i + 1) for i in range(n))
    if task_rows is not None:
        rows = tuple(task_rows)
    elif desc.task_space:
        rows = tuple(TASK_ROWS.index(r) for r in desc.task_space)
    else:
        rows = default_task_rows(n)

    links, frames = chain_frames(desc)
    frames = [tidy(f) for f in frames]
    tool_pose = tidy(frames[-1] * sp.Matrix(desc.tool))
    position = tool_pose[:3, 3]
    axes, points = joint_axes(desc, frames)

    jac = tidy(geometric_jacobian(desc, axes, points, position))
    analytic = tidy(position.jacobian(sp.Matrix(q)))
    jdot_dq = tidy(time_derivative(jac * sp.Matrix(dq), q, dq))
    task_jac = jac.extract(list(rows), list(range(n)))
    det = None
    if task_jac.rows == task_jac.cols and n <= 4:
        det = task_jac.det(method="berkowitz")
        det = sp.factor(sp.trigsimp(sp.factor(det))) if do_simplify else det
    return KinematicModel(
        q=q,
        dq=dq,
        link=tuple(sp.ImmutableMatrix(m) for m in links),
        frames=tuple(sp.ImmutableMatrix(f) for f in frames),
        tool_pose=sp.ImmutableMatrix(tool_pose),
        position=sp.ImmutableMatrix(position),
        axes=tuple(sp.ImmutableMatrix(a) for a in axes),
        axis_points=tuple(sp.ImmutableMatrix(p) for p in points),
        jacobian=sp.ImmutableMatrix(jac),
        analytic_jacobian=sp.ImmutableMatrix(analytic),
        jacobian_dot_dq=sp.ImmutableMatrix(jdot_dq),
        task_rows=rows,
        task_jacobian=sp.ImmutableMatrix(task_jac),
        jacobian_det=det,
    )


@dataclass(frozen=True)
class SingularFactor:
    """One factor of det J whose zeros are singular configurations."""

    factor: sp.Expr
    solutions: tuple[tuple[sp.Symbol, sp.Expr], ...]


def singular_configurations(kin: KinematicModel) -> tuple[SingularFactor, ...]:
    """Factor det J and solve each q-dependent factor for one joint variable.

    Returns:
        The factors of det J that depend on q; a factor in a single joint
        variable comes with its roots (joint, value) in (-pi, pi].
        Empty if det J is not available (non-square or large task Jacobian).
    """
    if kin.jacobian_det is None:
        return ()
    product = sp.factor(sp.trigsimp(sp.factor(kin.jacobian_det)))
    result = []
    for term in sp.Mul.make_args(product):
        base = term.base if term.is_Pow else term
        if not (base.free_symbols & set(kin.q)):
            continue
        factor = sp.trigsimp(base)
        variables = [s for s in kin.q if s in factor.free_symbols]
        solutions: list[tuple[sp.Symbol, sp.Expr]] = []
        if len(variables) == 1:
            # one joint: closed-form roots (e.g. sin(q3) = 0 -> q3 = 0, pi);
            # a factor coupling several joints is reported as its condition
            found = sp.solve(factor, variables[0])
            solutions = [(variables[0], sp.simplify(s)) for s in found]
        result.append(SingularFactor(factor=factor, solutions=tuple(solutions)))
    return tuple(result)
