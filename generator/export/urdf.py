"""A robot description as URDF, for RViz, MuJoCo, Drake or Pinocchio.

:func:`urdf_text` is pure: the same description and parameter vector give
the same bytes. Every number is the description evaluated at the given
parameters (the defaults unless overridden) and written with ``repr``, so a
parser reads back the very double the generator uses.

Frames. ``base_link`` is the reference frame R of the description (the frame
``gravity`` and ``base`` are given in); a fixed joint places the first link
frame on it. URDF's joint variable is zero where the description's is: the
joint offsets (``theta: q + offset``, ``d: q + offset``) go into the joint's
``<origin>``.

* ``modified`` (Craig) DH: joint i sits at frame i and turns about (slides
  along) z_i, so URDF link ``link<i>`` *is* DH frame i, its ``<origin>`` the
  row's transform at q = 0, and the inertial is written as the file gives it.
* ``standard`` (Paul) DH: joint i moves about z_{i-1}. Its URDF frame is frame
  i-1 moved by the row's offset, ``Rz(theta0) Tz(d0)``; it carries the
  massless link ``link<i>_joint``, and a fixed joint ``Tx(a_i) Rx(alpha_i)``
  places the DH frame ``link<i>``, which carries the inertial as given.
* origin/axis form (``convention == "urdf"``): URDF's own; ``link<i>`` is
  joint i's frame and each origin and axis is written as the file gives it.
  The inertial is written in the link frame's axes (the description holds it
  rotated there), with a zero ``rpy``.

URDF has no field for everything the model holds. Reflected rotor inertia
``Gr^2 Ma`` is not in the file (a comment at each joint gives its value: it
is Pinocchio's ``model.armature`` or MuJoCo's ``armature``). URDF has no
gravity either: a comment gives the description's vector in ``base_link``.
Viscous friction, the joint's own plus the reflected rotor damping
``Gr^2 Va``, is ``<dynamics damping>``; Coulomb friction is
``<dynamics friction>``, the mean of the two levels when they differ.
"""

from __future__ import annotations

import math
import xml.sax.saxutils as saxutils
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sympy as sp

from .. import __version__
from ..derive.kinematics import dh_transform
from ..describe.robot import DHRow, RobotDescription
from ..errors import GeneratorError

#: visual cylinders: radius as a fraction of the longest segment, and its floor (m)
_RADIUS_FRACTION = 0.03
_RADIUS_MIN = 0.005


@dataclass(frozen=True)
class _Link:
    name: str
    inertial: tuple[float, tuple[float, float, float], tuple[float, ...]] | None = None


@dataclass(frozen=True)
class _Joint:
    name: str
    type: str  # revolute, prismatic or fixed
    parent: str
    child: str
    origin: np.ndarray  # 4x4, parent link frame -> joint frame at q = 0
    axis: tuple[float, float, float] = (0.0, 0.0, 1.0)
    rpy: tuple[float, float, float] | None = None  # the origin's rpy as the file gives it (else from origin)
    comments: tuple[str, ...] = ()
    limits: tuple[float, float, float, float] | None = None  # lower, upper, effort, velocity
    dynamics: tuple[float, float] | None = None  # damping, friction


# --------------------------------------------------------------------------
# numbers


def _substitutions(desc: RobotDescription, p: Sequence[float] | None) -> dict[sp.Symbol, sp.Float]:
    values = desc.parameter_vector() if p is None else np.asarray(p, dtype=float)
    if len(values) != len(desc.parameters):
        raise GeneratorError(f"{desc.name}: expected {len(desc.parameters)} parameter values, got {len(values)}")
    return {s: sp.Float(float(v), 30) for s, v in zip(desc.parameter_symbols, values)}


def _value(expr: sp.Expr, subs: dict) -> float:
    number = float(sp.sympify(expr).xreplace(subs).evalf(30))
    if not math.isfinite(number):
        raise GeneratorError(f"URDF export: {expr} is not finite at these parameters")
    return number + 0.0  # -0.0 -> 0.0


def _matrix(matrix: sp.Matrix, subs: dict) -> np.ndarray:
    return np.array([[_value(e, subs) for e in row] for row in matrix.tolist()], dtype=float)


def _number(value: float) -> str:
    """Shortest text that reads back as the same double (no ``-0.0``)."""
    return repr(float(value) + 0.0)


def _numbers(values: Sequence[float]) -> str:
    return " ".join(_number(v) for v in values)


def _rpy(rotation: np.ndarray) -> tuple[float, float, float]:
    """Fixed-axis roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll), as URDF."""
    r = rotation
    cos_pitch = math.hypot(r[0, 0], r[1, 0])
    pitch = math.atan2(-r[2, 0], cos_pitch)
    if cos_pitch > 1e-12:
        roll = math.atan2(r[2, 1], r[2, 2])
        yaw = math.atan2(r[1, 0], r[0, 0])
    else:  # pitch = +-pi/2: only roll - yaw (or roll + yaw) is defined; take yaw = 0
        roll = math.atan2(-r[1, 2], r[1, 1])
        yaw = 0.0
    return roll + 0.0, pitch + 0.0, yaw + 0.0


# --------------------------------------------------------------------------
# the chain


def _inertial(joint, subs: dict) -> tuple[float, tuple[float, float, float], tuple[float, ...]]:
    inertial = joint.inertial
    mass = _value(inertial.mass, subs)
    com = tuple(_value(v, subs) for v in inertial.com)
    tensor = tuple(_value(v, subs) for v in inertial.inertia)  # xx, yy, zz, xy, xz, yz
    return mass, com, tensor


def _row_at_zero(joint, q_symbol: sp.Symbol, subs: dict) -> DHRow:
    at_zero = dict(subs)
    at_zero[q_symbol] = sp.Integer(0)
    dh = joint.dh
    return DHRow(*(sp.sympify(v).xreplace(at_zero) for v in (dh.a, dh.alpha, dh.d, dh.theta)))


def _joint_data(desc: RobotDescription, index: int, subs: dict) -> dict:
    """Comments, limits and dynamics of a moving joint."""
    joint = desc.joints[index]
    friction = joint.friction
    viscous = _value(friction.viscous, subs)
    c_plus = _value(friction.coulomb_positive, subs)
    c_minus = _value(friction.coulomb_negative, subs)
    comments = []
    unit = "N m" if joint.type == "revolute" else "N"
    if joint.drive is not None:
        ratio = _value(joint.drive.gear_ratio, subs)
        armature = ratio ** 2 * _value(joint.drive.rotor_inertia, subs)
        damping = ratio ** 2 * _value(joint.drive.rotor_damping, subs)
        viscous += damping
        comments.append(
            f"reflected rotor inertia Gr^2 Ma = {_number(armature)} kg m^2 (joint side) is not in this file: "
            f"URDF has no field for it (Pinocchio model.armature, MuJoCo armature)")
        if damping:
            comments.append(f"damping includes the reflected rotor damping Gr^2 Va = {_number(damping)}")
    if c_plus != c_minus:
        comments.append(f"asymmetric Coulomb friction: {_number(c_plus)} {unit} for dq > 0, "
                        f"{_number(c_minus)} {unit} for dq < 0; URDF friction is their mean")
    limits = joint.limits
    effort = 0.0 if limits.effort is None else limits.effort
    velocity = 0.0 if limits.velocity is None else limits.velocity
    if limits.effort is None or limits.velocity is None:
        missing = " and ".join(k for k, v in (("effort", limits.effort), ("velocity", limits.velocity)) if v is None)
        comments.append(f"{missing} limit not given in the robot file: written as 0 (URDF requires the attribute)")
    return {
        "comments": tuple(comments),
        "limits": (limits.lower, limits.upper, effort, velocity),
        "dynamics": (viscous, (c_plus + c_minus) / 2),
    }


def _dh_chain(desc: RobotDescription, subs: dict) -> tuple[list[_Link], list[_Joint]]:
    links = [_Link("base_link"), _Link("link0")]
    joints = [_Joint("base_joint", "fixed", "base_link", "link0", _matrix(desc.base, subs))]
    for index, joint in enumerate(desc.joints):
        i = index + 1
        row = _row_at_zero(joint, desc.joint_symbols[index], subs)
        data = _joint_data(desc, index, subs)
        body = _Link(f"link{i}", _inertial(joint, subs))
        if desc.convention == "modified":
            origin = _matrix(dh_transform(row, "modified"), subs)
            joints.append(_Joint(joint.name, joint.type, f"link{i - 1}", body.name, origin, **data))
            links.append(body)
        else:
            # the moving part of a standard row, Rz(theta) Tz(d), at q = 0 ...
            offset = DHRow(sp.Integer(0), sp.Integer(0), row.d, row.theta)
            # ... and the fixed rest, Tx(a) Rx(alpha), to the DH link frame
            tail = DHRow(row.a, row.alpha, sp.Integer(0), sp.Integer(0))
            axis_link = _Link(f"link{i}_joint")
            joints.append(_Joint(joint.name, joint.type, f"link{i - 1}", axis_link.name,
                                 _matrix(dh_transform(offset, "standard"), subs), **data))
            joints.append(_Joint(f"link{i}_fixed", "fixed", axis_link.name, body.name,
                                 _matrix(dh_transform(tail, "standard"), subs)))
            links.extend([axis_link, body])
    joints.append(_Joint("tool_joint", "fixed", f"link{desc.dof}", "tool", _matrix(desc.tool, subs)))
    links.append(_Link("tool"))
    return links, joints


def _origin_chain(desc: RobotDescription, subs: dict) -> tuple[list[_Link], list[_Joint]]:
    """The origin/axis form is URDF's own: link<i> is joint i's frame, each
    origin and axis is written as the file gives it, evaluated."""
    links = [_Link("base_link"), _Link("link0")]
    joints = [_Joint("base_joint", "fixed", "base_link", "link0", _matrix(desc.base, subs))]
    for index, joint in enumerate(desc.joints):
        i = index + 1
        placement = joint.placement
        rpy = tuple(_value(v, subs) for v in placement.rpy)
        origin = _matrix(sp.Matrix(placement.origin()), subs)
        axis = tuple(_value(v, subs) for v in placement.axis)
        joints.append(_Joint(joint.name, joint.type, f"link{i - 1}", f"link{i}", origin, axis=axis, rpy=rpy,
                             **_joint_data(desc, index, subs)))
        links.append(_Link(f"link{i}", _inertial(joint, subs)))
    joints.append(_Joint("tool_joint", "fixed", f"link{desc.dof}", "tool", _matrix(desc.tool, subs)))
    links.append(_Link("tool"))
    return links, joints


def _chain(desc: RobotDescription, subs: dict) -> tuple[list[_Link], list[_Joint]]:
    links, joints = _origin_chain(desc, subs) if desc.convention == "urdf" else _dh_chain(desc, subs)
    names = [j.name for j in joints]
    for name in names:
        if names.count(name) > 1:
            raise GeneratorError(f"{desc.source}: joint name {name!r} is also a name the URDF export uses "
                                 f"for a fixed joint; rename the joint")
    return links, joints


# --------------------------------------------------------------------------
# visuals


def _visuals(links: list[_Link], joints: list[_Joint]) -> dict[str, list[str]]:
    """Cylinders from each link frame to its child joints, and one along each
    moving joint's axis: enough to see the arm, nothing more."""
    longest = max([float(np.linalg.norm(j.origin[:3, 3])) for j in joints if j.parent != "base_link"] + [0.0])
    radius = max(_RADIUS_MIN, _RADIUS_FRACTION * longest)
    result: dict[str, list[str]] = {link.name: [] for link in links}
    for joint in joints:
        if joint.parent == "base_link":
            continue
        offset = joint.origin[:3, 3]
        length = float(np.linalg.norm(offset))
        if length > 1e-9:
            u = offset / length
            rpy = (0.0, math.acos(max(-1.0, min(1.0, float(u[2])))), math.atan2(float(u[1]), float(u[0])))
            result[joint.parent].append(_cylinder(offset / 2, rpy, radius, length))
        if joint.type != "fixed":
            # a short cylinder along the joint axis, in the child (= joint) frame
            a = np.asarray(joint.axis, dtype=float) / np.linalg.norm(joint.axis)
            rpy = (0.0, math.acos(max(-1.0, min(1.0, float(a[2])))), math.atan2(float(a[1]), float(a[0])))
            result[joint.child].append(_cylinder(np.zeros(3), rpy, 1.5 * radius, 4 * radius))
    return result


def _cylinder(xyz: np.ndarray, rpy: Sequence[float], radius: float, length: float) -> str:
    return (f'    <visual>\n'
            f'      <origin xyz="{_numbers(xyz)}" rpy="{_numbers(rpy)}"/>\n'
            f'      <geometry><cylinder radius="{_number(round(radius, 6))}" '
            f'length="{_number(length)}"/></geometry>\n'
            f'      <material name="robogen_grey"/>\n'
            f'    </visual>')


# --------------------------------------------------------------------------
# text


def _comment(text: str) -> str:
    """An XML comment: ``--`` may not occur inside one."""
    safe = text.replace("--", "- -").replace("--", "- -")
    if safe.endswith("-"):
        safe += " "
    return f"<!-- {safe} -->"


def _attr(text: str) -> str:
    return saxutils.quoteattr(text)


def _origin(matrix: np.ndarray, rpy: Sequence[float] | None = None) -> str:
    rpy = _rpy(matrix[:3, :3]) if rpy is None else rpy
    return f'<origin xyz="{_numbers(matrix[:3, 3])}" rpy="{_numbers(rpy)}"/>'


def _link_text(link: _Link, visuals: list[str]) -> list[str]:
    body = []
    if link.inertial is not None:
        mass, com, (xx, yy, zz, xy, xz, yz) = link.inertial
        body += ['    <inertial>',
                 f'      <origin xyz="{_numbers(com)}" rpy="0.0 0.0 0.0"/>',
                 f'      <mass value="{_number(mass)}"/>',
                 f'      <inertia ixx="{_number(xx)}" ixy="{_number(xy)}" ixz="{_number(xz)}" '
                 f'iyy="{_number(yy)}" iyz="{_number(yz)}" izz="{_number(zz)}"/>',
                 '    </inertial>']
    body += visuals
    if not body:
        return [f'  <link name={_attr(link.name)}/>']
    return [f'  <link name={_attr(link.name)}>', *body, '  </link>']


def _joint_text(joint: _Joint) -> list[str]:
    lines = [f'  {_comment(c)}' for c in joint.comments]
    lines += [f'  <joint name={_attr(joint.name)} type="{joint.type}">',
              f'    <parent link={_attr(joint.parent)}/>',
              f'    <child link={_attr(joint.child)}/>',
              f'    {_origin(joint.origin, joint.rpy)}']
    if joint.type != "fixed":
        lines.append(f'    <axis xyz="{_numbers(joint.axis)}"/>')
    if joint.limits is not None:
        lower, upper, effort, velocity = joint.limits
        lines.append(f'    <limit lower="{_number(lower)}" upper="{_number(upper)}" '
                     f'effort="{_number(effort)}" velocity="{_number(velocity)}"/>')
    if joint.dynamics is not None:
        damping, friction = joint.dynamics
        lines.append(f'    <dynamics damping="{_number(damping)}" friction="{_number(friction)}"/>')
    lines.append('  </joint>')
    return lines


def urdf_text(desc: RobotDescription, p: Sequence[float] | None = None) -> str:
    """The URDF of ``desc`` at parameter vector ``p`` (the defaults if None).

    Raises:
        GeneratorError: a value is not finite at ``p``, or a joint name clashes
            with a fixed joint the export adds.
    """
    subs = _substitutions(desc, p)
    links, joints = _chain(desc, subs)
    visuals = _visuals(links, joints)
    gravity = [_value(g, subs) for g in desc.gravity]
    values = dict(zip((q.name for q in desc.parameters), (float(s) for s in subs.values())))
    lines = [
        '<?xml version="1.0" encoding="utf-8"?>',
        _comment(f"{desc.title}: written by robogen {__version__} (python -m generator export-urdf) "
                 f"from {Path(desc.source).name}, sha256 {desc.sha256}"),
        _comment("parameters: " + (", ".join(f"{k} = {_number(v)}" for k, v in values.items()) or "none")),
        _comment(f"base_link is the description's reference frame R; gravity there is "
                 f"[{_numbers(gravity)}] m/s^2 (URDF cannot carry gravity)"),
    ]
    if any(j.drive is not None for j in desc.joints):
        lines.append(_comment("URDF cannot carry the reflected rotor inertia Gr^2 Ma of the drives: each "
                              "driven joint's comment gives its value, to be set as the simulator's armature"))
    lines += [
        f'<robot name={_attr(desc.name)}>',
        '  <material name="robogen_grey"><color rgba="0.6 0.6 0.65 1.0"/></material>',
    ]
    for link in links:
        lines += _link_text(link, visuals[link.name])
    for joint in joints:
        lines += _joint_text(joint)
    lines.append('</robot>')
    # ASCII only (titles may hold any text): character references are valid XML everywhere
    return ("\n".join(lines) + "\n").encode("ascii", "xmlcharrefreplace").decode("ascii")
