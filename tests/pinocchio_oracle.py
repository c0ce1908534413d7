"""Build an independent Pinocchio model from a robot description.

Pinocchio (``pip install pin``) is a test dependency only: it is the
independent implementation the symbolic dynamics are compared with. The
model is built from the description's numbers, not from our symbolic
expressions: joint placements are the constant transforms P_i of the
joint-frame chain (base folded into joint 1), each joint is a revolute or
prismatic joint about/along its local z, and each body carries its mass,
COM and inertia expressed in the joint frame. Rotor inertia reflected
through the gear (Gr^2 Ma) is Pinocchio's ``armature``.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import sympy as sp

from generator.describe import RobotDescription
from generator.derive.dynamics.chain import joint_frames
from generator.derive.dynamics.model import drive_terms


def _numeric(matrix: sp.Matrix, subs: dict) -> np.ndarray:
    return np.array(sp.Matrix(matrix).xreplace(subs).evalf(30).tolist(), dtype=float)


def build_pinocchio_model(desc: RobotDescription, p: np.ndarray | None = None) -> pin.Model:
    """A ``pin.Model`` of ``desc`` with parameter vector ``p`` (defaults if None)."""
    values = desc.parameter_vector() if p is None else np.asarray(p, dtype=float)
    subs = {s: sp.Float(v, 30) for s, v in zip(desc.parameter_symbols, values)}
    model = pin.Model()
    model.name = desc.name
    parent = 0
    for index, frame in enumerate(joint_frames(desc)):
        pre = _numeric(frame.pre, subs)
        # the constant part of the motion Z_i: offset of theta (revolute) or d (prismatic)
        q_sym = desc.joint_symbols[index]
        fixed_motion = _numeric(frame.motion.subs(q_sym, 0), subs)
        placement = pin.SE3(pre @ fixed_motion)
        joint = pin.JointModelRZ() if frame.type == "revolute" else pin.JointModelPZ()
        parent = model.addJoint(parent, joint, placement, f"joint{index + 1}")
        mass = float(sp.sympify(frame.mass).xreplace(subs))
        com = _numeric(frame.com, subs).reshape(3)
        inertia = _numeric(frame.inertia, subs)
        model.appendBodyToJoint(parent, pin.Inertia(mass, com, inertia), pin.SE3.Identity())
    armature, _ = drive_terms(desc)
    model.armature = _numeric(armature, subs).reshape(-1)
    model.gravity.linear = _numeric(sp.Matrix(desc.gravity), subs).reshape(3)
    return model
