"""The robot description: frozen records of a validated robot file.

:mod:`generator.describe.loader` builds them from YAML (the schema is in
``robots/README.md``). Units are SI and radians.

Symbolic fields (DH entries, centres of mass, inertias, drive data) are
SymPy expressions over the robot's named parameters; the joint variable of
joint ``i`` is the symbol ``q<i>`` (1-based, as in DH tables).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import sympy as sp

Convention = Literal["modified", "standard"]
JointType = Literal["revolute", "prismatic"]

#: Symbol marking the joint variable in a DH row of the robot file.
JOINT_MARKER = "q"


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
    """A joint and the link it moves."""

    name: str
    type: JointType
    dh: DHRow
    limits: Limits
    inertial: Inertial
    friction: Friction
    drive: Drive | None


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

    def default_substitutions(self) -> dict[sp.Symbol, sp.Expr]:
        """Parameter symbol -> exact default value, for numeric evaluation."""
        return {p.symbol: sp.nsimplify(p.default, rational=True) for p in self.parameters}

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
