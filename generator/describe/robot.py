"""The robot description: frozen records of a validated robot file.

:mod:`generator.describe.loader` builds them from YAML (the schema is in
``robots/README.md``). Units are SI and radians.

Symbolic fields (DH entries, centres of mass, inertias, drive data) are
SymPy expressions over the robot's named parameters; the joint variable of
joint ``i`` is the symbol ``q<i>`` (1-based, as in DH tables).
"""

from __future__ import annotations

import functools

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import sympy as sp

#: How joints are placed: DH rows (modified, Craig; standard, Paul) or URDF-style
#: origins and axes ("urdf"). One robot file uses one form for all its joints.
Convention = Literal["modified", "standard", "urdf"]
JointType = Literal["revolute", "prismatic"]

#: Symbol marking the joint variable in a DH row of the robot file.
JOINT_MARKER = "q"


@functools.lru_cache(maxsize=4096)
def exact_value(value: float) -> sp.Expr:
    """The rational SymPy number of a float (``nsimplify(value, rational=True)``,
    e.g. 0.0458 -> 229/5000), memoised: it takes about 8 ms a call, and a
    scenario's gains ask for every parameter of the robot once per joint."""
    return sp.nsimplify(value, rational=True)


def joint_symbol(index: int) -> sp.Symbol:
    """Joint variable of joint ``index`` (1-based): ``q1``, ``q2``, ..."""
    return sp.Symbol(f"q{index}", real=True)


def parameter_symbol(name: str) -> sp.Symbol:
    """The SymPy symbol of a named robot parameter."""
    return sp.Symbol(name, real=True)


@dataclass(frozen=True)
class Parameter:
    """A named robot parameter: one slot of the runtime vector ``p[]``."""

    name: str
    default: float
    unit: str = ""
    doc: str = ""

    @property
    def symbol(self) -> sp.Symbol:
        return parameter_symbol(self.name)


@dataclass(frozen=True)
class DHRow:
    """One Denavit-Hartenberg row. In the modified (Craig) convention ``a`` and
    ``alpha`` are a_{i-1}, alpha_{i-1}; in the standard (Paul) one a_i, alpha_i."""

    a: sp.Expr
    alpha: sp.Expr
    d: sp.Expr
    theta: sp.Expr


def rpy_rotation(roll: sp.Expr, pitch: sp.Expr, yaw: sp.Expr) -> sp.Matrix:
    """R = Rz(yaw) Ry(pitch) Rx(roll): fixed-axis X-Y-Z roll, pitch, yaw, as URDF. Shape (3, 3)."""
    return sp.rot_axis3(yaw).T * sp.rot_axis2(pitch).T * sp.rot_axis1(roll).T


def _constant_entry(value: sp.Expr) -> sp.Expr:
    """A constant rotation entry: exact when it is rational (angles that are
    multiples of pi/2), else a 30-digit float, so that cos(2/5) and its kin do
    not reach trigonometric simplification as symbols."""
    if value.free_symbols or value.is_Rational:
        return value
    return sp.Float(value.evalf(30), 30)


def frame_matrix(xyz: tuple[sp.Expr, ...], rpy: tuple[sp.Expr, ...]) -> sp.ImmutableMatrix:
    """The homogeneous transform of an (xyz, rpy) pose. Shape (4, 4)."""
    frame = sp.eye(4)
    frame[:3, :3] = rpy_rotation(*rpy).applyfunc(_constant_entry)
    frame[:3, 3] = sp.Matrix(xyz)
    return sp.ImmutableMatrix(frame)


@dataclass(frozen=True)
class Placement:
    """A joint placed as URDF places it: the fixed transform from the parent
    link frame to this joint's frame (which is the child link frame at q = 0),
    and the unit axis in the joint frame (revolute about it, prismatic along it)."""

    xyz: tuple[sp.Expr, sp.Expr, sp.Expr]
    rpy: tuple[sp.Expr, sp.Expr, sp.Expr]
    axis: tuple[sp.Expr, sp.Expr, sp.Expr]

    def origin(self) -> sp.ImmutableMatrix:
        """Parent link frame -> joint frame at q = 0. Shape (4, 4)."""
        return frame_matrix(self.xyz, self.rpy)


@dataclass(frozen=True)
class Limits:
    """Joint limits (rad or m, rad/s or m/s, N m or N). None: not given."""

    lower: float
    upper: float
    velocity: float | None = None
    effort: float | None = None


@dataclass(frozen=True)
class Inertial:
    """Mass, centre of mass in the link frame, inertia about the COM in the
    link frame's orientation, as (xx, yy, zz, xy, xz, yz)."""

    mass: sp.Expr
    com: tuple[sp.Expr, sp.Expr, sp.Expr]
    inertia: tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr, sp.Expr, sp.Expr]

    def inertia_matrix(self) -> sp.Matrix:
        """The symmetric 3x3 inertia tensor about the COM."""
        xx, yy, zz, xy, xz, yz = self.inertia
        return sp.Matrix([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])


@dataclass(frozen=True)
class Friction:
    """Joint-side friction: tau_f = viscous*dq + coulomb*sign(dq), with separate
    Coulomb levels for positive and negative velocity (both >= 0)."""

    viscous: sp.Expr = sp.Integer(0)
    coulomb_positive: sp.Expr = sp.Integer(0)
    coulomb_negative: sp.Expr = sp.Integer(0)


@dataclass(frozen=True)
class Drive:
    """A DC motor and gearbox on a joint (thesis I-72..I-75, III-29..III-39).

    Gear ratio Gr = motor angle / joint angle (> 0). Rotor inertia and
    damping are on the motor side; they reflect to the joint as Gr^2 * value.
    The electrical data (Kt, Kb, R, L) are optional: a drive without them can
    only be used as an ideal torque source with reflected inertia.
    """

    rotor_inertia: sp.Expr
    gear_ratio: sp.Expr
    rotor_damping: sp.Expr = sp.Integer(0)
    torque_constant: sp.Expr | None = None
    back_emf_constant: sp.Expr | None = None
    resistance: sp.Expr | None = None
    inductance: sp.Expr | None = None
    current_limit: float | None = None
    voltage_limit: float | None = None

    @property
    def has_electrical(self) -> bool:
        return self.torque_constant is not None and self.resistance is not None


@dataclass(frozen=True)
class Joint:
    """A joint and the link it moves. Exactly one of ``dh`` and ``placement``
    is set, as the robot's convention says."""

    name: str
    type: JointType
    dh: DHRow | None
    limits: Limits
    inertial: Inertial
    friction: Friction
    drive: Drive | None
    placement: Placement | None = None


@dataclass(frozen=True)
class RobotDescription:
    """A validated robot: kinematics, inertial data, drives and parameters."""

    name: str
    title: str
    convention: Convention
    parameters: tuple[Parameter, ...]
    joints: tuple[Joint, ...]
    gravity: tuple[sp.Expr, sp.Expr, sp.Expr]
    base: sp.ImmutableMatrix
    tool: sp.ImmutableMatrix
    source: str
    sha256: str
    notes: str = ""
    references: tuple[str, ...] = field(default=())
    task_space: tuple[str, ...] = field(default=())
    #: why the file is not a physical body (empty for a physical file): with
    #: a reason, the loader skips the inertia triangle inequality, e.g. the
    #: thesis' III-25 tensors diag(0, 0, I_i)
    non_physical: str = ""
    #: with a parameter overlay (:mod:`.overlay`): ``FILE (sha256 HEX)`` of the
    #: overlay, and the robot file's own sha256 (``sha256`` is then the
    #: identity of file and overlay together); empty without one
    overlay: str = ""
    derivation_sha256: str = ""

    @property
    def derivation_key(self) -> str:
        """The sha256 the symbolic derivation is cached by: the robot file's
        (an overlay changes defaults only, which no derivation reads)."""
        return self.derivation_sha256 or self.sha256

    @property
    def dof(self) -> int:
        return len(self.joints)

    @property
    def parameter_symbols(self) -> tuple[sp.Symbol, ...]:
        return tuple(p.symbol for p in self.parameters)

    @property
    def parameter_defaults(self) -> dict[str, float]:
        return {p.name: p.default for p in self.parameters}

    @property
    def joint_symbols(self) -> tuple[sp.Symbol, ...]:
        return tuple(joint_symbol(i + 1) for i in range(self.dof))

    @property
    def exact_geometry(self) -> bool:
        """True when no joint, base or tool transform holds a float constant
        (DH tables and exact origins such as pi/2). Exact simplification is
        worth its cost only then; measured constants (an imported URDF's
        cos(0.4)) make it slow and gain nothing."""
        matrices = [self.base, self.tool]
        matrices += [j.placement.origin() for j in self.joints if j.placement is not None]
        if any(m.atoms(sp.Float) for m in matrices):
            return False
        for index, joint in enumerate(self.joints):
            if joint.dh is None:
                continue
            at_zero = {joint_symbol(index + 1): 0}
            for angle in (joint.dh.alpha, joint.dh.theta.subs(at_zero)):
                if angle.is_number and not (angle / sp.pi).is_rational:
                    return False  # cos(3/10) would reach simplification as a symbol
        return True

    def default_substitutions(self) -> dict[sp.Symbol, sp.Expr]:
        """Parameter symbol -> exact default value, for numeric evaluation."""
        return {p.symbol: exact_value(p.default) for p in self.parameters}

    def defaults_of(self, *expressions: sp.Expr) -> dict[sp.Symbol, sp.Expr]:
        """:meth:`default_substitutions` of the parameters ``expressions`` name
        only (each exact value costs milliseconds: a scenario needs a few)."""
        named = set().union(*(sp.sympify(e).free_symbols for e in expressions))
        return {p.symbol: exact_value(p.default) for p in self.parameters if p.symbol in named}

    def parameter_vector(self, overrides: Mapping[str, float] | None = None) -> np.ndarray:
        """The parameter vector p in declaration order, defaults unless overridden.

        Raises:
            KeyError: an override names no parameter of this robot.
        """
        values = dict(self.parameter_defaults)
        for key, value in (overrides or {}).items():
            if key not in values:
                raise KeyError(key)
            values[key] = float(value)
        return np.array([values[p.name] for p in self.parameters], dtype=float)
