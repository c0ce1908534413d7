"""Build an independent Pinocchio model from a robot description.

Pinocchio (``pip install pin``) is a test dependency only: it is the
independent implementation the symbolic dynamics are compared with. The
model is built here from the description's numbers with this file's own few
lines, reusing no derivation code: each DH row becomes a Pinocchio joint
placement (modified: the joint sits at frame i; standard: at frame i-1, and
the link frame i is the body placement on that joint), each joint is
revolute about or prismatic along its local z, and each body's mass, COM and
inertia are handed to Pinocchio in the link frame, so that Pinocchio moves
them into the joint frame itself. Rotor inertia reflected through the gear
(Gr^2 Ma) is Pinocchio's ``armature``.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import sympy as sp

from generator.describe import RobotDescription


def _value(expr, subs: dict) -> float:
    return float(sp.sympify(expr).xreplace(subs))


def _rx(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def _rz(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def _se3(rotation: np.ndarray = np.eye(3), translation=(0.0, 0.0, 0.0)) -> pin.SE3:
    return pin.SE3(rotation, np.asarray(translation, dtype=float))


def _row(joint, q_symbol, subs: dict) -> tuple[float, float, float, float]:
    """(a, alpha, d, theta) of a DH row with the joint variable at zero."""
    at_zero = dict(subs)
    at_zero[q_symbol] = 0
    dh = joint.dh
    return tuple(_value(v, at_zero) for v in (dh.a, dh.alpha, dh.d, dh.theta))


def _frame(table) -> pin.SE3:
    return pin.SE3(np.array(table, dtype=float))


def tool_placement(desc: RobotDescription, p: np.ndarray | None = None) -> pin.SE3:
    """The tool frame E in the last Pinocchio joint's frame."""
    subs = _substitutions(desc, p)
    tool = _frame(np.array(sp.Matrix(desc.tool).xreplace(subs).evalf(30).tolist(), dtype=float))
    if desc.convention in ("modified", "urdf"):
        return tool
    a, alpha, d, theta = _row(desc.joints[-1], desc.joint_symbols[-1], subs)
    return _standard_tail(a, alpha, d, theta) * tool


def _standard_tail(a: float, alpha: float, d: float, theta: float) -> pin.SE3:
    """Rz(theta0) Tz(d0) Tx(a) Rx(alpha) of a standard row, the joint motion
    (about or along z, which commutes with these z offsets) taken out."""
    return _se3(_rz(theta)) * _se3(translation=(0, 0, d)) * _se3(translation=(a, 0, 0)) * _se3(_rx(alpha))


def _substitutions(desc: RobotDescription, p: np.ndarray | None) -> dict:
    values = desc.parameter_vector() if p is None else np.asarray(p, dtype=float)
    return {s: sp.Float(v, 30) for s, v in zip(desc.parameter_symbols, values)}


def build_pinocchio_model(desc: RobotDescription, p: np.ndarray | None = None) -> pin.Model:
    """A ``pin.Model`` of ``desc`` with parameter vector ``p`` (defaults if None)."""
    subs = _substitutions(desc, p)
    model = pin.Model()
    model.name = desc.name
    base = _frame(np.array(sp.Matrix(desc.base).xreplace(subs).evalf(30).tolist(), dtype=float))
    placement = base  # of the next joint, in the previous joint's frame
    parent = 0
    armature = []
    for index, joint in enumerate(desc.joints):
        if desc.convention == "urdf":
            parent = _add_placed_joint(model, parent, placement, joint, index, subs)
            armature.append(_armature(joint, subs))
            placement = pin.SE3.Identity()
            continue
        a, alpha, d, theta = _row(joint, desc.joint_symbols[index], subs)
        if desc.convention == "modified":
            placement = placement * _se3(translation=(a, 0, 0)) * _se3(_rx(alpha)) \
                * _se3(translation=(0, 0, d)) * _se3(_rz(theta))
            link_in_joint = pin.SE3.Identity()
        else:
            link_in_joint = _standard_tail(a, alpha, d, theta)
        kind = pin.JointModelRZ() if joint.type == "revolute" else pin.JointModelPZ()
        parent = model.addJoint(parent, kind, placement, f"joint{index + 1}")
        inertial = joint.inertial
        xx, yy, zz, xy, xz, yz = (_value(v, subs) for v in inertial.inertia)
        tensor = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
        com = np.array([_value(v, subs) for v in inertial.com])
        model.appendBodyToJoint(parent, pin.Inertia(_value(inertial.mass, subs), com, tensor), link_in_joint)
        armature.append(_armature(joint, subs))
        placement = pin.SE3.Identity() if desc.convention == "modified" else link_in_joint
    model.armature = np.array(armature)
    model.gravity.linear = np.array([_value(v, subs) for v in desc.gravity])
    return model


def _armature(joint, subs: dict) -> float:
    drive = joint.drive
    return 0.0 if drive is None else _value(drive.gear_ratio, subs) ** 2 * _value(drive.rotor_inertia, subs)


def _add_placed_joint(model: pin.Model, parent: int, before: pin.SE3, joint, index: int, subs: dict) -> int:
    """A joint of the origin (URDF) form: Pinocchio's own rpy convention places
    it, an unaligned joint model takes its axis, and the body sits in its frame."""
    placement = joint.placement
    rotation = pin.rpy.rpyToMatrix(*[_value(v, subs) for v in placement.rpy])
    origin = before * _se3(rotation, [_value(v, subs) for v in placement.xyz])
    axis = np.array([_value(v, subs) for v in placement.axis])
    kind = (pin.JointModelRevoluteUnaligned(axis) if joint.type == "revolute"
            else pin.JointModelPrismaticUnaligned(axis))
    parent = model.addJoint(parent, kind, origin, joint.name)
    inertial = joint.inertial
    xx, yy, zz, xy, xz, yz = (_value(v, subs) for v in inertial.inertia)
    tensor = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    com = np.array([_value(v, subs) for v in inertial.com])
    model.appendBodyToJoint(parent, pin.Inertia(_value(inertial.mass, subs), com, tensor), pin.SE3.Identity())
    return parent


def joint_viscous(desc: RobotDescription, p: np.ndarray | None = None) -> np.ndarray:
    """Viscous friction at each joint: the joint's own plus the rotor's, Gr^2 Va."""
    subs = _substitutions(desc, p)
    result = []
    for joint in desc.joints:
        value = _value(joint.friction.viscous, subs)
        if joint.drive is not None:
            value += _value(joint.drive.gear_ratio, subs) ** 2 * _value(joint.drive.rotor_damping, subs)
        result.append(value)
    return np.array(result)
