"""The registry of S-function blocks and their ports and dialog parameters.

One :class:`SFunctionBlock` per generated ``sfun_<robot>_<block>.c``. The
port and parameter tables drive both the code (sizes, checks) and the
documentation block at the top of each file, so they cannot disagree.
Sizes are C expressions over the robot's macros (``NQ`` -> ``ROBOT_NQ``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..identify.fourier import MAX_HARMONICS
from .provenance import Provenance


@dataclass(frozen=True)
class Port:
    name: str
    width: str
    doc: str
    feedthrough: bool = True


@dataclass(frozen=True)
class DialogParameter:
    name: str
    size: str
    doc: str


@dataclass(frozen=True)
class SFunctionBlock:
    """One S-function: its template, ports, dialog parameters and rates."""

    name: str
    template: str
    doc: str
    params: tuple[DialogParameter, ...]
    inputs: tuple[Port, ...]
    outputs: tuple[Port, ...]
    sample_times: str
    continuous_states: str = "0"
    #: "orientation": emitted only for robots whose task rows include orientation rows
    #: (the blocks then have ctc_pose_step and the NPOSE macro); "": for every robot
    requires: str = ""


def _task_inverse_parameters(w0: str) -> tuple[DialogParameter, ...]:
    """The task-space computed torques' parameters after their gains."""
    return (DialogParameter("UMAX", "NQ", "output limits (<= 0: none)"),
            DialogParameter("P", "NP", "the controller's model parameters"),
            DialogParameter("W0", "1", w0),
            DialogParameter("LAMBDA_MAX", "1", "largest damping factor"),
            DialogParameter("KD_NULL", "1", "null-space joint damping (redundant arms), 1/s"),
            DialogParameter("TS", "1", "sample time (s)"))


def _basis_parameters(what: str) -> tuple[DialogParameter, ...]:
    """The estimated parameters of the adaptive and RLS blocks: how many, and
    how they map to the last link's standard ones."""
    return (DialogParameter("COUNT", "1", f"{what} parameters k (1..MAX_ADAPT)"),
            DialogParameter("BASIS", "10*MAX_ADAPT", "column j at [10 j]: the last link's standard parameters "
                                                     "per unit of theta_j"))


_CONTROLLER_INPUTS = (
    Port("qd", "NQ", "desired joint positions (rad or m)"),
    Port("dqd", "NQ", "desired joint velocities"),
    Port("q", "NQ", "measured joint positions"),
    Port("dq", "NQ", "measured joint velocities"),
)
_TORQUE_OUT = (
    Port("u", "NQ", "joint torque command (N m or N)"),
    Port("status", "1", "0 ok, 16 saturated (see ROBOT_blocks.h)"),
)
_TRAJ_OUT = (
    Port("qd", "NQ", "desired joint positions"),
    Port("dqd", "NQ", "desired joint velocities"),
    Port("ddqd", "NQ", "desired joint accelerations"),
    Port("rd", "3", "desired tool position (m)"),
    Port("status", "1", "0 ok, 2 unreachable, 17 damped near a singularity, 18 bad timing"),
    Port("drd", "3", "desired tool velocity (m/s)"),
    Port("ddrd", "3", "desired tool acceleration (m/s^2)"),
)
_TRAJ_IN = (
    Port("trigger", "1", "a rising edge (crossing 0.5) starts a new motion from the current desired point"),
    Port("duration", "1", "duration of the next motion (s); <= 0: the TF parameter"),
)
_TIMING = (
    DialogParameter("TF", "1", "motion duration (s)"),
    DialogParameter("DELTA", "1", "blend half-period (s), 4 DELTA <= TF (I.4.1)"),
)

_RESTART_IN = (
    Port("trigger", "1", "a rising edge (crossing 0.5) restarts the motion from the current point"),
    Port("duration", "1", "duration of the restarted motion (s); <= 0: the TF parameter"),
)

BLOCKS: tuple[SFunctionBlock, ...] = (
    SFunctionBlock(
        "plant", "sfunction/plant.c.jinja",
        "the robot with its DC drives: continuous states q, dq and motor currents (I-75, III-35)",
        (DialogParameter("P", "NP", "plant parameters (may differ from the controller's model)"),
         DialogParameter("MODE", "1", "drive: 0 joint torque in, 1 current amplifier (current in, clipped "
                                     "at the limit), 2 voltage in (L di/dt = v - R i - Kb Gr dq)"),
         DialogParameter("Q0", "NQ", "initial joint positions"),
         DialogParameter("DQ0", "NQ", "initial joint velocities")),
        (Port("command", "NQ", "torque (N m), current (A) or voltage (V) per MODE", feedthrough=False),
         Port("disturbance", "NQ", "external joint torque (N m), added to the drive torque", feedthrough=False)),
        (Port("q", "NQ", "joint positions", feedthrough=False),
         Port("dq", "NQ", "joint velocities", feedthrough=False),
         Port("current", "NQ", "motor currents (A): the state in MODE 2, the clipped command in MODE 1, torque / (Gr Kt) in MODE 0", feedthrough=False)),
        "continuous", "3*NQ",
    ),
    SFunctionBlock(
        "pd", "sfunction/pd.c.jinja", "PD controller (I-76, IV.4) with optional derivative filter (IV.8)",
        (DialogParameter("KP", "NQ", "proportional gains"), DialogParameter("KD", "NQ", "derivative gains"),
         DialogParameter("UMAX", "NQ", "output limits (<= 0: none)"),
         DialogParameter("PREDICTIVE", "1", "1: Kd (dqd - dq), 0: -Kd dq"),
         DialogParameter("FILTER_A", "1", "derivative low-pass a/(s+a), rad/s (0: none)"),
         DialogParameter("TS", "1", "sample time (s)")),
        _CONTROLLER_INPUTS, _TORQUE_OUT, "TS",
    ),
    SFunctionBlock(
        "pid", "sfunction/pid.c.jinja", "PID controller (IV.5..IV.7) with anti-windup",
        (DialogParameter("KP", "NQ", "proportional gains"), DialogParameter("KI", "NQ", "integral gains"),
         DialogParameter("KD", "NQ", "derivative gains"), DialogParameter("UMAX", "NQ", "output limits (<= 0: none)"),
         DialogParameter("PREDICTIVE", "1", "1: Kd (dqd - dq), 0: -Kd dq"),
         DialogParameter("FILTER_A", "1", "derivative low-pass a/(s+a), rad/s (0: none)"),
         DialogParameter("TS", "1", "sample time (s)")),
        _CONTROLLER_INPUTS, _TORQUE_OUT, "TS",
    ),
    SFunctionBlock(
        "ctc", "sfunction/ctc.c.jinja", "computed torque in joint space (I-80, I-81)",
        (DialogParameter("KP", "NQ", "servo stiffness (1/s^2)"), DialogParameter("KD", "NQ", "servo damping (1/s)"),
         DialogParameter("UMAX", "NQ", "output limits (<= 0: none)"),
         DialogParameter("P", "NP", "the controller's model parameters"),
         DialogParameter("TS", "1", "sample time (s)")),
        (*_CONTROLLER_INPUTS, Port("ddqd", "NQ", "desired joint accelerations")), _TORQUE_OUT, "TS",
    ),
    SFunctionBlock(
        "adaptive", "sfunction/adaptive.c.jinja",
        "adaptive computed torque (Slotine and Li 1987): the last link's parameters adapted online, "
        "by default the mass of a payload at the tool",
        (DialogParameter("LAMBDA", "NQ", "sliding-surface gains Lambda (1/s): s = (dqd - dq) + Lambda (qd - q)"),
         DialogParameter("KD", "NQ", "K_D (N m s/rad or N s/m)"),
         DialogParameter("UMAX", "NQ", "output limits (<= 0: none)"),
         DialogParameter("P", "NP", "the controller's nominal model parameters"),
         *_basis_parameters("adapted"),
         DialogParameter("GAMMA", "MAX_ADAPT", "adaptation gains"),
         DialogParameter("THETA0", "MAX_ADAPT", "initial estimates"),
         DialogParameter("THETA_MIN", "MAX_ADAPT", "lower bounds of the estimates (projection)"),
         DialogParameter("THETA_MAX", "MAX_ADAPT", "upper bounds of the estimates (projection)"),
         DialogParameter("TS", "1", "sample time (s)")),
        (*_CONTROLLER_INPUTS, Port("ddqd", "NQ", "desired joint accelerations")),
        (Port("u", "NQ", "joint torque command (N m or N)"),
         Port("status", "1", "0 ok, 6 bad input (u = 0), 16 saturated, 18 bad timing, 19 an estimate at its bound"),
         Port("theta", "MAX_ADAPT", "the estimates used for this output (the first COUNT)")),
        "TS",
    ),
    SFunctionBlock(
        "rls", "sfunction/rls.c.jinja",
        "online identification: recursive least squares with a forgetting factor on the dynamic "
        "regressor, the last link's parameters along a basis (by default a payload's mass at the tool)",
        (DialogParameter("LAMBDA", "1", "forgetting factor in (0, 1]: memory TS / (1 - LAMBDA)"),
         DialogParameter("P0", "1", "initial covariance P = P0 I (units of theta squared)"),
         DialogParameter("TRACE_MAX", "1", "bound of trace(P): forgetting stops there (anti-windup)"),
         *_basis_parameters("estimated"),
         DialogParameter("THETA0", "MAX_ADAPT", "initial estimates"),
         DialogParameter("FILTER_A", "1", "low-pass a/(s+a) on q, dq and tau, rad/s (0: none)"),
         DialogParameter("P", "NP", "the nominal model parameters"),
         DialogParameter("TS", "1", "sample time (s)")),
        (Port("q", "NQ", "measured joint positions"), Port("dq", "NQ", "measured joint velocities"),
         Port("tau", "NQ", "joint torque held over the last sample (the previous command, or Kt Gr times a "
                           "current sampled with q)")),
        (Port("theta", "MAX_ADAPT", "the estimates after this sample (the first COUNT)"),
         Port("status", "1", "0 ok, 5 P not positive, 6 bad input, 7 overflow, 18 bad timing, "
                             "20 not excited (P at its trace bound)")),
        "TS",
    ),
    SFunctionBlock(
        "dpid", "sfunction/dpid.c.jinja", "digital PID: difference equation (IV.11) or Tustin form (IV.17)",
        (DialogParameter("KP", "NQ", "proportional gains"), DialogParameter("KI", "NQ", "integral gains"),
         DialogParameter("KD", "NQ", "derivative gains"), DialogParameter("UMAX", "NQ", "output limits (<= 0: none)"),
         DialogParameter("FORM", "1", "0: difference equation IV.11, 1: Tustin IV.17"),
         DialogParameter("FILTER_A", "1", "derivative low-pass a/(s+a) = N of kd s/(1+s/N), rad/s (0: none)"),
         DialogParameter("TS", "1", "the controller's own sample time (s)")),
        (Port("qd", "NQ", "desired joint positions"), Port("q", "NQ", "measured joint positions")),
        _TORQUE_OUT, "TS",
    ),
    SFunctionBlock(
        "ctc_task", "sfunction/ctc_task.c.jinja",
        "computed torque in task space (I-83..I-86), damped inverse near singular configurations",
        (DialogParameter("KP", "NTP", "servo stiffness per task row (1/s^2)"),
         DialogParameter("KD", "NTP", "servo damping per task row (1/s)"),
         *_task_inverse_parameters("manipulability below which the inverse is damped")),
        (Port("rd", "3", "desired tool position (m)"), Port("drd", "3", "desired tool velocity"),
         Port("ddrd", "3", "desired tool acceleration"), Port("q", "NQ", "measured joint positions"),
         Port("dq", "NQ", "measured joint velocities")),
        (Port("u", "NQ", "joint torque command (N m or N)"),
         Port("status", "1", "0 ok, 16 saturated, 17 damped near a singular configuration")), "TS",
    ),
    SFunctionBlock(
        "ctc_pose", "sfunction/ctc_pose.c.jinja",
        "computed torque on the task pose (I-83..I-86 with orientation rows: the rotation vector of Rd R^T)",
        (DialogParameter("KP", "NPOSE", "servo stiffness per task row, position then orientation (1/s^2)"),
         DialogParameter("KD", "NPOSE", "servo damping per task row (1/s)"),
         *_task_inverse_parameters("manipulability of all task rows below which the inverse is damped")),
        (Port("rd", "3", "desired tool position (m)"), Port("drd", "3", "desired tool velocity (m/s)"),
         Port("ddrd", "3", "desired tool acceleration (m/s^2)"),
         Port("Rd", "9", "desired tool rotation, 3 x 3 column-major"),
         Port("wd", "3", "desired angular velocity, base frame (rad/s)"),
         Port("dwd", "3", "desired angular acceleration, base frame (rad/s^2)"),
         Port("q", "NQ", "measured joint positions"), Port("dq", "NQ", "measured joint velocities")),
        (Port("u", "NQ", "joint torque command (N m or N)"),
         Port("status", "1", "0 ok, 6 bad input (u = 0), 16 saturated, 17 damped near a singular configuration")),
        "TS", requires="orientation",
    ),
    SFunctionBlock(
        "cascade", "sfunction/cascade.c.jinja",
        "cascade regulation (IV.8.6, IV.8.7): outer digital PID on position, inner PI on motor current",
        (DialogParameter("KP", "NQ", "outer proportional gains (N m/rad)"),
         DialogParameter("KI", "NQ", "outer integral gains"), DialogParameter("KD", "NQ", "outer derivative gains"),
         DialogParameter("GAIN", "1", "extra outer loop gain k (IV.8.7.1)"),
         DialogParameter("KP_I", "1", "inner proportional gain (V/A); thesis 1"),
         DialogParameter("KI_I", "1", "inner integral gain (V/(A s)); thesis 1000"),
         DialogParameter("I_MAX", "NQ", "current limits (A)"), DialogParameter("V_MAX", "NQ", "voltage limits (V)"),
         DialogParameter("TORQUE_PER_AMP", "NQ", "Gr Kt per joint (N m/A)"),
         DialogParameter("FORM", "1", "outer PID form: 0 difference equation IV.11, 1 Tustin IV.17"),
         DialogParameter("FILTER_A", "1", "outer derivative low-pass a/(s+a), rad/s (0: none)"),
         DialogParameter("TS_OUT", "1", "outer sample time (s); thesis 1e-3"),
         DialogParameter("TS_IN", "1", "inner sample time (s); thesis 1e-4")),
        (Port("qd", "NQ", "desired joint positions"), Port("q", "NQ", "measured joint positions"),
         Port("current", "NQ", "measured motor currents (A)")),
        (Port("voltage", "NQ", "motor voltage command (V)"), Port("i_ref", "NQ", "current references (A)"),
         Port("status", "1", "0 ok, 16 a limit engaged")), "TS_IN,TS_OUT",
    ),
    SFunctionBlock(
        "traj_free", "sfunction/traj_free.c.jinja",
        "free trajectory (IV.4 a): joint-space blends between the IK solutions of two tool positions",
        (DialogParameter("START", "3", "initial tool position (m)"), DialogParameter("GOAL", "3", "first goal (m)"),
         *_TIMING, DialogParameter("BRANCH", "1", "IK branch (closed form) or -1: nearest"),
         DialogParameter("P", "NP", "model parameters for the IK"), DialogParameter("TS", "1", "sample time (s)")),
        (_TRAJ_IN[0], Port("goal", "3", "goal of the next motion (m)"), _TRAJ_IN[1]), _TRAJ_OUT, "TS",
    ),
    SFunctionBlock(
        "traj_circle", "sfunction/traj_circle.c.jinja",
        "imposed circular-arc trajectory: the tool turns about AXIS through CENTER by SWEEP, IK at every sample",
        (DialogParameter("CENTER", "3", "a point on the circle's axis (m)"),
         DialogParameter("AXIS", "3", "axis direction (right-hand rule gives the sense of SWEEP)"),
         DialogParameter("START", "3", "start point (projected on the circle's plane)"),
         DialogParameter("SWEEP", "1", "swept angle (rad)"), *_TIMING,
         DialogParameter("Q_START", "NQ", "configuration at START (selects the branch)"),
         DialogParameter("P", "NP", "model parameters for the IK"), DialogParameter("TS", "1", "sample time (s)")),
        _RESTART_IN, _TRAJ_OUT, "TS",
    ),
    SFunctionBlock(
        "traj_via", "sfunction/traj_via.c.jinja",
        "joint-space trajectory through via points: quintic segments, continuous up to acceleration",
        (DialogParameter("COUNT", "1", "number of via points (2..16)"),
         DialogParameter("TIMES", "16", "times of the via points (s, increasing; the first COUNT are used)"),
         DialogParameter("POINTS", "16*NQ", "joint positions of the via points, point after point"),
         DialogParameter("P", "NP", "model parameters (for the task-space outputs)"),
         DialogParameter("TS", "1", "sample time (s)")),
        _RESTART_IN, _TRAJ_OUT, "TS",
    ),
    SFunctionBlock(
        "traj_excitation", "sfunction/traj_excitation.c.jinja",
        "exciting trajectory for identification: a finite Fourier series per joint (Swevers 1997), periodic",
        (DialogParameter("PERIOD", "1", "base period T (s)"),
         DialogParameter("HARMONICS", "1", f"harmonics L per joint (1..{MAX_HARMONICS})"),
         DialogParameter("Q0", "NQ", "offsets q0 (rad or m)"),
         DialogParameter("A", "MAX_HARMONICS*NQ", "a_il at [i*MAX_HARMONICS + l-1] (rad/s or m/s), joint after joint"),
         DialogParameter("B", "MAX_HARMONICS*NQ", "b_il, laid out as A"),
         DialogParameter("P", "NP", "model parameters (for the task-space outputs)"),
         DialogParameter("TS", "1", "sample time (s)")),
        (Port("trigger", "1", "a rising edge (crossing 0.5) restarts the series from its phase 0"),),
        _TRAJ_OUT, "TS",
    ),
    SFunctionBlock(
        "traj_line", "sfunction/traj_line.c.jinja",
        "imposed straight-line trajectory (IV.4 b): IK at every sample, dq = J^-1 dr, ddq = J^-1 (ddr - dJ dq)",
        (DialogParameter("START", "3", "initial tool position (m)"), DialogParameter("GOAL", "3", "first goal (m)"),
         *_TIMING, DialogParameter("Q_START", "NQ", "configuration at START (selects the branch)"),
         DialogParameter("P", "NP", "model parameters for the IK"), DialogParameter("TS", "1", "sample time (s)")),
        (_TRAJ_IN[0], Port("goal", "3", "goal of the next motion (m)"), _TRAJ_IN[1]), _TRAJ_OUT, "TS",
    ),
)


@dataclass(frozen=True)
class SFunctionPlan:
    """What an S-function template receives."""

    provenance: Provenance
    block: SFunctionBlock
    c_name: str


def c_size(size: str, upper: str) -> str:
    """``NQ``, ``NP``, ... in a size expression -> the robot's macros."""
    return re.sub(r"\b(NQ|NP|NTP|NPOSE|MAX_HARMONICS|MAX_ADAPT)\b", lambda m: f"{upper}_{m.group(1)}", size)


def _resolve(block: SFunctionBlock, upper: str) -> SFunctionBlock:
    return SFunctionBlock(
        name=block.name, template=block.template, doc=block.doc,
        params=tuple(DialogParameter(p.name, c_size(p.size, upper), p.doc) for p in block.params),
        inputs=tuple(Port(p.name, c_size(p.width, upper), p.doc, p.feedthrough) for p in block.inputs),
        outputs=tuple(Port(p.name, c_size(p.width, upper), p.doc, p.feedthrough) for p in block.outputs),
        sample_times=block.sample_times, continuous_states=c_size(block.continuous_states, upper),
        requires=block.requires,
    )


@dataclass(frozen=True)
class InterfaceMacro:
    """One ``#define`` of the harness binding: a position or a count."""

    name: str
    value: int
    doc: str


def c_identifier(name: str) -> str:
    """A block or parameter name as it appears in a C macro: ``traj_free`` -> ``TRAJ_FREE``."""
    return name.upper()


def parameter_macros(blocks: tuple[SFunctionBlock, ...]) -> list[InterfaceMacro]:
    """``H_<BLOCK>_NPARAMS`` and ``H_<BLOCK>_P_<PARAM>`` of every block: the
    dialog-parameter count and positions the harness passes parameters by."""
    macros = []
    for block in blocks:
        prefix = f"H_{c_identifier(block.name)}"
        macros.append(InterfaceMacro(f"{prefix}_NPARAMS", len(block.params), f"{block.name}: dialog parameters"))
        macros += [InterfaceMacro(f"{prefix}_P_{c_identifier(p.name)}", k, f"{p.name} [{p.size}]")
                   for k, p in enumerate(block.params)]
    return macros


def plan_sfunctions(origin: Provenance, *, orientation_rows: bool = False) -> list[SFunctionPlan]:
    """One plan per S-function block of the registry that the robot has:
    the blocks with ``requires="orientation"`` only when its task rows
    include orientation rows (``orientation_rows``)."""
    have = {"", "orientation"} if orientation_rows else {""}
    return [SFunctionPlan(provenance=origin, block=_resolve(block, origin.upper),
                          c_name=f"sfun_{origin.robot}_{block.name}")
            for block in BLOCKS if block.requires in have]
