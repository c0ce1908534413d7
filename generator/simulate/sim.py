"""Scenarios: load, validate, build the harness, run it, summarise, plot.

A scenario file (YAML, ``scenarios/thesis/*.yaml``) names the robot, the
trajectory, the controller, the drive, the solver and the perturbations of
one simulation of the thesis' Chapter IV. ``run_scenario`` turns it into a
harness configuration, builds ``build/harness/<robot>/harness`` from the
generated S-functions when needed, runs it, and writes ``log.csv``,
``summary.json`` and PNG figures into the output folder.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import shutil
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp
import yaml

from ..describe.description import RobotDescription, load_description
from ..errors import DescriptionError, GeneratorError
from ..control.gains import controller_gains
from ..derive.ik import closed_form_for, nearest_solution, numeric_ik
from ..derive.model import NumericModel, derive_model

ROOT = Path(__file__).resolve().parents[2]
SOLVERS = {"ode1": 1, "ode2": 2, "ode4": 4}
DRIVES = {"torque": 0, "current": 1, "voltage": 2}
CONTROLLERS = ("pd", "pid", "dpid", "ctc", "ctc_task", "cascade", "none")
TRAJECTORIES = ("free", "line", "circle", "via")


class SimulationError(GeneratorError):
    """The harness failed or the simulation diverged."""


@dataclass(frozen=True)
class Scenario:
    """A validated scenario (numbers resolved, gains computed)."""

    name: str
    source: str
    title: str
    figure: str
    robot: RobotDescription
    lines: tuple[str, ...]
    duration: float
    step: float
    controller: str
    notes: dict[str, Any] = field(default_factory=dict)


class _Fields:
    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, message: str) -> DescriptionError:
        return DescriptionError(self.source, key, message)

    def mapping(self, value: Any, key: str, allowed: set[str], required: set[str] = frozenset()) -> dict:
        if not isinstance(value, dict):
            raise self.fail(key, "expected a mapping")
        for k in value:
            if k not in allowed:
                raise self.fail(f"{key}.{k}" if key else k, f"unknown key (allowed: {', '.join(sorted(allowed))})")
        for k in sorted(required):
            if k not in value:
                raise self.fail(f"{key}.{k}" if key else k, "missing required key")
        return value

    def number(self, value: Any, key: str, *, positive: bool = False, nonnegative: bool = False) -> float:
        if isinstance(value, str):  # YAML 1.1 reads 1e-4 (no dot) as text
            try:
                value = float(value)
            except ValueError:
                raise self.fail(key, f"expected a number, got {value!r}") from None
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(key, f"expected a number, got {value!r}")
        number = float(value)
        if not math.isfinite(number):
            raise self.fail(key, "must be finite")
        if positive and not number > 0:
            raise self.fail(key, "must be positive")
        if nonnegative and number < 0:
            raise self.fail(key, "must not be negative")
        return number

    def vector(self, value: Any, key: str, length: int) -> list[float]:
        if not isinstance(value, list) or len(value) != length:
            raise self.fail(key, f"expected a list of {length} numbers")
        return [self.number(v, f"{key}[{i}]") for i, v in enumerate(value)]


def _fmt(values: Any) -> str:
    return " ".join(repr(float(v)) for v in np.atleast_1d(values))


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


def _initial_configuration(desc: RobotDescription, numeric: NumericModel, start: list[float], branch: int,
                           p: np.ndarray) -> np.ndarray:
    closed = closed_form_for(desc)
    if closed is not None:
        solutions = closed.solve(start, p)
        if branch >= 0:
            chosen = solutions[branch]
        else:
            chosen = nearest_solution(desc, solutions, np.zeros(desc.dof))
        if chosen.q is None:
            raise GeneratorError(f"trajectory start {start} is not reachable ({chosen.status})")
        return np.array(chosen.q)
    lower = [j.limits.lower for j in desc.joints]
    upper = [j.limits.upper for j in desc.joints]
    result = numeric_ik(lambda q: numeric.evaluate("tool_pose", q=q, p=p),
                        lambda q: numeric.evaluate("jacobian", q=q, p=p),
                        np.array(start), np.zeros(desc.dof), lower=lower, upper=upper)
    if result.status != "ok":
        raise GeneratorError(f"trajectory start {start} is not reachable (numeric IK did not converge)")
    return np.array(result.q)


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario; resolve gains and initial state.

    Raises:
        DescriptionError: invalid scenario (file, key and problem named).
    """
    source = str(path)
    f = _Fields(source)
    try:
        data = yaml.safe_load(Path(path).read_text())
    except OSError as exc:
        raise DescriptionError(source, "", f"cannot read file: {exc.strerror}") from None
    except yaml.YAMLError:
        raise DescriptionError(source, "", "not valid YAML") from None
    top = f.mapping(data, "", {"name", "title", "figure", "robot", "trajectory", "controller", "drive",
                               "encoder", "solver", "duration", "perturbations", "log_every", "notes",
                               "plant_parameters", "initial"},
                    {"name", "robot", "trajectory", "controller", "duration"})
    if not isinstance(top["name"], str) or not top["name"].replace("_", "").isalnum():
        raise f.fail("name", "a scenario name is letters, digits and '_'")
    robot_path = (Path(path).parent / str(top["robot"])).resolve()
    desc = load_description(robot_path)
    n = desc.dof
    p = desc.parameter_vector()
    model = derive_model(desc)
    numeric = NumericModel(model)
    lines: list[str] = []
    duration = f.number(top["duration"], "duration", positive=True)

    solver = f.mapping(top.get("solver", {}), "solver", {"method", "step"})
    method = solver.get("method", "ode1")
    if method not in SOLVERS:
        raise f.fail("solver.method", f"must be one of {', '.join(SOLVERS)}")
    step = f.number(solver.get("step", 1e-4), "solver.step", positive=True)
    lines += [f"dt {step!r}", f"t_end {duration!r}", f"solver {SOLVERS[method]}"]
    lines.append(f"log_every {int(f.number(top.get('log_every', 10), 'log_every', positive=True))}")

    traj = f.mapping(top["trajectory"], "trajectory",
                     {"kind", "start", "goal", "duration", "delta", "branch", "sample_time", "center", "axis",
                      "sweep", "times", "points"},
                     {"kind"})
    if traj["kind"] not in TRAJECTORIES:
        raise f.fail("trajectory.kind", f"must be one of {', '.join(TRAJECTORIES)}")
    via_lines: list[str] = []
    if traj["kind"] == "via":
        times = traj.get("times")
        points = traj.get("points")
        if not isinstance(times, list) or not 2 <= len(times) <= 16:
            raise f.fail("trajectory.times", "a list of 2 to 16 increasing times")
        t_values = [f.number(v, f"trajectory.times[{i}]", nonnegative=True) for i, v in enumerate(times)]
        if any(b <= a for a, b in zip(t_values, t_values[1:])):
            raise f.fail("trajectory.times", "times must increase")
        if not isinstance(points, list) or len(points) != len(times):
            raise f.fail("trajectory.points", "one joint vector per time")
        q_points = [f.vector(v, f"trajectory.points[{i}]", n) for i, v in enumerate(points)]
        flat = [x for qv in q_points for x in qv] + [0.0] * (16 - len(q_points)) * n
        via_lines = [f"via_count {len(t_values)}", f"via_times {_fmt(t_values + [0.0] * (16 - len(t_values)))}",
                     f"via_points {_fmt(flat)}"]
        first = numeric.evaluate("position", q=q_points[0]).ravel()
        traj = {**traj, "start": [float(v) for v in first], "goal": [float(v) for v in first],
                "duration": t_values[-1] or 1.0, "delta": (t_values[-1] or 1.0) / 4}
    for required in ("start", "duration", "delta"):
        if required not in traj:
            raise f.fail(f"trajectory.{required}", "missing required key")
    if traj["kind"] == "circle":
        for required in ("center", "axis", "sweep"):
            if required not in traj:
                raise f.fail(f"trajectory.{required}", "missing required key for a circle")
        via_lines = [f"center {_fmt(f.vector(traj['center'], 'trajectory.center', 3))}",
                     f"axis {_fmt(f.vector(traj['axis'], 'trajectory.axis', 3))}",
                     f"sweep {f.number(traj['sweep'], 'trajectory.sweep')!r}"]
        traj = {**traj, "goal": traj["start"]}
    elif "goal" not in traj:
        raise f.fail("trajectory.goal", "missing required key")
    start = f.vector(traj["start"], "trajectory.start", 3)
    goal = f.vector(traj["goal"], "trajectory.goal", 3)
    tf = f.number(traj["duration"], "trajectory.duration", positive=True)
    delta = f.number(traj["delta"], "trajectory.delta", positive=True)
    if 4 * delta > tf:
        raise f.fail("trajectory.delta", f"4 delta = {4 * delta:g} s exceeds the duration {tf:g} s (I.4.1)")
    branch = int(f.number(traj.get("branch", -1), "trajectory.branch"))
    traj_ts = f.number(traj.get("sample_time", 1e-3), "trajectory.sample_time", positive=True)
    try:
        q0 = (np.array(q_points[0]) if traj["kind"] == "via"
              else _initial_configuration(desc, numeric, start, branch, p))
    except GeneratorError as exc:
        raise f.fail("trajectory.start", str(exc)) from None
    lines += via_lines
    dq0 = np.zeros(n)
    q_init = q0
    if "initial" in top:
        init = f.mapping(top["initial"], "initial", {"q", "dq"})
        if "q" in init:
            q_init = np.array(f.vector(init["q"], "initial.q", n))
        if "dq" in init:
            dq0 = np.array(f.vector(init["dq"], "initial.dq", n))
    lines += [f"trajectory {traj['kind']}", f"start {_fmt(start)}", f"goal {_fmt(goal)}", f"tf {tf!r}",
              f"delta {delta!r}", f"branch {branch}", f"traj_ts {traj_ts!r}", f"q_start {_fmt(q0)}",
              f"q0 {_fmt(q_init)}", f"dq0 {_fmt(dq0)}"]
    plant_p = p.copy()
    overrides = top.get("plant_parameters", {}) or {}
    if not isinstance(overrides, dict):
        raise f.fail("plant_parameters", "expected a mapping name: value")
    names = [q.name for q in desc.parameters]
    for name, value in overrides.items():
        if name not in names:
            raise f.fail(f"plant_parameters.{name}", f"{desc.name} has no such parameter")
        plant_p[names.index(name)] = f.number(value, f"plant_parameters.{name}")
    lines.append(f"plant_p {_fmt(plant_p)}")
    lines.append(f"ctrl_p {_fmt(p)}")
    p = plant_p

    ctrl = f.mapping(top["controller"], "controller",
                     {"kind", "omega", "zeta", "kp", "ki", "kd", "predictive", "filter_a", "sample_time",
                      "saturation", "form", "gain", "kp_i", "ki_i", "inner_sample_time"}, {"kind"})
    kind = ctrl["kind"]
    if kind not in CONTROLLERS:
        raise f.fail("controller.kind", f"must be one of {', '.join(CONTROLLERS)}")
    omega = f.number(ctrl.get("omega", 50.0), "controller.omega", positive=True)
    zeta = f.number(ctrl.get("zeta", 1.0), "controller.zeta", positive=True)
    notes: dict[str, Any] = {}
    if kind != "none":
        family = {"pd": "pd", "ctc": "ctc", "ctc_task": "ctc"}.get(kind, "pid")
        gains = controller_gains(model, family, omega, zeta)
        kp = [g.kp for g in gains]
        ki = [g.ki for g in gains]
        kd = [g.kd for g in gains]
        for name, default in (("kp", kp), ("ki", ki), ("kd", kd)):
            if name in ctrl:
                default[:] = f.vector(ctrl[name], f"controller.{name}", n)
        notes["gains"] = {"kp": kp, "ki": ki, "kd": kd}
        lines += [f"controller {kind}", f"kp {_fmt(kp)}", f"ki {_fmt(ki)}", f"kd {_fmt(kd)}"]
    else:
        lines.append("controller none")
    saturation = ctrl.get("saturation", False)
    if saturation is True:
        u_max = []
        for joint in desc.joints:
            d = joint.drive
            if d is None or d.torque_constant is None or d.current_limit is None:
                raise f.fail("controller.saturation", f"joint {joint.name} has no torque constant and current limit")
            u_max.append(float((d.gear_ratio * d.torque_constant).subs(desc.default_substitutions())) * d.current_limit)
    elif saturation is False:
        u_max = [0.0] * n
    else:
        u_max = f.vector(saturation, "controller.saturation", n)
    notes["u_max"] = u_max
    if kind in ("dpid", "cascade"):
        form = ctrl.get("form", "tustin" if kind == "dpid" else "difference")
        if form not in ("difference", "tustin"):
            raise f.fail("controller.form", "must be 'difference' (IV.11) or 'tustin' (IV.17)")
        lines.append(f"dpid_form {1 if form == 'tustin' else 0}")
    if kind == "ctc_task":
        from ..emit.blocks import TASK_LAMBDA_MAX, manipulability_threshold

        lines.append(f"ctc_task {manipulability_threshold(model)!r} {TASK_LAMBDA_MAX!r} {gains[0].kd!r}")
    if kind == "cascade":
        if top.get("drive", {}).get("mode") != "voltage":
            raise f.fail("controller.kind", "the cascade drives the motor voltage: set drive.mode to voltage")
        lines.append(
            f"cascade {f.number(ctrl.get('gain', 1.0), 'controller.gain', positive=True)!r} "
            f"{f.number(ctrl.get('kp_i', 1.0), 'controller.kp_i', nonnegative=True)!r} "
            f"{f.number(ctrl.get('ki_i', 1000.0), 'controller.ki_i', nonnegative=True)!r} "
            f"{f.number(ctrl.get('inner_sample_time', 1e-4), 'controller.inner_sample_time', positive=True)!r}")
    lines += [f"umax {_fmt(u_max)}", f"predictive {1 if ctrl.get('predictive', True) else 0}",
              f"filter_a {f.number(ctrl.get('filter_a', 0.0), 'controller.filter_a', nonnegative=True)!r}",
              f"ctrl_ts {f.number(ctrl.get('sample_time', 1e-3), 'controller.sample_time', positive=True)!r}"]

    drive = f.mapping(top.get("drive", {}), "drive", {"mode", "pwm", "current_limit"})
    if "current_limit" in drive:
        lines.append(f"current_limit {f.number(drive['current_limit'], 'drive.current_limit', positive=True)!r}")
    mode = drive.get("mode", "torque")
    if mode not in DRIVES:
        raise f.fail("drive.mode", f"must be one of {', '.join(DRIVES)}")
    lines.append(f"drive {DRIVES[mode]}")
    if "pwm" in drive:
        if mode != "voltage":
            raise f.fail("drive.pwm", "PWM needs drive mode 'voltage'")
        pwm = f.mapping(drive["pwm"], "drive.pwm", {"frequency", "voltage"}, {"frequency", "voltage"})
        lines.append(f"pwm {f.number(pwm['frequency'], 'drive.pwm.frequency', nonnegative=True)!r} "
                     f"{f.number(pwm['voltage'], 'drive.pwm.voltage', positive=True)!r}")
    if "encoder" in top:
        enc = f.mapping(top["encoder"], "encoder", {"counts", "gear"}, {"counts", "gear"})
        lines.append(f"encoder {f.number(enc['counts'], 'encoder.counts', positive=True)!r} "
                     f"{f.number(enc['gear'], 'encoder.gear', positive=True)!r}")

    for k, item in enumerate(top.get("perturbations", []) or []):
        key = f"perturbations[{k}]"
        entry = f.mapping(item, key, {"kind", "start", "end", "joint", "value", "time", "mass"}, {"kind"})
        if entry["kind"] in ("torque", "voltage"):
            if entry["kind"] == "voltage" and top.get("drive", {}).get("mode") != "voltage":
                raise f.fail(f"{key}.kind", "a voltage perturbation needs drive mode 'voltage'")
            t_on = f.number(entry.get("start", 0.0), f"{key}.start", nonnegative=True)
            t_off = f.number(entry.get("end", 1e30), f"{key}.end")
            if not t_off > t_on:
                raise f.fail(f"{key}.end", "must be after start")
            joint = entry.get("joint", "all")
            if joint == "all":
                index = -1
            elif isinstance(joint, int) and 1 <= joint <= n:
                index = joint - 1
            else:
                raise f.fail(f"{key}.joint", f"'all' or a joint number 1..{n}")
            event = "torque_event" if entry["kind"] == "torque" else "voltage_event"
            lines.append(f"{event} {t_on!r} {t_off!r} {index} {f.number(entry.get('value'), f'{key}.value')!r}")
        elif entry["kind"] == "payload":
            t = f.number(entry.get("time", 0.0), f"{key}.time", nonnegative=True)
            mass = f.number(entry.get("mass"), f"{key}.mass", nonnegative=True)
            try:
                changes = payload_parameters(desc, mass, p)
            except GeneratorError as exc:
                raise f.fail(key, str(exc)) from None
            lines += [f"param_event {t!r} {i} {v!r}" for i, v in sorted(changes.items())]
        else:
            raise f.fail(f"{key}.kind", "must be 'torque', 'voltage' or 'payload'")
    return Scenario(name=top["name"], source=source, title=str(top.get("title", top["name"])),
                    figure=str(top.get("figure", "")), robot=desc, lines=tuple(lines), duration=duration,
                    step=step, controller=kind, notes=notes)


# --------------------------------------------------------------- building


def _generated_folder(desc: RobotDescription) -> Path:
    """The robot's generated C: the committed folder when it is current,
    else a fresh rendering under build/generated/."""
    committed = ROOT / "generated" / desc.name
    manifest = committed / "MANIFEST.json"
    if manifest.is_file() and json.loads(manifest.read_text()).get("source_sha256") == desc.sha256:
        return committed
    from ..emit.pipeline import regenerate

    out = ROOT / "build" / "generated"
    regenerate(Path(desc.source), out, samples=10)
    return out / desc.name


def build_harness(desc: RobotDescription) -> Path:
    """Compile the harness for a robot (cached by the hash of its sources)."""
    folder = _generated_folder(desc)
    sources = sorted(p for p in folder.glob("*.c") if not p.name.endswith("_mex.c"))
    sources.append(ROOT / "sfunctions" / "harness.c")
    headers = sorted(folder.glob("*.h")) + sorted((ROOT / "sfunctions").glob("*.h"))
    digest = hashlib.sha256()
    for path in sources + headers:
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    target_dir = ROOT / "build" / "harness" / desc.name
    binary = target_dir / "harness"
    stamp = target_dir / "sources.sha256"
    if binary.is_file() and stamp.is_file() and stamp.read_text() == digest.hexdigest():
        return binary
    compiler = os.environ.get("CC") or shutil.which("gcc") or shutil.which("cc")
    if compiler is None:
        raise SimulationError("no C compiler found (install gcc)")
    target_dir.mkdir(parents=True, exist_ok=True)
    cmd = [compiler, "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-O2", "-DSL_LITE",
           f'-DH_BINDING="{desc.name}_harness.h"', f"-I{ROOT / 'sfunctions'}", f"-I{folder}",
           *map(str, sources), "-o", str(binary), "-lm"]
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        raise SimulationError(f"building the harness failed: {result.stderr.strip().splitlines()[-1]}")
    stamp.write_text(digest.hexdigest())
    return binary


# ----------------------------------------------------------------- running


@dataclass(frozen=True)
class RunResult:
    scenario: Scenario
    log: Path
    summary: dict[str, Any]
    returncode: int
    message: str


def read_log(path: Path) -> dict[str, np.ndarray]:
    """The harness CSV as columns."""
    with path.open() as handle:
        header = handle.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(header)}


def summarise(scenario: Scenario, log: dict[str, np.ndarray], wall: float, returncode: int, message: str) -> dict:
    n = scenario.robot.dof
    t = log["t"]
    joints = []
    for i in range(1, n + 1):
        e = log[f"qd{i}"] - log[f"q{i}"]
        joints.append({
            "joint": i,
            "max_abs_error": float(np.max(np.abs(e))),
            "rms_error": float(np.sqrt(np.mean(e * e))),
            "final_error": float(e[-1]),
            "peak_torque": float(np.max(np.abs(log[f"u{i}"]))),
            "peak_current": float(np.max(np.abs(log[f"i{i}"]))),
            "peak_voltage": float(np.max(np.abs(log[f"v{i}"]))),
        })
    simulated = float(t[-1]) if t.size else 0.0
    steps = int(round(simulated / scenario.step))
    return {
        "scenario": scenario.name,
        "title": scenario.title,
        "figure": scenario.figure,
        "robot": scenario.robot.name,
        "controller": scenario.controller,
        "completed": returncode == 0,
        "message": message,
        "joints": joints,
        "saturation_engaged": bool(np.any(log["ctrl_status"] == 16)),
        "trajectory_status_max": int(np.max(log["traj_status"])),
        "simulated_s": simulated,
        "wall_s": wall,
        "steps": steps,
        "steps_per_second": steps / wall if wall > 0 else None,
        "gains": scenario.notes.get("gains"),
    }


def run_scenario(scenario: Scenario, out: Path, *, plots: bool = True) -> RunResult:
    """Build (if needed) and run the harness; write log, summary and figures.

    Raises:
        SimulationError: the harness could not be built or configured.
            A diverged run does not raise: its summary says so
            (``completed: false``) and the log is kept.
    """
    out.mkdir(parents=True, exist_ok=True)
    binary = build_harness(scenario.robot)
    log_path = out / "log.csv"
    config = out / "harness.cfg"
    config.write_text("\n".join([*scenario.lines, f"log {log_path}"]) + "\n")
    start = time.perf_counter()
    result = subprocess.run([str(binary), str(config)], capture_output=True, text=True)
    wall = time.perf_counter() - start
    message = result.stderr.strip()
    if result.returncode not in (0, 3) or not log_path.is_file():
        raise SimulationError(message or f"harness exited with status {result.returncode}")
    if result.returncode == 0:
        wall = float(json.loads(result.stdout)["wall_s"]) or wall
    log = read_log(log_path)
    summary = summarise(scenario, log, wall, result.returncode, message or "ok")
    (out / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
    if plots:
        from .plots import write_figures

        summary["figures"] = write_figures(scenario, log, out)
        (out / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
    return RunResult(scenario, log_path, summary, result.returncode, message)
