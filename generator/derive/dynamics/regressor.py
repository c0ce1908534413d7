"""The dynamic regressor tau = Y(q, dq, ddq) pi (issue 13), from the
linearity of the Newton-Euler recursion in the inertial parameters.

Per link i, in its joint frame J_i (:mod:`.chain`: z the joint axis, the
origin on it, as Pinocchio's joint frames), the ten standard parameters

    pi_i = [m, mx, my, mz, xx, xy, xz, yy, yz, zz]

are the mass, the first moment m c (c the centre of mass in J_i) and the
inertia tensor about J_i's origin (not about the centre of mass):
I_o = I_c + m (c^T c 1 - c c^T). The wrench of link i about its origin,

    f_i = m ddp_i + dw_i x (m c) + w_i x (w_i x (m c))
    n_i = I_o dw_i + w_i x (I_o w_i) + (m c) x ddp_i

is linear in pi_i with coefficients from the forward recursion alone
(:func:`.newton_euler.forward_pass`); the backward recursion I-61..I-63
carries each link's coefficient block to the joints before it. Per joint j
the drive and friction terms of the model follow:

    ia_j  reflected rotor inertia Gr^2 Ma      column ddq_j
    fv_j  viscous V + Gr^2 Va                  column dq_j
    fc_j  Coulomb (c+ + c-)/2                  column sign(dq_j)
    fo_j  Coulomb asymmetry (c+ - c-)/2        column sign(dq_j)^2

each present only when the robot file gives the joint that term (a zero
column would only add an unidentifiable parameter), unless the caller asks
for the viscous and Coulomb columns of every joint (``friction="all"``:
identification on a rig whose friction the robot file does not know). No expression is
differentiated: the columns are built as coefficients.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

from ...describe.robot import RobotDescription
from ..fastsym import matmul
from ..kinematics import KinematicModel, acceleration_symbol
from .chain import JointFrame, joint_frames
from .model import drive_terms
from .newton_euler import LinkMotion, _zero_aware_cross, forward_pass

#: the standard parameters of one link, in column order
LINK_PARAMETERS = ("m", "mx", "my", "mz", "xx", "xy", "xz", "yy", "yz", "zz")
#: (row, column) of the inertia entries xx, xy, xz, yy, yz, zz
_INERTIA_ENTRIES = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


@dataclass(frozen=True)
class Regressor:
    """tau = matrix * values.

    Attributes:
        matrix: Y(q, dq, ddq), (n, len(names)).
        names: the parameters, e.g. ``m1``, ``mx1``, ..., ``ia1``, ``fv1``, ``fc1``.
        values: pi as expressions of the robot's parameters p, (len(names), 1).
        links: how many leading columns are rigid-body ones (10 per link).
    """

    matrix: sp.ImmutableMatrix
    names: tuple[str, ...]
    values: sp.ImmutableMatrix
    links: int

    @property
    def rigid(self) -> sp.Matrix:
        """The rigid-body columns (10 per link, Pinocchio's block structure)."""
        return sp.Matrix(self.matrix)[:, :10 * self.links]


def _skew(v: sp.Matrix) -> sp.Matrix:
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def link_wrench_columns(link: LinkMotion) -> tuple[sp.Matrix, sp.Matrix]:
    """(F, N), each (3, 10): f_i = F pi_i and n_i = N pi_i, the link's force
    and moment about its frame origin (module docstring)."""
    w, dw, ddp = link.omega, link.domega, link.ddp
    force = sp.zeros(3, 10)
    moment = sp.zeros(3, 10)
    force[:, 0] = ddp
    for k in range(3):
        unit = sp.zeros(3, 1)
        unit[k] = 1
        force[:, 1 + k] = _zero_aware_cross(dw, unit) + _zero_aware_cross(w, _zero_aware_cross(w, unit))
        moment[:, 1 + k] = _zero_aware_cross(unit, ddp)
    for k, (a, b) in enumerate(_INERTIA_ENTRIES):
        basis = sp.zeros(3, 3)
        basis[a, b] = basis[b, a] = 1
        moment[:, 4 + k] = matmul(basis, dw) + _zero_aware_cross(w, matmul(basis, w))
    return force, moment


def rigid_regressor(frames: Sequence[JointFrame], links: Sequence[LinkMotion]) -> sp.Matrix:
    """Y of the links, (n, 10 n): block (i, k) maps pi_k to tau_i (zero for i > k)."""
    n = len(frames)
    y = sp.zeros(n, 10 * n)
    for k in range(n):
        force, moment = link_wrench_columns(links[k])
        for i in reversed(range(k + 1)):
            row = moment[2, :] if frames[i].type == "revolute" else force[2, :]
            y[i, 10 * k:10 * k + 10] = row
            if i == 0:
                break
            # carry the wrench into frame i-1, the moment about its origin (I-61, I-62)
            R, p_hat = links[i].rotation, links[i].offset
            force = matmul(R, force)
            moment = matmul(R, moment) + matmul(_skew(p_hat), force)
    return y


def standard_values(frames: Sequence[JointFrame]) -> list[sp.Expr]:
    """pi of every link from the robot's inertial data (in J_i)."""
    values = []
    for frame in frames:
        m, c = frame.mass, frame.com
        inertia = frame.inertia + m * ((c.T * c)[0, 0] * sp.eye(3) - c * c.T)  # about the origin
        values += [m, m * c[0], m * c[1], m * c[2]] + [inertia[a, b] for a, b in _INERTIA_ENTRIES]
    return [sp.expand(v) for v in values]


#: which friction columns :func:`derive_regressor` includes
FRICTION_COLUMNS = ("model", "all")


def derive_regressor(desc: RobotDescription, kin: KinematicModel, friction: str = "model") -> Regressor:
    """The regressor of the whole model: links, drives and friction.

    Args:
        friction: ``model``: the friction terms the robot file gives;
            ``all``: also a viscous and a Coulomb column for every joint
            (their nominal values 0 where the file has none).
    """
    if friction not in FRICTION_COLUMNS:
        raise ValueError(f"friction must be one of {FRICTION_COLUMNS}, got {friction!r}")
    n = desc.dof
    frames = joint_frames(desc)
    ddq = tuple(acceleration_symbol(i + 1) for i in range(n))
    links = forward_pass(frames, kin.dq, ddq, sp.Matrix(desc.gravity))
    columns = [rigid_regressor(frames, links)]
    names = [f"{name}{i + 1}" for i in range(n) for name in LINK_PARAMETERS]
    values = standard_values(frames)
    armature, viscous = drive_terms(desc)
    for j, joint in enumerate(desc.joints):
        plus, minus = joint.friction.coulomb_positive, joint.friction.coulomb_negative
        sign = sp.sign(kin.dq[j])
        terms = [("ia", armature[j], ddq[j]), ("fv", viscous[j], kin.dq[j]),
                 ("fc", (plus + minus) / 2, sign), ("fo", (plus - minus) / 2, sign**2)]
        for name, value, regressand in terms:
            if value == 0 and not (friction == "all" and name in ("fv", "fc")):
                continue
            column = sp.zeros(n, 1)
            column[j] = regressand
            columns.append(column)
            names.append(f"{name}{j + 1}")
            values.append(sp.sympify(value))
    return Regressor(sp.ImmutableMatrix(sp.Matrix.hstack(*columns)), tuple(names),
                     sp.ImmutableMatrix(values), n)


def point_mass_parameters(desc: RobotDescription) -> list[sp.Expr]:
    """The last link's standard parameters (:data:`LINK_PARAMETERS`, in its
    joint frame) of a unit point mass at the tool origin: what a payload of
    m kg there adds to pi_n, per kg. With c the tool origin in J_n,
    [1, c, (c^T c 1 - c c^T) entries xx, xy, xz, yy, yz, zz]."""
    frame = joint_frames(desc)[-1]
    c = (frame.post * sp.Matrix(desc.tool))[:3, 3]
    inertia = (c.T * c)[0, 0] * sp.eye(3) - c * c.T
    return [sp.Integer(1), *c] + [sp.expand(inertia[a, b]) for a, b in _INERTIA_ENTRIES]


#: what each standard parameter is, by its name without the link or joint number, and its unit
#: (revolute joint, prismatic joint); the inertial ones are those of the link in its joint frame
PARAMETER_MEANING: dict[str, tuple[str, str, str]] = {
    "m": ("mass", "kg", "kg"),
    "mx": ("first moment m c_x", "kg m", "kg m"),
    "my": ("first moment m c_y", "kg m", "kg m"),
    "mz": ("first moment m c_z", "kg m", "kg m"),
    "xx": ("inertia I_xx about the frame origin", "kg m^2", "kg m^2"),
    "xy": ("inertia I_xy about the frame origin", "kg m^2", "kg m^2"),
    "xz": ("inertia I_xz about the frame origin", "kg m^2", "kg m^2"),
    "yy": ("inertia I_yy about the frame origin", "kg m^2", "kg m^2"),
    "yz": ("inertia I_yz about the frame origin", "kg m^2", "kg m^2"),
    "zz": ("inertia I_zz about the frame origin", "kg m^2", "kg m^2"),
    "ia": ("reflected rotor inertia Gr^2 Ma", "kg m^2", "kg"),
    "fv": ("viscous friction V + Gr^2 Va", "N m s/rad", "N s/m"),
    "fc": ("Coulomb friction (c+ + c-)/2", "N m", "N"),
    "fo": ("Coulomb asymmetry (c+ - c-)/2", "N m", "N"),
}


def parameter_doc(name: str, desc: RobotDescription) -> str:
    """One line on a standard parameter (``zz2``): what it is, of which link
    or joint, and its unit, e.g. ``inertia I_zz about the frame origin, link
    2 [kg m^2]``."""
    stem = name.rstrip("0123456789")
    index = int(name[len(stem):])
    meaning, revolute, prismatic = PARAMETER_MEANING[stem]
    where = "link" if stem in LINK_PARAMETERS else "joint"
    unit = revolute if desc.joints[index - 1].type == "revolute" else prismatic
    return f"{meaning}, {where} {index} [{unit}]"
