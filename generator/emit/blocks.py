"""Plan the controller and trajectory blocks of a checked robot model.

The blocks are generic algorithms laid out per robot (fixed sizes, default
gains from the model): :class:`BlocksPlan` carries the numbers as C literal
strings for ``templates/blocks/``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..verify.checks import CheckedModel
from ..control.gains import ADAPTATION_SLOWDOWN, controller_gains, inertia_bounds, payload_adaptation_gain
from ..derive.dynamics.regressor import LINK_PARAMETERS, point_mass_parameters
from ..derive.kinematics import TASK_ROWS
from ..derive.model import NumericModel
from ..identify.fourier import MAX_HARMONICS
from .kernels import c_closed_form_name, c_double
from .provenance import Provenance, provenance_of

#: closed-loop pole of the model-based default gains (the thesis' omega_j, IV.5.1)
DEFAULT_OMEGA = 50.0
#: largest damping factor of the task-space inverse (m)
TASK_LAMBDA_MAX = 0.05
#: most parameters the adaptive controller adapts: the last link's standard ones
MAX_ADAPT = len(LINK_PARAMETERS)


@dataclass(frozen=True)
class BlocksPlan:
    provenance: Provenance
    ntp: int
    task_position_rows: str
    task_position_names: str
    redundant: bool
    pd_kp: str
    pd_kd: str
    pid_kp: str
    pid_ki: str
    pid_kd: str
    ctc_kp: str
    ctc_kd: str
    u_max: str
    i_max: str
    v_max: str
    torque_per_amp: str
    w0: str
    lambda_max: str
    #: whether the task rows include orientation rows (3..5 = rx, ry, rz): only then are the
    #: pose blocks (ctc_pose) emitted
    has_pose: bool
    npose: int  #: count of task_pose_rows
    task_pose_rows: str  #: C initialiser of all task rows (position, then orientation)
    task_pose_names: str
    pose_redundant: bool
    pose_w0: str  #: w0 of the damped inverse on all task rows (mixed units, see manipulability_threshold)
    closed_form: bool
    gains_note: str
    revolute: str  #: C initialiser: 1 for each revolute joint, 0 for a prismatic one
    adaptive_lambda: str  #: Slotine-Li Lambda per joint (1/s)
    adaptive_kd: str  #: K_D per joint (N m s/rad)
    adaptive_gamma: str  #: the payload mass estimate's gain
    adaptation_off: bool  #: the default gain is 0: the payload's weight loads no joint
    adaptation_slowdown: str  #: the estimate settles at omega / this (gains.ADAPTATION_SLOWDOWN)
    adaptive_theta_max: str  #: the largest payload estimate (kg): ten times the last link's mass
    payload_basis: str  #: the last link's standard parameters of 1 kg at the tool origin
    max_harmonics: int = MAX_HARMONICS  #: size of the excitation trajectory's coefficient tables
    max_adapt: int = MAX_ADAPT  #: size of the adaptive controller's estimate tables


def task_position_rows(model) -> list[int]:
    """Rows (0..2 = x, y, z) of the position task of the task-space blocks."""
    return [r for r in model.kin.task_rows if r < 3] or [0, 1, 2]


def task_pose_rows(model) -> list[int]:
    """All task rows of the pose blocks: the position rows, then the
    orientation rows (3..5 = rx, ry, rz) of ``model.kin.task_rows``."""
    return task_position_rows(model) + [r for r in model.kin.task_rows if r >= 3]


def manipulability_threshold(model, samples: int = 200, rows: list[int] | None = None) -> float:
    """Default w0 of the damped task-space inverse: 5 % of the largest
    manipulability sqrt(det(J_t J_t^T)) of the rows ``rows`` (default: the
    position rows) found at seeded random configurations.

    With orientation rows the determinant mixes units (m for the position
    rows, rad for the angular ones: m^(2 k) for k position rows); the
    threshold is taken relative to the same robot's own largest value, so it
    is a fraction of what the arm reaches, not an absolute number, and is
    kept separate from the position-only w0 of ctc_task."""
    desc = model.desc
    rows = task_position_rows(model) if rows is None else rows
    numeric = NumericModel(model)
    rng = np.random.default_rng(0)
    lower = np.array([max(j.limits.lower, -np.pi) for j in desc.joints])
    upper = np.array([min(j.limits.upper, np.pi) for j in desc.joints])
    best = 0.0
    for _ in range(samples):
        jac = numeric.evaluate("jacobian", q=rng.uniform(lower, upper))[rows, :]
        best = max(best, float(np.sqrt(max(np.linalg.det(jac @ jac.T), 0.0))))
    return float(f"{0.05 * best:.6g}")


def _join(values: list[float]) -> str:
    """C literals rounded to 12 significant digits: gains come out of a
    numeric optimisation whose last bits depend on libm, and must not make
    the generated files differ between machines."""
    return ", ".join(c_double(float(f"{v:.12g}")) for v in values)


def plan_blocks(checked: CheckedModel, *, source: str) -> BlocksPlan:
    """Default gains, limits and task-space settings of one robot's blocks."""
    model = checked.model
    desc = model.desc
    subs = desc.default_substitutions()
    bounds = inertia_bounds(model)  # shared by the PD and PID gains
    pd = controller_gains(model, "pd", DEFAULT_OMEGA, bounds=bounds)
    pid = controller_gains(model, "pid", DEFAULT_OMEGA, bounds=bounds)
    ctc = controller_gains(model, "ctc", DEFAULT_OMEGA)
    adaptive = controller_gains(model, "adaptive", DEFAULT_OMEGA, bounds=bounds)
    adaptive_kd = [g.kd for g in adaptive]
    basis = [float(value.subs(subs)) for value in point_mass_parameters(desc)]
    last_mass = float(desc.joints[-1].inertial.mass.subs(subs))
    try:
        gamma = payload_adaptation_gain(model, adaptive_kd, DEFAULT_OMEGA)
    except ValueError:  # the payload's weight loads no joint: the default adapts nothing
        gamma = 0.0
    i_max, v_max, per_amp, u_max = [], [], [], []
    for joint in desc.joints:
        drive = joint.drive
        if drive is not None and drive.torque_constant is not None:
            k = float((drive.gear_ratio * drive.torque_constant).subs(subs))
        else:
            k = 0.0
        current = drive.current_limit if drive is not None and drive.current_limit else 0.0
        voltage = drive.voltage_limit if drive is not None and drive.voltage_limit else 0.0
        per_amp.append(k)
        i_max.append(current)
        v_max.append(voltage)
        u_max.append(k * current)
    rows = task_position_rows(model)
    w0 = manipulability_threshold(model)
    orientation = [r for r in model.kin.task_rows if r >= 3]
    pose_rows = task_pose_rows(model)
    pose_w0 = manipulability_threshold(model, rows=pose_rows) if orientation else 0.0
    return BlocksPlan(
        provenance=provenance_of(desc, source),
        ntp=len(rows), task_position_rows=", ".join(str(r) for r in rows),
        task_position_names=", ".join("xyz"[r] for r in rows), redundant=desc.dof > len(rows),
        pd_kp=_join([g.kp for g in pd]), pd_kd=_join([g.kd for g in pd]),
        pid_kp=_join([g.kp for g in pid]), pid_ki=_join([g.ki for g in pid]), pid_kd=_join([g.kd for g in pid]),
        ctc_kp=c_double(ctc[0].kp), ctc_kd=c_double(ctc[0].kd),
        u_max=_join(u_max), i_max=_join(i_max), v_max=_join(v_max), torque_per_amp=_join(per_amp),
        w0=c_double(w0), lambda_max=c_double(TASK_LAMBDA_MAX),
        has_pose=bool(orientation),
        npose=len(pose_rows), task_pose_rows=", ".join(str(r) for r in pose_rows),
        task_pose_names=", ".join(TASK_ROWS[r] for r in pose_rows),
        pose_redundant=desc.dof > len(pose_rows), pose_w0=c_double(pose_w0),
        closed_form=c_closed_form_name(desc) is not None,
        gains_note=f"IV.4 and Table 4.4 with omega = {DEFAULT_OMEGA:g} rad/s; computed torque I-82 with zeta = 1",
        revolute=", ".join("1" if j.type == "revolute" else "0" for j in desc.joints),
        adaptive_lambda=_join([g.kp for g in adaptive]), adaptive_kd=_join(adaptive_kd),
        adaptive_gamma=_join([gamma]), adaptation_off=gamma == 0.0,
        adaptation_slowdown=f"{ADAPTATION_SLOWDOWN:g}",
        adaptive_theta_max=_join([10.0 * last_mass]), payload_basis=_join(basis),
    )
