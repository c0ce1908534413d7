"""Scenarios: a YAML file of one simulation, validated into typed records.

A scenario file (``scenarios/thesis/*.yaml``) names the robot, the
trajectory, the controller, the drive, the solver and the perturbations of
one simulation of the thesis' Chapter IV. :func:`load_scenario` validates it
with the shared reader (every error names the file and the key), resolves
the model-based gains and the initial configuration, and returns a
:class:`Scenario` made of one record per section. Turning it into the
harness' configuration is :func:`generator.simulate.config.harness_config`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp

from ..control.gains import controller_gains, payload_adaptation_gain
from ..derive.dynamics.regressor import point_mass_parameters
from ..derive.ik import closed_form_for, nearest_solution, numeric_ik
from ..derive.model import NumericModel, RobotModel, derive_model
from ..describe.loader import load_description
from ..describe.overlay import ParameterOverlay, apply_overlay
from ..describe.reader import Reader, join_key, parse_yaml, read_bytes
from ..describe.robot import RobotDescription
from ..errors import GeneratorError
from ..identify.fourier import MAX_HARMONICS, FourierTrajectory

SOLVERS = ("ode1", "ode2", "ode4")
DRIVES = ("torque", "current", "voltage")
CONTROLLERS = ("pd", "pid", "dpid", "ctc", "ctc_task", "ctc_pose", "cascade", "adaptive", "none")
TRAJECTORIES = ("free", "line", "circle", "via", "excitation")
DERIVATIVE_FORMS = ("difference", "tustin")
#: How the harness steps a switching PWM bridge (``drive.pwm.stepping``).
PWM_STEPPINGS = ("sampled", "events")
#: Most carrier periods one event-stepped solver step may span (the harness' switching table).
MAX_PWM_PERIODS = 64
#: Most via points of one trajectory (the size of the block's tables).
MAX_VIA_POINTS = 16
#: rad: the default bound on every joint's tracking error |qd - q|; a run
#: beyond it stops with exit status 5 (not with a controller ``none``).
DEFAULT_MAX_TRACKING_ERROR = 0.5

_TOP_KEYS = {"name", "title", "figure", "robot", "trajectory", "controller", "drive", "encoder", "solver",
             "duration", "perturbations", "log_every", "notes", "plant_parameters", "initial",
             "max_tracking_error", "limits", "sensor", "plant_friction", "estimator"}
_TOP_REQUIRED = {"name", "robot", "trajectory", "controller", "duration"}
_TRAJECTORY_KEYS = {"kind", "start", "goal", "goal_q", "duration", "delta", "branch", "sample_time", "center", "axis",
                    "sweep", "times", "points", "period", "q0", "a", "b"}
_CONTROLLER_KEYS = {"kind", "omega", "zeta", "kp", "ki", "kd", "predictive", "filter_a", "sample_time", "orientation",
                    "saturation", "form", "gain", "kp_i", "ki_i", "inner_sample_time", "at", "region", "adaptation"}
_PERTURBATION_KEYS = {"kind", "start", "end", "joint", "value", "time", "mass"}
_LIMIT_KEYS = {"max_steps", "max_log_bytes", "stop_at_joint_limits"}
_ESTIMATOR_KEYS = {"kind", "forgetting", "filter_a", "torque", "initial", "covariance"}
_DRIVE_KEYS = {"mode", "pwm", "current_limit"}
_PWM_KEYS = {"frequency", "voltage", "stepping"}
_ENCODER_KEYS = {"counts", "gear"}
_SOLVER_KEYS = {"method", "step"}
_INITIAL_KEYS = {"q", "dq"}
_SENSOR_KEYS = {"current_noise", "current_quantum", "seed"}
_FRICTION_KEYS = {"viscous", "coulomb"}
_ADAPTATION_KEYS = {"gain", "initial", "max"}
#: Every fixed key the reader accepts, by section (``perturbations[]``: each
#: list item); ``plant_parameters`` and ``controller.region`` take robot
#: parameter and joint names instead. scenarios/README.md documents each one.
SECTION_KEYS: dict[str, frozenset[str]] = {
    "": frozenset(_TOP_KEYS), "trajectory": frozenset(_TRAJECTORY_KEYS), "controller": frozenset(_CONTROLLER_KEYS),
    "controller.adaptation": frozenset(_ADAPTATION_KEYS), "drive": frozenset(_DRIVE_KEYS),
    "drive.pwm": frozenset(_PWM_KEYS), "encoder": frozenset(_ENCODER_KEYS), "solver": frozenset(_SOLVER_KEYS),
    "initial": frozenset(_INITIAL_KEYS), "limits": frozenset(_LIMIT_KEYS), "sensor": frozenset(_SENSOR_KEYS),
    "plant_friction": frozenset(_FRICTION_KEYS), "estimator": frozenset(_ESTIMATOR_KEYS),
    "perturbations[]": frozenset(_PERTURBATION_KEYS),
}
ESTIMATORS = ("rls",)
ESTIMATOR_TORQUES = ("command", "current")
#: Default bounds of one run (override them under ``limits:``).
MAX_STEPS = 10**8
MAX_LOG_BYTES = 1 << 30
#: A rate is an integer multiple of the step within this relative tolerance.
RATE_TOLERANCE = 1e-9
#: Points of a task path checked by IK at load time (besides its ends).
PATH_CHECK_POINTS = 64
#: Samples per period at which an excitation trajectory is checked against the joint limits.
EXCITATION_CHECK_SAMPLES = 4000

Vector = tuple[float, ...]


@dataclass(frozen=True)
class Solver:
    """Fixed-step integration of the plant."""

    method: str  #: ode1, ode2 or ode4
    step: float  #: s
    log_every: int  #: log one row every this many steps


@dataclass(frozen=True)
class RunLimits:
    """Bounds of one run and what to do at the joints' position limits."""

    max_steps: int  #: most base steps of the run
    max_log_bytes: int  #: largest expected log (bytes)
    stop_at_joint_limits: bool  #: end the run when a joint leaves its position limits


@dataclass(frozen=True)
class Circle:
    """A circular task path: centre (m), axis (unit after normalising), swept angle (rad)."""

    center: Vector
    axis: Vector
    sweep: float


@dataclass(frozen=True)
class ViaPoints:
    """Joint-space via points reached at increasing times (s)."""

    times: Vector
    points: tuple[Vector, ...]


@dataclass(frozen=True)
class Trajectory:
    """The reference: task-space start and goal, timing, and the IK branch."""

    kind: str
    start: Vector  #: m, tool position
    goal: Vector  #: m
    duration: float  #: s
    delta: float  #: s, blend time (I.4.1)
    branch: int  #: closed-form IK branch, -1: nearest
    sample_time: float  #: s
    q_start: Vector  #: rad, joint configuration of the start
    circle: Circle | None = None
    via: ViaPoints | None = None
    fourier: FourierTrajectory | None = None  #: the excitation's series (kind excitation)
    #: rad or m: a free trajectory's joint-space goal (``goal_q``); ``goal`` is then its tool position
    goal_q: Vector | None = None

    @property
    def block(self) -> str:
        """The harness' trajectory block: a free motion to a joint-space goal
        is the via block on its two points (``via``), else ``kind``."""
        return "via" if self.goal_q is not None else self.kind


@dataclass(frozen=True)
class CurrentSensor:
    """The rig's current measurement: sampled with the encoder at the
    controller's rate, Gaussian noise, then quantised."""

    noise: float  #: A, standard deviation
    quantum: float  #: A, 0: not quantised
    seed: int


@dataclass(frozen=True)
class PlantFriction:
    """Friction of the plant that the model does not have (the controller
    does not know it): tau_f = -viscous dq - coulomb sign(dq), per joint."""

    viscous: Vector  #: N m s/rad or N s/m
    coulomb: Vector  #: N m or N


@dataclass(frozen=True)
class InitialState:
    q: Vector
    dq: Vector


@dataclass(frozen=True)
class TaskSettings:
    """Task-space computed torque: damping near singularities, null-space damping."""

    manipulability_threshold: float
    lambda_max: float
    kd_null: float


@dataclass(frozen=True)
class CascadeSettings:
    """The inner current loop of the cascade."""

    gain: float
    kp_i: float
    ki_i: float
    inner_sample_time: float  #: s


@dataclass(frozen=True)
class Adaptation:
    """The adaptive controller's estimate: a payload of ``initial`` kg at
    the tool origin, adapted with ``gain`` within [0, ``upper``] kg."""

    basis: Vector  #: the last link's standard parameters of 1 kg at the tool origin
    gain: float
    initial: float  #: kg
    upper: float  #: kg


@dataclass(frozen=True)
class Estimator:
    """An online estimator beside the controller (``estimator:``): recursive
    least squares with forgetting on the measured q, dq and a joint torque,
    estimating a payload's mass at the tool origin (the adaptive basis)."""

    kind: str  #: rls
    basis: Vector  #: the last link's standard parameters of 1 kg at the tool origin
    forgetting: float  #: lambda in (0, 1]
    filter_a: float  #: rad/s, the low-pass on q, dq and tau; 0: none
    torque: str  #: command (the held command) or current (Kt Gr times the sensed current)
    initial: float  #: kg
    covariance: float  #: kg^2, P0 (and the bound of trace(P))


@dataclass(frozen=True)
class Controller:
    kind: str
    kp: Vector
    ki: Vector
    kd: Vector
    u_max: Vector  #: N m per joint; 0: no saturation
    predictive: bool
    filter_a: float
    sample_time: float  #: s
    derivative_form: str | None = None  #: dpid and cascade: difference (IV.11) or tustin (IV.17)
    task: TaskSettings | None = None
    cascade: CascadeSettings | None = None
    omega: float | None = None  #: rad/s, when every gain is model-based (none given in the file)
    zeta: float = 1.0
    orientation: Vector | None = None  #: ctc_pose: desired tool rotation, 3 x 3 column-major
    adaptation: Adaptation | None = None  #: adaptive: kp holds Lambda (1/s), kd K_D


@dataclass(frozen=True)
class Pwm:
    frequency: float  #: Hz; 0: ideal averaging
    voltage: float  #: V, supply
    #: ``sampled``: the carrier is compared with the duty at every solver step;
    #: ``events``: each step is split at the carrier's exact switching instants
    stepping: str = "sampled"


@dataclass(frozen=True)
class Drive:
    mode: str  #: torque, current or voltage
    current_limit: float | None = None  #: A, overrides the robot file's
    pwm: Pwm | None = None


@dataclass(frozen=True)
class Encoder:
    counts: float  #: per motor turn
    gear: float  #: motor turns per joint turn


@dataclass(frozen=True)
class JointEvent:
    """A joint-torque (N m) or H-bridge supply (V) perturbation on [start, end)."""

    kind: str  #: torque or voltage (the supply of the PWM bridge changes by ``value``)
    start: float
    end: float
    joint: int  #: 0-based; -1: every joint
    value: float


@dataclass(frozen=True)
class ParameterEvent:
    """A plant parameter changes at ``time`` (a payload is picked up)."""

    time: float
    index: int
    value: float


@dataclass(frozen=True)
class PayloadEvent:
    """A point mass (kg) at the tool origin from ``time`` (s) on."""

    time: float
    mass: float


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: numbers resolved, gains computed, one record per section."""

    name: str
    source: str
    title: str
    figure: str
    robot: RobotDescription
    duration: float
    solver: Solver
    trajectory: Trajectory
    initial: InitialState
    plant_parameters: Vector
    controller_parameters: Vector
    controller: Controller
    drive: Drive
    encoder: Encoder | None
    joint_events: tuple[JointEvent, ...]
    parameter_events: tuple[ParameterEvent, ...]
    limits: RunLimits
    max_tracking_error: float | None = None  #: rad; None: not checked (controller none)
    sensor: CurrentSensor | None = None
    plant_friction: PlantFriction | None = None
    payload_events: tuple[PayloadEvent, ...] = ()  #: the payloads behind some parameter events
    estimator: Estimator | None = None

    @property
    def step(self) -> float:
        return self.solver.step

    @property
    def steps(self) -> int:
        """Base steps of the run (the harness rounds ``duration / step``)."""
        return int(math.floor(self.duration / self.solver.step + 0.5))

    @property
    def log_columns(self) -> LogColumns:
        """The optional columns its log holds."""
        return LogColumns(pose=self.controller.kind == "ctc_pose",
                          estimates=int(self.controller.adaptation is not None) + int(self.estimator is not None),
                          measured=self.sensor is not None)

    @property
    def expected_log_bytes(self) -> int:
        """An upper bound of the size of ``log.csv``: rows times the widest row."""
        return log_bytes(self.robot.dof, self.steps, self.solver.log_every, self.log_columns)

    @property
    def gains(self) -> dict[str, list[float]] | None:
        c = self.controller
        if c.kind == "none":
            return None
        return {"kp": list(c.kp), "ki": list(c.ki), "kd": list(c.kd)}


# ------------------------------------------------------------------ loading


def load_scenario(path: str | Path, overlay: ParameterOverlay | None = None) -> Scenario:
    """Read and validate a scenario; resolve gains and initial state. With
    ``overlay`` (``sim --params``) its values replace the robot file's
    defaults everywhere: the nominal (controller) parameters, the gains
    designed from the model, and the plant's, which ``plant_parameters``
    still override.

    Raises:
        DescriptionError: invalid scenario (file, key and problem named).
    """
    source = str(path)
    return scenario_from_data(parse_yaml(read_bytes(path), source), source, Path(path).parent, overlay)


def scenario_from_data(data: Any, source: str, folder: Path, overlay: ParameterOverlay | None = None) -> Scenario:
    """:func:`load_scenario` of a parsed scenario file: ``data`` as
    :func:`~generator.describe.reader.parse_yaml` returns it, ``source`` the
    name errors give, ``folder`` the one its ``robot`` path is relative to
    (``sweep`` loads its varied copies of one file this way).

    Raises:
        DescriptionError: invalid scenario (file, key and problem named).
    """
    r = Reader(source)
    top = r.mapping(data, "", _TOP_KEYS, _TOP_REQUIRED)
    name = top["name"]
    if not isinstance(name, str) or not name.replace("_", "").isalnum() or not name.isascii():
        raise r.fail("name", "a scenario name is letters, digits and '_'")
    title = r.free_text(top.get("title", name), "title")
    figure = r.free_text(top.get("figure", ""), "figure")
    r.free_text(top.get("notes", ""), "notes")
    robot_text = r.text(top["robot"], "robot")
    robot_path = (folder / robot_text).resolve()
    if not robot_path.is_file():
        raise r.fail("robot", f"no robot file {robot_path}")
    desc = load_description(robot_path)
    if overlay is not None:
        desc = apply_overlay(desc, overlay)
    model = derive_model(desc)
    numeric = NumericModel(model)
    duration = r.number(top["duration"], "duration", positive=True)
    solver = _read_solver(r, top)
    limits = _read_limits(r, top, desc, duration, solver)
    drive_raw = r.optional_mapping(top, "drive", "drive", _DRIVE_KEYS)
    drive_mode = r.choice(drive_raw.get("mode", "torque"), "drive.mode", DRIVES)
    trajectory = _read_trajectory(r, r.mapping(top["trajectory"], "trajectory", _TRAJECTORY_KEYS, {"kind"}),
                                  desc, numeric)
    initial = _read_initial(r, top, trajectory)
    nominal = desc.parameter_vector()
    plant = _read_plant_parameters(r, top, desc, nominal)
    controller = _read_controller(r, r.mapping(top["controller"], "controller", _CONTROLLER_KEYS, {"kind"}),
                                  model, drive_mode)
    if controller.kind == "ctc_pose" and controller.orientation is None:  # hold the tool's start orientation
        pose = numeric.evaluate("tool_pose", q=np.array(initial.q), p=np.array(nominal))
        controller = replace(controller, orientation=tuple(float(v) for v in pose[:3, :3].reshape(-1, order="F")))
    drive = _read_drive(r, drive_raw, drive_mode)
    encoder = None
    if "encoder" in top:
        enc = r.mapping(top["encoder"], "encoder", _ENCODER_KEYS, _ENCODER_KEYS)
        encoder = Encoder(r.number(enc["counts"], "encoder.counts", positive=True),
                          r.number(enc["gear"], "encoder.gear", positive=True))
    joint_events, parameter_events, payload_events = _read_perturbations(r, top, desc, drive_mode, drive, plant)
    sensor = _read_sensor(r, top)
    estimator = _read_estimator(r, top, desc, controller, sensor)
    plant_friction = _read_plant_friction(r, top, desc.dof)
    max_tracking_error = None if controller.kind == "none" else DEFAULT_MAX_TRACKING_ERROR
    if "max_tracking_error" in top:
        max_tracking_error = r.number(top["max_tracking_error"], "max_tracking_error", positive=True)
    _check_rates(r, solver.step, trajectory, controller, drive)
    scenario = Scenario(
        name=name, source=source, title=title, figure=figure,
        robot=desc, duration=duration, solver=solver, trajectory=trajectory, initial=initial,
        plant_parameters=tuple(float(v) for v in plant), controller_parameters=tuple(float(v) for v in nominal),
        controller=controller, drive=drive, encoder=encoder, joint_events=joint_events,
        parameter_events=parameter_events, limits=limits, max_tracking_error=max_tracking_error,
        sensor=sensor, plant_friction=plant_friction, payload_events=payload_events, estimator=estimator)
    _check_log_size(r, scenario)
    return scenario


@dataclass(frozen=True)
class LogColumns:
    """The optional columns of a harness log."""

    pose: bool = False  #: rot_err (ctc_pose)
    estimates: int = 0  #: theta1 (adaptive) and rls1 (estimator) columns
    measured: bool = False  #: qm1..qmn and im1..imn (sensor)


def log_bytes(dof: int, steps: int, log_every: int, columns: LogColumns = LogColumns()) -> int:
    """Upper bound of the harness log's size (bytes): its header and
    ``steps // log_every + 1`` rows of the widest numbers its formats print
    (``%.12g``: 19 characters, ``%.9g``: 16, ``%d``: 11, each after a comma),
    with the optional ``columns``."""
    widest_row = 16 + 4 * dof * 20 + 3 * dof * 17 + 7 * 17 + 20 + 2 * 12 + 1
    header = 2 + 7 * dof * 6 + 60
    if columns.pose:
        widest_row, header = widest_row + 17, header + 8
    widest_row, header = widest_row + columns.estimates * 20, header + columns.estimates * 8
    if columns.measured:
        widest_row, header = widest_row + dof * (20 + 17), header + 2 * dof * 6
    return header + (steps // log_every + 1) * widest_row


def _read_limits(r: Reader, top: dict[str, Any], desc: RobotDescription, duration: float,
                 solver: Solver) -> RunLimits:
    """The run's bounds (``limits:``), checked against the number of steps
    (the log's size: :func:`_check_log_size`, once its columns are known)."""
    raw = r.optional_mapping(top, "limits", "limits", _LIMIT_KEYS)
    max_steps = r.integer(raw.get("max_steps", MAX_STEPS), "limits.max_steps", 1, 10**15)
    max_log = r.integer(raw.get("max_log_bytes", MAX_LOG_BYTES), "limits.max_log_bytes", 1, 1 << 50)
    stop = r.flag(raw.get("stop_at_joint_limits", False), "limits.stop_at_joint_limits")
    ratio = duration / solver.step
    if not ratio <= max_steps:
        raise r.fail("duration", f"{duration:g} s at solver.step {solver.step:g} s is {ratio:.3g} steps, more than "
                                 f"limits.max_steps = {max_steps:g} (raise it under limits: to run it)")
    steps = int(math.floor(ratio + 0.5))
    if steps < 1:
        raise r.fail("duration", f"{duration:g} s is shorter than one solver.step ({solver.step:g} s)")
    if solver.log_every > steps:
        raise r.fail("log_every", f"{solver.log_every} steps is more than the whole run ({steps} steps): "
                                  "the log would hold only t = 0")
    return RunLimits(max_steps=max_steps, max_log_bytes=max_log, stop_at_joint_limits=stop)


def _check_log_size(r: Reader, scenario: Scenario) -> None:
    size = scenario.expected_log_bytes
    if size > scenario.limits.max_log_bytes:
        raise r.fail("log_every", f"the log would take up to {size / 1e6:.4g} MB, more than limits.max_log_bytes = "
                                  f"{scenario.limits.max_log_bytes} (log less often, or raise the limit under limits:)")


def _check_rate(r: Reader, period: float, key: str, step: float, what: str = "") -> None:
    ratio = period / step
    k = math.floor(ratio + 0.5) if ratio < 1e15 else 0  # also no inf, whose floor is an OverflowError
    if k < 1 or abs(ratio - k) > RATE_TOLERANCE * ratio:
        raise r.fail(key, f"{what or f'{period:g} s'} is not an integer multiple of solver.step {step:g} s")


def _check_rates(r: Reader, step: float, trajectory: Trajectory, controller: Controller, drive: Drive) -> None:
    """Every discrete rate is a whole number of base steps (the harness'
    fixed-step, single-tasking schedule, Table 2.1)."""
    _check_rate(r, trajectory.sample_time, "trajectory.sample_time", step)
    if controller.kind != "none":
        _check_rate(r, controller.sample_time, "controller.sample_time", step)
    if controller.cascade is not None:
        _check_rate(r, controller.cascade.inner_sample_time, "controller.inner_sample_time", step)
    if drive.pwm is not None and drive.pwm.frequency > 0 and drive.pwm.stepping == "sampled":
        period = 1.0 / drive.pwm.frequency
        _check_rate(r, period, "drive.pwm.frequency", step, f"the PWM period 1/{drive.pwm.frequency:g} Hz")
    if drive.pwm is not None and drive.pwm.stepping == "events" and step * drive.pwm.frequency > MAX_PWM_PERIODS:
        raise r.fail("solver.step", f"an event-stepped PWM step spans at most {MAX_PWM_PERIODS} carrier periods, "
                     f"this one {step * drive.pwm.frequency:g}")


def _read_solver(r: Reader, top: dict[str, Any]) -> Solver:
    raw = r.optional_mapping(top, "solver", "solver", _SOLVER_KEYS)
    return Solver(method=r.choice(raw.get("method", "ode1"), "solver.method", SOLVERS),
                  step=r.number(raw.get("step", 1e-4), "solver.step", positive=True),
                  log_every=r.integer(top.get("log_every", 10), "log_every", 1, 10**9))


def _read_trajectory(r: Reader, traj: dict[str, Any], desc: RobotDescription,
                     numeric: NumericModel) -> Trajectory:
    kind = r.choice(traj["kind"], "trajectory.kind", TRAJECTORIES)
    n = desc.dof
    via = circle = fourier = goal_q = None
    if "goal_q" in traj and kind != "free":
        raise r.fail("trajectory.goal_q", f"only a free trajectory takes a joint-space goal, not a {kind} one")
    if kind == "excitation":
        fourier = _read_fourier(r, traj, n)
        q, _, _ = fourier.evaluate(np.array([0.0]))
        first = tuple(float(v) for v in numeric.evaluate("position", q=q[0]).ravel())
        start, goal, duration, delta = first, first, fourier.period, fourier.period / 4
    elif kind == "via":
        via = _read_via(r, traj, n)
        first = tuple(float(v) for v in numeric.evaluate("position", q=np.array(via.points[0])).ravel())
        span = via.times[-1] or 1.0
        start, goal, duration, delta = first, first, span, span / 4
    else:
        for required in ("start", "duration") if "goal_q" in traj else ("start", "duration", "delta"):
            if required not in traj:
                raise r.fail(f"trajectory.{required}", "missing required key")
        start = r.vector(traj["start"], "trajectory.start", 3)
        if kind == "circle":
            for required in ("center", "axis", "sweep"):
                if required not in traj:
                    raise r.fail(f"trajectory.{required}", "missing required key for a circle")
            circle = Circle(center=r.vector(traj["center"], "trajectory.center", 3),
                            axis=r.vector(traj["axis"], "trajectory.axis", 3),
                            sweep=r.number(traj["sweep"], "trajectory.sweep"))
            goal = start
        elif "goal_q" in traj:
            goal_q = _read_goal_q(r, traj, desc)
            goal = tuple(float(v) for v in numeric.evaluate("position", q=np.array(goal_q)).ravel())
        elif "goal" not in traj:
            raise r.fail("trajectory.goal", "missing required key (or goal_q, a joint-space goal)")
        else:
            goal = r.vector(traj["goal"], "trajectory.goal", 3)
        duration = r.number(traj["duration"], "trajectory.duration", positive=True)
        # a joint-space goal is one quintic from rest to rest: no blend
        delta = duration / 4 if goal_q is not None else r.number(traj["delta"], "trajectory.delta", positive=True)
    if 4 * delta > duration:
        raise r.fail("trajectory.delta", f"4 delta = {4 * delta:g} s exceeds the duration {duration:g} s (I.4.1)")
    branch = r.integer(traj.get("branch", -1), "trajectory.branch", -1, 1000)
    sample_time = r.number(traj.get("sample_time", 1e-3), "trajectory.sample_time", positive=True)
    if via is not None:
        q_start = via.points[0]
        for i, q in enumerate(via.points):
            _check_joint_limits(r, desc, q, f"trajectory.points[{i}]")
    elif fourier is not None:
        q_start = _check_fourier_limits(r, desc, fourier)
    else:
        try:
            q_start = _initial_configuration(desc, numeric, start, branch)
        except GeneratorError as exc:
            raise r.fail("trajectory.start", str(exc)) from None
        if goal_q is None:
            _check_path(r, desc, numeric, kind, start, goal, circle, q_start, branch)
        else:
            via = ViaPoints(times=(0.0, duration), points=(q_start, goal_q))
    return Trajectory(kind=kind, start=start, goal=goal, duration=duration, delta=delta, branch=branch,
                      sample_time=sample_time, q_start=q_start, circle=circle, via=via, fourier=fourier,
                      goal_q=goal_q)


def _read_goal_q(r: Reader, traj: dict[str, Any], desc: RobotDescription) -> Vector:
    """A free trajectory's joint-space goal ``goal_q`` (rad or m, one value
    per joint, inside the joint limits), given instead of ``goal``."""
    if "goal" in traj:
        raise r.fail("trajectory.goal_q", "give trajectory.goal (a tool position, m) or trajectory.goal_q "
                                          "(joint positions, rad or m), not both")
    if "delta" in traj:
        raise r.fail("trajectory.delta", "a joint-space goal (goal_q) is reached on one quintic from rest to "
                                         "rest, without a blend: leave delta out")
    goal_q = r.vector(traj["goal_q"], "trajectory.goal_q", desc.dof)
    _check_joint_limits(r, desc, goal_q, "trajectory.goal_q")
    return goal_q


def _read_fourier(r: Reader, traj: dict[str, Any], n: int) -> FourierTrajectory:
    """An excitation's series: ``period`` (s), ``q0`` (n) and the
    coefficients ``a`` and ``b``, one list of L numbers per joint."""
    for required in ("period", "q0", "a", "b"):
        if required not in traj:
            raise r.fail(f"trajectory.{required}", "missing required key for an excitation")
    period = r.number(traj["period"], "trajectory.period", positive=True)
    q0 = r.vector(traj["q0"], "trajectory.q0", n)
    tables = []
    for key in ("a", "b"):
        rows = traj[key]
        if not isinstance(rows, list) or len(rows) != n:
            raise r.fail(f"trajectory.{key}", f"one list of coefficients per joint ({n} lists)")
        first = rows[0] if isinstance(rows[0], list) else None
        harmonics = len(first) if first is not None else 0
        if not 1 <= harmonics <= MAX_HARMONICS:
            raise r.fail(f"trajectory.{key}[0]", f"a list of 1 to {MAX_HARMONICS} coefficients (one per harmonic)")
        tables.append([r.vector(row, f"trajectory.{key}[{i}]", harmonics) for i, row in enumerate(rows)])
    if len(tables[0][0]) != len(tables[1][0]):
        raise r.fail("trajectory.b", f"as many harmonics as a ({len(tables[0][0])})")
    return FourierTrajectory(period, np.array(q0), np.array(tables[0]), np.array(tables[1]))


def _check_fourier_limits(r: Reader, desc: RobotDescription, fourier: FourierTrajectory) -> Vector:
    """The series stays inside the joints' position limits over a period
    (on a grid of :data:`EXCITATION_CHECK_SAMPLES`); returns q(0)."""
    t = np.arange(EXCITATION_CHECK_SAMPLES) * fourier.period / EXCITATION_CHECK_SAMPLES
    with np.errstate(all="ignore"):
        q, _, _ = fourier.evaluate(t)
    if not np.all(np.isfinite(q)):
        raise r.fail("trajectory.a", "the series is not finite")
    for j, joint in enumerate(desc.joints):
        lo, hi = float(q[:, j].min()), float(q[:, j].max())
        if lo < joint.limits.lower - 1e-9 or hi > joint.limits.upper + 1e-9:
            raise r.fail("trajectory.q0", f"joint {joint.name} spans [{lo:.6g}, {hi:.6g}] over a period, outside "
                                          f"its position limits [{joint.limits.lower:g}, {joint.limits.upper:g}]")
    return tuple(float(v) for v in q[0])


def _check_joint_limits(r: Reader, desc: RobotDescription, q: Vector, key: str) -> None:
    for joint, value in zip(desc.joints, q):
        if not joint.limits.lower - 1e-9 <= value <= joint.limits.upper + 1e-9:
            raise r.fail(key, f"joint {joint.name} = {value:g} is outside its position limits "
                              f"[{joint.limits.lower:g}, {joint.limits.upper:g}]")


def _path_points(kind: str, start: Vector, goal: Vector, circle: Circle | None) -> list[np.ndarray]:
    """Points of a task path at evenly spaced values of its path parameter,
    as the trajectory block computes them (``<robot>_path_point``)."""
    s_values = np.linspace(0.0, 1.0, PATH_CHECK_POINTS + 1)
    r0 = np.array(start)
    if circle is None:
        return [r0 + s * (np.array(goal) - r0) for s in s_values]
    n = np.array(circle.axis) / np.linalg.norm(circle.axis)
    d = r0 - np.array(circle.center)
    d = d - float(d @ n) * n
    radius = float(np.linalg.norm(d))
    u = d / radius
    v = np.cross(n, u)
    center = r0 - d
    return [center + radius * (math.cos(s * circle.sweep) * u + math.sin(s * circle.sweep) * v) for s in s_values]


def _ik_solver(desc: RobotDescription, numeric: NumericModel) -> Callable[[np.ndarray, Vector, int], Vector | None]:
    """``solve(target, q_ref, branch)``: the IK solution of a tool position
    nearest ``q_ref`` within the joint limits (the given closed-form branch
    if ``branch >= 0``), or None."""
    p = desc.parameter_vector()
    closed = closed_form_for(desc)
    lower = [j.limits.lower for j in desc.joints]
    upper = [j.limits.upper for j in desc.joints]

    def solve(target: np.ndarray, q_ref: Vector, branch: int = -1) -> Vector | None:
        if closed is not None:
            solutions = closed.solve([float(x) for x in target], p)
            if branch >= 0:
                solutions = [solutions[branch]]
            chosen = nearest_solution(desc, solutions, q_ref)
            return None if chosen.q is None else tuple(float(v) for v in chosen.q)
        result = numeric_ik(lambda q: numeric.evaluate("tool_pose", q=q, p=p),
                            lambda q: numeric.evaluate("jacobian", q=q, p=p), target, np.array(q_ref),
                            lower=lower, upper=upper, tolerance=1e-9)
        return tuple(float(v) for v in result.q) if result.status == "ok" else None

    return solve


def _check_path(r: Reader, desc: RobotDescription, numeric: NumericModel, kind: str, start: Vector, goal: Vector,
                circle: Circle | None, q_start: Vector, branch: int) -> None:
    """The trajectory can be followed: its goal (free) or every checked
    point of its path (line, circle) has an IK solution inside the joint
    limits, each nearest the previous one, as the blocks follow it."""
    with np.errstate(all="ignore"):  # huge coordinates give inf and NaN points: refused below, silently
        _check_path_points(r, desc, numeric, kind, start, goal, circle, q_start, branch)


def _check_path_points(r: Reader, desc: RobotDescription, numeric: NumericModel, kind: str, start: Vector,
                       goal: Vector, circle: Circle | None, q_start: Vector, branch: int) -> None:
    solve = _ik_solver(desc, numeric)
    if kind == "free":
        if solve(np.array(goal), q_start, branch) is None:
            raise r.fail("trajectory.goal", f"{list(goal)} is not reachable within the joint limits")
        return
    key = "trajectory.goal"
    if circle is not None:
        key = "trajectory.sweep"
        norm = float(np.linalg.norm(circle.axis))
        if not norm > 1e-12:
            raise r.fail("trajectory.axis", "must not be the zero vector")
        d = np.array(start) - np.array(circle.center)
        if not float(np.linalg.norm(d - float(d @ circle.axis) / norm**2 * np.array(circle.axis))) > 1e-9:
            raise r.fail("trajectory.start", "lies on the circle's axis (radius 0)")
    q = q_start
    points = _path_points(kind, start, goal, circle)
    for k, point in enumerate(points[1:], start=1):
        found = solve(point, q, -1) if np.all(np.isfinite(point)) else None  # huge coordinates: inf - inf
        if found is None:
            where = ", ".join(f"{x:.4g}" for x in point)
            raise r.fail(key, f"the {kind} leaves the workspace at {k}/{len(points) - 1} of the path, [{where}] m "
                              "(no IK solution within the joint limits)")
        q = found


def _read_via(r: Reader, traj: dict[str, Any], n: int) -> ViaPoints:
    times = traj.get("times")
    points = traj.get("points")
    if not isinstance(times, list) or not 2 <= len(times) <= MAX_VIA_POINTS:
        raise r.fail("trajectory.times", f"a list of 2 to {MAX_VIA_POINTS} increasing times")
    t_values = tuple(r.number(v, f"trajectory.times[{i}]", nonnegative=True) for i, v in enumerate(times))
    if any(b <= a for a, b in zip(t_values, t_values[1:])):
        raise r.fail("trajectory.times", "times must increase")
    if not isinstance(points, list) or len(points) != len(times):
        raise r.fail("trajectory.points", "one joint vector per time")
    q_points = tuple(r.vector(v, f"trajectory.points[{i}]", n) for i, v in enumerate(points))
    return ViaPoints(times=t_values, points=q_points)


def _initial_configuration(desc: RobotDescription, numeric: NumericModel, start: Vector, branch: int) -> Vector:
    p = desc.parameter_vector()
    closed = closed_form_for(desc)
    if closed is not None:
        solutions = closed.solve(list(start), p)
        if branch >= 0:
            if branch >= len(solutions):
                raise GeneratorError(f"branch {branch} does not exist (0..{len(solutions) - 1})")
            chosen = solutions[branch]
        else:
            chosen = nearest_solution(desc, solutions, np.zeros(desc.dof))
        if chosen.q is None:
            raise GeneratorError(f"trajectory start {list(start)} is not reachable ({chosen.status})")
        return tuple(float(v) for v in chosen.q)
    lower = [j.limits.lower for j in desc.joints]
    upper = [j.limits.upper for j in desc.joints]
    result = numeric_ik(lambda q: numeric.evaluate("tool_pose", q=q, p=p),
                        lambda q: numeric.evaluate("jacobian", q=q, p=p),
                        np.array(start), np.zeros(desc.dof), lower=lower, upper=upper)
    if result.status != "ok":
        raise GeneratorError(f"trajectory start {list(start)} is not reachable (numeric IK did not converge)")
    return tuple(float(v) for v in result.q)


def _read_initial(r: Reader, top: dict[str, Any], trajectory: Trajectory) -> InitialState:
    """The plant's initial state: by default on the trajectory at t = 0 (at
    rest, but for an excitation whose series moves at t = 0)."""
    n = len(trajectory.q_start)
    q, dq = trajectory.q_start, (0.0,) * n
    if trajectory.fourier is not None:
        dq = tuple(float(v) for v in trajectory.fourier.evaluate(np.array([0.0]))[1][0])
    if "initial" in top:
        init = r.mapping(top["initial"], "initial", _INITIAL_KEYS)
        if "q" in init:
            q = r.vector(init["q"], "initial.q", n)
        if "dq" in init:
            dq = r.vector(init["dq"], "initial.dq", n)
    return InitialState(q=q, dq=dq)


def _read_sensor(r: Reader, top: dict[str, Any]) -> CurrentSensor | None:
    if "sensor" not in top:
        return None
    raw = r.mapping(top["sensor"], "sensor", _SENSOR_KEYS, {"current_noise"})
    return CurrentSensor(noise=r.number(raw["current_noise"], "sensor.current_noise", nonnegative=True),
                         quantum=r.number(raw.get("current_quantum", 0.0), "sensor.current_quantum", nonnegative=True),
                         seed=r.integer(raw.get("seed", 0), "sensor.seed", 0, 10**9))


def _read_estimator(r: Reader, top: dict[str, Any], desc: RobotDescription, controller: Controller,
                    sensor: CurrentSensor | None) -> Estimator | None:
    """``estimator: {kind: rls, forgetting, filter_a, torque, initial, covariance}``; the
    defaults: forgetting 0.995 (a memory of 200 samples), filter_a 50 rad/s, the commanded
    torque, 0 kg, and P0 the square of ten times the last link's mass."""
    if "estimator" not in top:
        return None
    raw = r.mapping(top["estimator"], "estimator", _ESTIMATOR_KEYS, {"kind"})
    kind = r.choice(raw["kind"], "estimator.kind", ESTIMATORS)
    if controller.kind == "none":
        raise r.fail("estimator", "the estimator runs at the controller's rate: it needs a controller")
    forgetting = r.number(raw.get("forgetting", 0.995), "estimator.forgetting", positive=True)
    if forgetting > 1.0:
        raise r.fail("estimator.forgetting", f"{forgetting:g} is above 1 (the factor is in (0, 1])")
    torque = r.choice(raw.get("torque", "command"), "estimator.torque", ESTIMATOR_TORQUES)
    if torque == "current" and sensor is None:
        raise r.fail("estimator.torque", "'current' needs a current sensor (the sensor key)")
    basis, bound = _payload_estimate(desc)
    return Estimator(kind=kind, basis=basis,
                     forgetting=forgetting,
                     filter_a=r.number(raw.get("filter_a", 50.0), "estimator.filter_a", nonnegative=True),
                     torque=torque, initial=r.number(raw.get("initial", 0.0), "estimator.initial"),
                     covariance=r.number(raw.get("covariance", bound * bound), "estimator.covariance",
                                         positive=True))


def _read_plant_friction(r: Reader, top: dict[str, Any], n: int) -> PlantFriction | None:
    if "plant_friction" not in top:
        return None
    raw = r.mapping(top["plant_friction"], "plant_friction", _FRICTION_KEYS)
    zeros = (0.0,) * n
    viscous = r.vector(raw["viscous"], "plant_friction.viscous", n) if "viscous" in raw else zeros
    coulomb = r.vector(raw["coulomb"], "plant_friction.coulomb", n) if "coulomb" in raw else zeros
    for key, values in (("viscous", viscous), ("coulomb", coulomb)):
        if any(v < 0 for v in values):
            raise r.fail(f"plant_friction.{key}", "friction coefficients are not negative")
    return PlantFriction(viscous=viscous, coulomb=coulomb)


def _read_plant_parameters(r: Reader, top: dict[str, Any], desc: RobotDescription,
                           nominal: np.ndarray) -> np.ndarray:
    plant = nominal.copy()
    overrides = top.get("plant_parameters", {}) or {}
    if not isinstance(overrides, dict):
        raise r.fail("plant_parameters", "expected a mapping name: value")
    names = [q.name for q in desc.parameters]
    for name, value in overrides.items():
        key = f"plant_parameters.{name}"
        if name not in names:
            raise r.fail(key, f"{desc.name} has no such parameter")
        plant[names.index(name)] = r.number(value, key)
    return plant


def _saturation(r: Reader, value: Any, desc: RobotDescription) -> Vector:
    if value is True:
        limits = []
        for joint in desc.joints:
            d = joint.drive
            if d is None or d.torque_constant is None or d.current_limit is None:
                raise r.fail("controller.saturation", f"joint {joint.name} has no torque constant and current limit")
            torque = d.gear_ratio * d.torque_constant
            torque_per_amp = float(sp.sympify(torque).subs(desc.defaults_of(torque)))
            limits.append(torque_per_amp * d.current_limit)
        return tuple(limits)
    if value is False:
        return (0.0,) * desc.dof
    return r.vector(value, "controller.saturation", desc.dof)


def _design_region(r: Reader, ctrl: dict[str, Any], desc: RobotDescription
                   ) -> tuple[tuple[float, ...] | None, dict[int, tuple[float, float]] | None]:
    """``controller.at: [q1, ...]`` (design the model-based gains at that
    configuration) or ``controller.region: {q2: [lo, hi], ...}`` (over the
    joint limits with those joints' ranges); exclusive."""
    if "at" in ctrl and "region" in ctrl:
        raise r.fail("controller.region", "give controller.at or controller.region, not both")
    at = r.vector(ctrl["at"], "controller.at", desc.dof) if "at" in ctrl else None
    if "region" not in ctrl:
        return at, None
    table = r.mapping(ctrl["region"], "controller.region")
    if not table:
        raise r.fail("controller.region", "name at least one joint, e.g. {q2: [lo, hi]}")
    region: dict[int, tuple[float, float]] = {}
    for name, span in table.items():
        key = f"controller.region.{name}"
        names = [f"q{i + 1}" for i in range(desc.dof)]
        if name not in names:
            raise r.fail(key, f"must be one of {', '.join(names)}")
        lo, hi = r.vector(span, key, 2)
        if lo > hi:
            raise r.fail(key, f"lo {lo:g} is above hi {hi:g}")
        region[names.index(name)] = (lo, hi)
    return at, region


def _read_controller(r: Reader, ctrl: dict[str, Any], model: RobotModel, drive_mode: str) -> Controller:
    desc = model.desc
    n = desc.dof
    kind = r.choice(ctrl["kind"], "controller.kind", CONTROLLERS)
    omega = r.number(ctrl.get("omega", 50.0), "controller.omega", positive=True)
    zeta = r.number(ctrl.get("zeta", 1.0), "controller.zeta", positive=True)
    kp: Vector = ()
    ki: Vector = ()
    kd: Vector = ()
    if kind != "none":
        family = {"pd": "pd", "ctc": "ctc", "ctc_task": "ctc", "ctc_pose": "ctc", "adaptive": "adaptive"}.get(kind, "pid")
        at, region = _design_region(r, ctrl, desc)
        try:
            gains = controller_gains(model, family, omega, zeta, at=at, region=region)
        except ArithmeticError:  # e.g. omega**3 beyond the doubles
            raise r.fail("controller.omega", f"the gains at omega = {omega:g}, zeta = {zeta:g} overflow") from None
        except ValueError as exc:  # the adaptive controller's zeta < 1
            raise r.fail("controller.zeta", str(exc)) from None
        chosen = {"kp": tuple(g.kp for g in gains), "ki": tuple(g.ki for g in gains),
                  "kd": tuple(g.kd for g in gains)}
        for name in chosen:
            if name in ctrl:
                chosen[name] = r.vector(ctrl[name], f"controller.{name}", n)
        kp, ki, kd = chosen["kp"], chosen["ki"], chosen["kd"]
    u_max = _saturation(r, ctrl.get("saturation", False), desc)
    form = task = cascade = None
    if kind in ("dpid", "cascade"):
        form = ctrl.get("form", "tustin" if kind == "dpid" else "difference")
        if form not in DERIVATIVE_FORMS:
            raise r.fail("controller.form", "must be 'difference' (IV.11) or 'tustin' (IV.17)")
    orientation = None
    if kind in ("ctc_task", "ctc_pose"):
        from ..emit.blocks import TASK_LAMBDA_MAX, manipulability_threshold, task_pose_rows

        rows = None  # ctc_task: the position rows
        if kind == "ctc_pose":
            if not any(row >= 3 for row in model.kin.task_rows):
                raise r.fail("controller.kind", f"ctc_pose servoes the tool orientation, and {desc.name}'s task "
                                                "rows have no orientation row: use ctc_task")
            rows = task_pose_rows(model)
        task = TaskSettings(manipulability_threshold(model, rows=rows), TASK_LAMBDA_MAX, gains[0].kd)
    adaptation = _read_adaptation(r, ctrl, model, kd, omega) if kind == "adaptive" else None
    if "adaptation" in ctrl and kind != "adaptive":
        raise r.fail("controller.adaptation", "only the adaptive controller adapts")
    if "orientation" in ctrl:
        if kind != "ctc_pose":
            raise r.fail("controller.orientation", "only the ctc_pose controller takes an orientation")
        orientation = _rotation_rpy(r.vector(ctrl["orientation"], "controller.orientation", 3))
    if kind == "cascade":
        if drive_mode != "voltage":
            raise r.fail("controller.kind", "the cascade drives the motor voltage: set drive.mode to voltage")
        cascade = CascadeSettings(
            gain=r.number(ctrl.get("gain", 1.0), "controller.gain", positive=True),
            kp_i=r.number(ctrl.get("kp_i", 1.0), "controller.kp_i", nonnegative=True),
            ki_i=r.number(ctrl.get("ki_i", 1000.0), "controller.ki_i", nonnegative=True),
            inner_sample_time=r.number(ctrl.get("inner_sample_time", 1e-4), "controller.inner_sample_time",
                                       positive=True))
    return Controller(
        kind=kind, kp=kp, ki=ki, kd=kd, u_max=u_max,
        predictive=r.flag(ctrl.get("predictive", True), "controller.predictive"),
        filter_a=r.number(ctrl.get("filter_a", 0.0), "controller.filter_a", nonnegative=True),
        sample_time=r.number(ctrl.get("sample_time", 1e-3), "controller.sample_time", positive=True),
        derivative_form=form, task=task, cascade=cascade, orientation=orientation, adaptation=adaptation,
        omega=omega if kind != "none" and not {"kp", "ki", "kd"} & set(ctrl) else None, zeta=zeta)


def _payload_estimate(desc: RobotDescription) -> tuple[Vector, float]:
    """What the adaptive controller and the RLS estimator estimate by default:
    the last link's standard parameters of 1 kg at the tool origin (their
    basis), and the bound of the estimate, ten times the last link's mass (kg)."""
    subs = desc.default_substitutions()
    basis = tuple(float(v.subs(subs)) for v in point_mass_parameters(desc))
    return basis, 10.0 * float(desc.joints[-1].inertial.mass.subs(subs))


def _read_adaptation(r: Reader, ctrl: dict[str, Any], model: RobotModel, kd: Vector,
                     omega: float) -> Adaptation:
    """``adaptation: {gain, initial, max}`` of the adaptive controller; the
    defaults: the gain that settles the estimate at omega / 10
    (:func:`payload_adaptation_gain`), 0 kg, ten times the last link's mass."""
    raw = r.optional_mapping(ctrl, "adaptation", "controller.adaptation", _ADAPTATION_KEYS)
    desc = model.desc
    basis, bound = _payload_estimate(desc)
    if "gain" in raw:
        gain = r.number(raw["gain"], "controller.adaptation.gain", positive=True)
    else:
        try:
            gain = payload_adaptation_gain(model, kd, omega)
        except ValueError as exc:
            raise r.fail("controller.adaptation.gain", f"{exc}: give the gain") from None
    upper = r.number(raw.get("max", bound),
                     "controller.adaptation.max", positive=True)
    initial = r.number(raw.get("initial", 0.0), "controller.adaptation.initial", nonnegative=True)
    if initial > upper:
        raise r.fail("controller.adaptation.initial", f"{initial:g} kg is above the bound max = {upper:g} kg")
    return Adaptation(basis=basis, gain=gain, initial=initial, upper=upper)


def _rotation_rpy(rpy: Vector) -> Vector:
    """Rz(yaw) Ry(pitch) Rx(roll) (fixed axes, as URDF's rpy), 3 x 3 column-major."""
    roll, pitch, yaw = rpy
    cr, sr, cp, sp_, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                               math.cos(yaw), math.sin(yaw))
    rows = ((cy * cp, cy * sp_ * sr - sy * cr, cy * sp_ * cr + sy * sr),
            (sy * cp, sy * sp_ * sr + cy * cr, sy * sp_ * cr - cy * sr),
            (-sp_, cp * sr, cp * cr))
    return tuple(rows[i][j] for j in range(3) for i in range(3))


def _read_drive(r: Reader, drive: dict[str, Any], mode: str) -> Drive:
    current_limit = None
    if "current_limit" in drive:
        current_limit = r.number(drive["current_limit"], "drive.current_limit", positive=True)
    pwm = None
    if "pwm" in drive:
        if mode != "voltage":
            raise r.fail("drive.pwm", "PWM needs drive mode 'voltage'")
        raw = r.mapping(drive["pwm"], "drive.pwm", _PWM_KEYS, {"frequency", "voltage"})
        pwm = Pwm(frequency=r.number(raw["frequency"], "drive.pwm.frequency", nonnegative=True),
                  voltage=r.number(raw["voltage"], "drive.pwm.voltage", positive=True),
                  stepping=r.choice(raw.get("stepping", "sampled"), "drive.pwm.stepping", PWM_STEPPINGS))
    return Drive(mode=mode, current_limit=current_limit, pwm=pwm)


def _read_perturbations(r: Reader, top: dict[str, Any], desc: RobotDescription, drive_mode: str,
                        drive: Drive, plant: np.ndarray
                        ) -> tuple[tuple[JointEvent, ...], tuple[ParameterEvent, ...], tuple[PayloadEvent, ...]]:
    n = desc.dof
    joint_events: list[JointEvent] = []
    parameter_events: list[ParameterEvent] = []
    payload_events: list[PayloadEvent] = []
    for k, item in enumerate(r.sequence(top.get("perturbations", []) or [], "perturbations")):
        key = join_key("perturbations", k)
        entry = r.mapping(item, key, _PERTURBATION_KEYS, {"kind"})
        kind = entry["kind"]
        if kind in ("torque", "voltage"):
            if kind == "voltage" and drive_mode != "voltage":
                raise r.fail(f"{key}.kind", "a voltage perturbation needs drive mode 'voltage'")
            if kind == "voltage" and drive.pwm is None:
                raise r.fail(f"{key}.kind", "a voltage perturbation changes the PWM bridge's supply: "
                                            "set drive.pwm (frequency 0 for the averaged bridge)")
            t_on = r.number(entry.get("start", 0.0), f"{key}.start", nonnegative=True)
            t_off = r.number(entry.get("end", 1e30), f"{key}.end")
            if not t_off > t_on:
                raise r.fail(f"{key}.end", "must be after start")
            joint = entry.get("joint", "all")
            if joint == "all":
                index = -1
            elif isinstance(joint, int) and not isinstance(joint, bool) and 1 <= joint <= n:
                index = joint - 1
            else:
                raise r.fail(f"{key}.joint", f"'all' or a joint number 1..{n}")
            joint_events.append(JointEvent(kind, t_on, t_off, index, r.number(entry.get("value"), f"{key}.value")))
        elif kind == "payload":
            t = r.number(entry.get("time", 0.0), f"{key}.time", nonnegative=True)
            mass = r.number(entry.get("mass"), f"{key}.mass", nonnegative=True)
            try:
                changes = payload_parameters(desc, mass, plant)
            except GeneratorError as exc:
                raise r.fail(key, str(exc)) from None
            parameter_events += [ParameterEvent(t, i, v) for i, v in sorted(changes.items())]
            payload_events.append(PayloadEvent(t, mass))
        else:
            raise r.fail(f"{key}.kind", "must be 'torque', 'voltage' or 'payload'")
    return tuple(joint_events), tuple(parameter_events), tuple(payload_events)


def payload_parameters(desc: RobotDescription, mass: float, p: np.ndarray) -> dict[int, float]:
    """New parameter values of the last link carrying a point mass at the
    tool origin: mass, centre of mass and inertia about the new COM.

    Raises:
        GeneratorError: the last link's inertial entries are not plain
            parameters (or constants the payload leaves unchanged).
    """
    subs = dict(zip(desc.parameter_symbols, p))
    link = desc.joints[-1].inertial
    tool = desc.tool  # relative to link n's frame, as the inertial data
    m = float(link.mass.subs(subs))
    c = np.array([float(v.subs(subs)) for v in link.com])
    tensor = np.array(link.inertia_matrix().subs(subs).tolist(), dtype=float)
    tool_point = np.array([float(v.subs(subs)) for v in tool[:3, 3]])
    total = m + mass
    c_new = (m * c + mass * tool_point) / total

    def shift(weight: float, d: np.ndarray) -> np.ndarray:
        return weight * (float(d @ d) * np.eye(3) - np.outer(d, d))

    tensor_new = tensor + shift(m, c - c_new) + shift(mass, tool_point - c_new)
    targets = [(link.mass, total)]
    targets += [(expr, value) for expr, value in zip(link.com, c_new)]
    keys = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]
    targets += [(expr, tensor_new[i, j]) for expr, (i, j) in zip(link.inertia, keys)]
    result: dict[int, float] = {}
    index = {s: k for k, s in enumerate(desc.parameter_symbols)}
    for expr, value in targets:
        if isinstance(expr, sp.Symbol) and expr in index:
            k = index[expr]
            if k in result and not math.isclose(result[k], value, rel_tol=1e-9, abs_tol=1e-12):
                raise GeneratorError(f"{desc.name}: parameter {expr} would need two values for the payload")
            result[k] = float(value)
        elif not math.isclose(float(expr.subs(subs)), value, rel_tol=1e-9, abs_tol=1e-12):
            raise GeneratorError(
                f"{desc.name}: the last link's {expr} is not a plain parameter; cannot add a payload")
    return result
