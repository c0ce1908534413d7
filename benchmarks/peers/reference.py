"""The reference model of a robot (a ``pin.Model``) and its chain numbers.

Every peer has the semantics of the ``pin.Model`` built by the test oracle
``tests/pinocchio_oracle.py::build_pinocchio_model``. This module builds it
and extracts from it the plain numbers that ``spatial.py`` traces.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from generator.describe import load_description  # noqa: E402
from tests.pinocchio_oracle import build_pinocchio_model  # noqa: E402

from .spatial import Chain, make_joint  # noqa: E402

_KINDS = {"JointModelRZ": "revolute", "JointModelPZ": "prismatic"}


def reference_model(robot_yaml: Path) -> pin.Model:
    """The oracle's ``pin.Model`` for a robot description file (the oracle reads the file)."""
    return build_pinocchio_model(Path(robot_yaml))


def joint_kind(model: pin.Model, index: int) -> str:
    """'revolute' or 'prismatic' for joint ``index`` (1-based, Pinocchio's)."""
    short = model.joints[index].shortname()
    if short not in _KINDS:
        raise ValueError(f"joint {index}: {short} is not supported (only RZ and PZ)")
    return _KINDS[short]


def chain_from_model(model: pin.Model) -> Chain:
    """The chain numbers of ``model``; entries below 1e-14 become exact zeros."""
    if model.nq != model.nv or model.njoints - 1 != model.nv:
        raise ValueError("only chains of 1-DOF joints are supported")
    joints = []
    for i in range(1, model.njoints):
        placement = model.jointPlacements[i]
        body = model.inertias[i]
        joints.append(make_joint(
            parent=int(model.parents[i]) - 1,
            kind=joint_kind(model, i),
            rotation=placement.rotation.tolist(),
            translation=placement.translation.tolist(),
            mass=float(body.mass),
            com=body.lever.tolist(),
            inertia=body.inertia.tolist(),
            armature=float(model.armature[i - 1]),
        ))
    gravity = [float(g) for g in model.gravity.linear]
    return Chain(name=model.name, joints=tuple(joints),
                 gravity=(gravity[0], gravity[1], gravity[2]))


def position_bounds(robot_yaml: Path, model: pin.Model) -> tuple[np.ndarray, np.ndarray]:
    """Sampling bounds for q.

    The model's position limits where finite; the oracle leaves them at
    +-inf, so the description's limits where given; else [-1, 1].
    """
    lower = np.array(model.lowerPositionLimit, dtype=float)
    upper = np.array(model.upperPositionLimit, dtype=float)
    desc = load_description(Path(robot_yaml))
    for k, joint in enumerate(desc.joints):
        if math.isfinite(lower[k]) and math.isfinite(upper[k]) and abs(lower[k]) < 1e300 \
                and abs(upper[k]) < 1e300:
            continue
        lim = joint.limits
        lo, hi = (lim.lower, lim.upper) if lim is not None else (None, None)
        if lo is not None and hi is not None and math.isfinite(lo) and math.isfinite(hi):
            lower[k], upper[k] = lo, hi
        else:
            lower[k], upper[k] = -1.0, 1.0
    return lower, upper
