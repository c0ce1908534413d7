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
from typing import Any

import numpy as np

from ..describe.overlay import plain_description
from ..describe.robot import RobotDescription
from ..emit.toolchain import OPTIMISE_FLAGS, STRICT_FLAGS, BuildFailed, build_digest, c_compiler, compile_executable
from ..errors import GeneratorError
from ..native.models import ModelSource, model_source
from ..outputs import MANIFEST, commit_folder, folder_manifest_fields, owned_files, staging_folder
from .config import harness_config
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
    folder = (source or model_source(desc)).folder
    sources = sorted(p for p in folder.glob("*.c") if not p.name.endswith("_mex.c"))
    sources.append(ROOT / "sfunctions" / "harness.c")
    headers = sorted(folder.glob("*.h")) + sorted((ROOT / "sfunctions").glob("*.h"))
    compiler = c_compiler()
    if compiler is None:
        raise SimulationError("no C compiler found (install gcc)")

    def command(out: str) -> list[str]:
        return [compiler, *STRICT_FLAGS, *flags, "-DSL_LITE", f'-DH_BINDING="{desc.name}_harness.h"',
                f"-I{ROOT / 'sfunctions'}", f"-I{folder}", *map(str, sources), "-o", out, "-lm"]

    target_dir = ROOT / "build" / "harness" / f"{desc.name}-{build_digest(command('OUT'), folder, sources + headers)}"
    binary = target_dir / "harness"
    if binary.is_file():
        return binary
    try:
        return compile_executable(command, binary)
    except BuildFailed as exc:
        raise SimulationError(f"building the harness failed: {exc}") from None


@dataclass(frozen=True)
class RunResult:
    scenario: Scenario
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


def summarise(scenario: Scenario, log: dict[str, np.ndarray], wall: float, returncode: int,
              message: str) -> dict[str, Any]:
    """The key numbers of a run (``summary.json``)."""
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
    task: dict[str, float] = {}
    if scenario.controller.kind in ("ctc_task", "ctc_pose"):  # the task-space controllers' own error
        gap = np.stack([log[f"rd{a}"] - log[f"r{a}"] for a in "xyz"])
        task["max_task_error"] = float(np.max(np.linalg.norm(gap, axis=0))) if t.size else 0.0
    if "rot_err" in log:
        task["max_orientation_error"] = float(np.max(log["rot_err"])) if t.size else 0.0
    if "theta1" in log and t.size:  # the adaptive controller's payload estimate (kg)
        task["final_payload_estimate"] = float(log["theta1"][-1])
    if "rls1" in log and t.size:  # the RLS estimator's payload estimate (kg)
        task["final_rls_estimate"] = float(log["rls1"][-1])
    return {
        "scenario": scenario.name,
        "title": scenario.title,
        "figure": scenario.figure,
        "robot": scenario.robot.name,
        "controller": scenario.controller.kind,
        "completed": returncode == 0,
        "message": message,
        "max_tracking_error": scenario.max_tracking_error,
        "joints": joints,
        "saturation_engaged": bool(np.any(log["ctrl_status"] == 16)),
        "trajectory_status_max": int(np.max(log["traj_status"])),
        "simulated_s": simulated,
        "wall_s": wall,
        "steps": steps,
        "steps_per_second": steps / wall if wall > 0 else None,
        "gains": scenario.gains,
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
    plain = plain_description(scenario.robot)
    source = model_source(plain)
    return build_harness(plain, source), source


@dataclass(frozen=True)
class Execution:
    """One harness run of a scenario: its log as columns and its summary."""

    log: dict[str, np.ndarray]
    summary: dict[str, Any]
    returncode: int
    message: str
    source: ModelSource


def execute_scenario(scenario: Scenario, folder: Path, *, binary_log: bool = False) -> Execution:
    """Build (if needed) and run the harness of ``scenario`` in ``folder``
    (a folder of the caller's own: ``harness.cfg`` and the log go there, as
    ``log.csv``, or ``log.f64`` with ``binary_log``), and summarise the run.

    Raises:
        SimulationError: the harness could not be built or configured.
    """
    binary, source = scenario_harness(scenario)
    log_path = folder / ("log.f64" if binary_log else "log.csv")
    config = folder / "harness.cfg"
    config.write_text("\n".join(harness_config(scenario)) + "\n")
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
    summary = summarise(scenario, log, wall, result.returncode, message or "ok")
    summary["cpu_s"] = harness_summary.get("cpu_s")  # the loop's CPU time; wall_s is its monotonic wall time
    summary["joint_limit"] = harness_summary.get("joint_limit")
    return Execution(log, summary, result.returncode, message, source)


def run_scenario(scenario: Scenario, out: Path, *, plots: bool = True, animate: bool = False) -> RunResult:
    """Build (if needed) and run the harness; write log, summary and figures
    (and with ``animate`` the arm's animation ``arm.gif``, see
    :mod:`generator.simulate.animation`).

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
    old = owned_files(out, "result folder", legacy=legacy_result_files)
    staging = staging_folder(out)
    try:
        execution = execute_scenario(scenario, staging)
        log, summary, source = execution.log, execution.summary, execution.source
        if plots:
            from .plots import write_figures

            summary["figures"] = write_figures(scenario, log, staging)
        if animate:
            from .animation import write_animation

            written = write_animation(scenario, log, staging)
            summary.setdefault("figures", []).append(written.name)
            summary["animation"] = {"file": written.name, "frames": written.frames, "fps": written.fps,
                                    "bytes": written.bytes, "seconds": written.seconds,
                                    "last_tool_point": [float(v) for v in written.drawn_tip]}
        (staging / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
        manifest = {"robogen": "sim result", "scenario": scenario.name, **folder_manifest_fields(staging)}
        (staging / MANIFEST).write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
        commit_folder(staging, out, old)
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)
    return RunResult(scenario, out / "log.csv", summary, execution.returncode, execution.message, source.origin)
