"""Build the harness of a robot, run a scenario on it, summarise the run.

``run_scenario`` writes the harness configuration of a validated scenario,
builds ``build/harness/<robot>-<digest>/harness`` from the robot's generated
S-functions (the committed folder, else the model cache of
:mod:`generator.native.models`) when needed, runs it, and writes
``log.csv``, ``summary.json`` and the PNG figures into the output folder.
The binary's folder is named by the hash of everything compiled into it, and
the binary is compiled to a temporary name and renamed into place: two robot
files of the same name never share a binary, and concurrent runs never
execute a half-written one.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..emit.toolchain import (OPTIMISE_FLAGS, STRICT_FLAGS, BuildFailed, build_command, build_digest, c_compiler,
                              compile_and_link)
from ..errors import GeneratorError
from ..native.models import ModelSource, model_source
from ..outputs import MANIFEST, commit_folder, folder_manifest_fields, owned_files, staging_folder
from .plan import RunInfo, RunPlan

if TYPE_CHECKING:  # the scenario's records import SymPy: a plan runs without them
    from ..describe.robot import RobotDescription
    from .scenario import Scenario

ROOT = Path(__file__).resolve().parents[2]


class SimulationError(GeneratorError):
    """The harness failed or the simulation diverged."""


#: Harness (and ``sim``) exit status of a run stopped where a joint left its
#: position limits (scenario ``limits: {stop_at_joint_limits: true}``).
EXIT_JOINT_LIMIT = 6


def build_harness(desc: RobotDescription, source: ModelSource | None = None,
                  flags: tuple[str, ...] = OPTIMISE_FLAGS) -> Path:
    """Compile the harness for a robot (cached by the hash of its sources
    and of the compile command); ``source`` defaults to
    :func:`generator.native.models.model_source`; ``flags`` replace the
    optimisation flags (e.g. :data:`~generator.emit.toolchain.SANITIZE_FLAGS`)."""
    if source is None:
        source = model_source(desc)
    return compile_harness(desc.name, source.folder, flags)


def compile_harness(robot: str, folder: Path, flags: tuple[str, ...] = OPTIMISE_FLAGS) -> Path:
    """The harness of the generated C in ``folder`` (robot name ``robot``, its C
    prefix), compiled when no binary of these sources and flags exists."""
    sources = sorted(p for p in folder.glob("*.c") if not p.name.endswith("_mex.c"))
    sources.append(ROOT / "sfunctions" / "harness.c")
    headers = sorted(folder.glob("*.h")) + sorted((ROOT / "sfunctions").glob("*.h"))
    compiler = c_compiler()
    if compiler is None:
        raise SimulationError("no C compiler found (install gcc)")

    cflags = [*STRICT_FLAGS, *flags, "-DSL_LITE", f'-DH_BINDING="{robot}_harness.h"', f"-I{ROOT / 'sfunctions'}",
              f"-I{folder}"]
    # the build's name: the hash of the one command that compiles it all, and of the files
    command = build_command(compiler, cflags, sources, "OUT", ["-lm"])
    target_dir = ROOT / "build" / "harness" / f"{robot}-{build_digest(command, folder, sources + headers)}"
    binary = target_dir / "harness"
    if binary.is_file():
        return binary
    try:
        return compile_and_link(compiler, cflags, sources, ["-lm"], binary)
    except BuildFailed as exc:
        raise SimulationError(f"building the harness failed: {exc}") from None


@dataclass(frozen=True)
class RunResult:
    info: RunInfo
    log: Path
    summary: dict[str, Any]
    returncode: int
    message: str
    model: str = ""  #: which generated C the harness was built from (ModelSource.origin)


def read_log(path: Path) -> dict[str, np.ndarray]:
    """The harness CSV as columns."""
    with path.open() as handle:
        header = handle.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(header)}


def read_binary_log(path: Path) -> dict[str, np.ndarray]:
    """A binary harness log (``harness CONFIG LOG --binary``) as columns:
    the CSV's header line, then the rows as native-endian doubles, unrounded.

    Raises:
        SimulationError: the file is not a whole number of rows.
    """
    data = path.read_bytes()
    end = data.find(b"\n")
    header = data[:end].decode("ascii").split(",") if end >= 0 else []
    body = data[end + 1:] if end >= 0 else b""
    if not header or len(body) % (8 * len(header)):
        raise SimulationError(f"{path}: not a binary harness log ({len(body)} bytes after the header)")
    rows = np.frombuffer(body, dtype=np.float64).reshape(-1, len(header))
    return {name: rows[:, k].copy() for k, name in enumerate(header)}


def run_info(scenario: Scenario) -> RunInfo:
    """The names and numbers of ``scenario`` that its summary and figures print."""
    return RunInfo(name=scenario.name, title=scenario.title, figure=scenario.figure, robot=scenario.robot.name,
                   dof=scenario.robot.dof, controller=scenario.controller.kind, step=scenario.step,
                   max_tracking_error=scenario.max_tracking_error, gains=scenario.gains,
                   payload_events=tuple((e.time, e.mass) for e in scenario.payload_events))


def summarise(info: RunInfo, log: dict[str, np.ndarray], wall: float, returncode: int,
              message: str) -> dict[str, Any]:
    """The key numbers of a run (``summary.json``)."""
    n = info.dof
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
    steps = int(round(simulated / info.step))
    task: dict[str, float] = {}
    if info.controller in ("ctc_task", "ctc_pose"):  # the task-space controllers' own error
        gap = np.stack([log[f"rd{a}"] - log[f"r{a}"] for a in "xyz"])
        task["max_task_error"] = float(np.max(np.linalg.norm(gap, axis=0))) if t.size else 0.0
    if "rot_err" in log:
        task["max_orientation_error"] = float(np.max(log["rot_err"])) if t.size else 0.0
    if "theta1" in log and t.size:  # the adaptive controller's payload estimate (kg)
        task["final_payload_estimate"] = float(log["theta1"][-1])
    if "rls1" in log and t.size:  # the RLS estimator's payload estimate (kg)
        task["final_rls_estimate"] = float(log["rls1"][-1])
    return {
        "scenario": info.name,
        "title": info.title,
        "figure": info.figure,
        "robot": info.robot,
        "controller": info.controller,
        "completed": returncode == 0,
        "message": message,
        "max_tracking_error": info.max_tracking_error,
        "joints": joints,
        "saturation_engaged": bool(np.any(log["ctrl_status"] == 16)),
        "trajectory_status_max": int(np.max(log["traj_status"])),
        "simulated_s": simulated,
        "wall_s": wall,
        "steps": steps,
        "steps_per_second": steps / wall if wall > 0 else None,
        "gains": info.gains,
        **task,
    }


#: The files of a result folder besides its figures and manifest.
RESULT_FILES = ("harness.cfg", "log.csv", "summary.json")


def legacy_result_files(folder: Path) -> set[str] | None:
    """The files a result folder of an older robogen (no MANIFEST.json)
    proves are ours: its summary.json names the scenario and the figures."""
    try:
        summary = json.loads((folder / "summary.json").read_bytes())
    except (OSError, ValueError):
        return None
    if not isinstance(summary, dict) or "scenario" not in summary or "joints" not in summary:
        return None
    figures = summary.get("figures", [])
    if not isinstance(figures, list) or not all(isinstance(f, str) and "/" not in f for f in figures):
        return None
    return set(RESULT_FILES) | set(figures)


def _die_with_parent() -> None:  # pragma: no cover - runs in the child, between fork and exec
    """Have the kernel kill the harness when the Python process dies (even by
    ``kill -9``), so that no orphan writes on (Linux's PR_SET_PDEATHSIG)."""
    libc = ctypes.CDLL(ctypes.util.find_library("c"), use_errno=True)
    libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
    if os.getppid() == 1:  # the parent died before the prctl
        os._exit(1)


_PR_SET_PDEATHSIG = 1


def run_harness(binary: Path, config: Path, log: Path, *,
                binary_log: bool = False) -> subprocess.CompletedProcess[str]:
    """Run the harness; it dies with this process (Linux) and is killed if
    this process is interrupted. Paths go to it as whole arguments.
    ``binary_log``: the log's rows as raw doubles (:func:`read_binary_log`)."""
    preexec = _die_with_parent if sys.platform.startswith("linux") else None
    arguments = [str(binary), str(config), str(log)] + (["--binary"] if binary_log else [])
    with subprocess.Popen(arguments, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, preexec_fn=preexec) as process:
        try:
            stdout, stderr = process.communicate()
        except BaseException:
            process.kill()
            raise
    return subprocess.CompletedProcess(process.args, process.returncode, stdout, stderr)


def scenario_harness(scenario: Scenario) -> tuple[Path, ModelSource]:
    """The harness binary of a scenario's robot (built when missing) and
    the generated C it was built from. Every parameter reaches the harness
    in its configuration, so an overlay's defaults or a plant's values need
    no C of their own: the robot file's generated C serves, and every
    variant of a scenario (a ``sweep``) shares one binary."""
    from ..describe.overlay import plain_description

    plain = plain_description(scenario.robot)
    source = model_source(plain)
    return build_harness(plain, source), source


def plan_of(scenario: Scenario, *, loop_check: bool = True) -> RunPlan:
    """The plan of a validated scenario (:func:`plan_and_source`)."""
    return plan_and_source(scenario, loop_check=loop_check)[0]


def plan_and_source(scenario: Scenario, *, loop_check: bool = True) -> tuple[RunPlan, ModelSource]:
    """The plan of a validated scenario: its harness configuration, its
    robot's generated C (generated now when missing, the harness built),
    and with ``loop_check`` the sampled loop check's warning (the check
    only warns: the thesis runs some unstable cases on purpose, and a
    sweep looks for them); and where that C is (``found`` names it when
    a stored plan uses it again)."""
    from .config import harness_config

    warning = None
    if loop_check:
        from .loopcheck import scenario_loop_check

        loop = scenario_loop_check(scenario)
        warning = loop.warning() if loop is not None else None
    _, source = scenario_harness(scenario)
    plan = RunPlan(info=run_info(scenario), config=tuple(harness_config(scenario)), model_folder=str(source.folder),
                   model_origin=source.origin, loop_warning=warning,
                   expected_log_bytes=scenario.expected_log_bytes)
    return plan, source


@dataclass(frozen=True)
class Execution:
    """One harness run of a scenario: its log as columns and its summary."""

    log: dict[str, np.ndarray]
    summary: dict[str, Any]
    returncode: int
    message: str
    origin: str  #: which generated C the harness was built from (ModelSource.origin)


def execute_plan(plan: RunPlan, folder: Path, *, binary_log: bool = False) -> Execution:
    """Build (if needed) and run the harness of ``plan`` in ``folder``
    (a folder of the caller's own: ``harness.cfg`` and the log go there, as
    ``log.csv``, or ``log.f64`` with ``binary_log``), and summarise the run.

    Raises:
        SimulationError: the harness could not be built or configured.
    """
    binary = compile_harness(plan.info.robot, Path(plan.model_folder))
    log_path = folder / ("log.f64" if binary_log else "log.csv")
    config = folder / "harness.cfg"
    config.write_text("\n".join(plan.config) + "\n")
    start = time.perf_counter()
    result = run_harness(binary, config, log_path, binary_log=binary_log)
    wall = time.perf_counter() - start
    message = result.stderr.strip()
    # 3 diverged, 5 tracking lost, 6 stopped at a joint limit
    if result.returncode not in (0, 3, 5, EXIT_JOINT_LIMIT) or not log_path.is_file():
        raise SimulationError(message or f"harness exited with status {result.returncode}")
    harness_summary = json.loads(result.stdout) if result.returncode in (0, EXIT_JOINT_LIMIT) else {}
    wall = float(harness_summary.get("wall_s", 0.0)) or wall
    log = read_binary_log(log_path) if binary_log else read_log(log_path)
    summary = summarise(plan.info, log, wall, result.returncode, message or "ok")
    summary["cpu_s"] = harness_summary.get("cpu_s")  # the loop's CPU time; wall_s is its monotonic wall time
    summary["joint_limit"] = harness_summary.get("joint_limit")
    return Execution(log, summary, result.returncode, message, plan.model_origin)


def execute_scenario(scenario: Scenario, folder: Path, *, binary_log: bool = False) -> Execution:
    """:func:`execute_plan` of the scenario's plan (without its loop check)."""
    return execute_plan(plan_of(scenario, loop_check=False), folder, binary_log=binary_log)


def run_plan(plan: RunPlan, out: Path, *, plots: bool = True, scenario: Scenario | None = None,
             animate: bool = False) -> RunResult:
    """Build (if needed) and run the harness; write log, summary and figures
    (and with ``animate`` the arm's animation ``arm.gif``, see
    :mod:`generator.simulate.animation`, which draws the arm of ``scenario``,
    the validated scenario of ``plan``).

    The result folder ``out`` is written whole in a staging folder beside it
    and renamed into place when complete (:mod:`generator.outputs`): a killed
    run leaves the previous complete result or none. An existing ``out`` is
    replaced only when it is a result folder robogen wrote.

    Raises:
        SimulationError: the harness could not be built or configured.
            A diverged run, or one that lost tracking (exit 5), does not raise: its summary says so
            (``completed: false``) and the log is kept.
        generator.outputs.OutputError: ``out`` is in the way.
    """
    if animate and scenario is None:
        raise ValueError("an animation needs the validated scenario")
    old = owned_files(out, "result folder", legacy=legacy_result_files)
    staging = staging_folder(out)
    try:
        execution = execute_plan(plan, staging)
        log, summary = execution.log, execution.summary
        if plots:
            from .plots import write_figures

            summary["figures"] = write_figures(plan.info, log, staging)
        if animate and scenario is not None:
            from .animation import write_animation

            written = write_animation(scenario, log, staging)
            summary.setdefault("figures", []).append(written.name)
            summary["animation"] = {"file": written.name, "frames": written.frames, "fps": written.fps,
                                    "bytes": written.bytes, "seconds": written.seconds,
                                    "last_tool_point": [float(v) for v in written.drawn_tip]}
        (staging / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
        manifest = {"robogen": "sim result", "scenario": plan.info.name, **folder_manifest_fields(staging)}
        (staging / MANIFEST).write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
        commit_folder(staging, out, old)
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)
    return RunResult(plan.info, out / "log.csv", summary, execution.returncode, execution.message,
                     execution.origin)


def run_scenario(scenario: Scenario, out: Path, *, plots: bool = True, animate: bool = False) -> RunResult:
    """:func:`run_plan` of a validated scenario (without its loop check)."""
    return run_plan(plan_of(scenario, loop_check=False), out, plots=plots, scenario=scenario, animate=animate)
