"""Build the harness of a robot, run a scenario on it, summarise the run.

``run_scenario`` writes the harness configuration of a validated scenario,
builds ``build/harness/<robot>/harness`` from the generated S-functions
when needed, runs it, and writes ``log.csv``, ``summary.json`` and the PNG
figures into the output folder.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..describe.robot import RobotDescription
from ..emit.toolchain import OPTIMISE_FLAGS, STRICT_FLAGS, c_compiler
from ..errors import GeneratorError
from .config import harness_config
from .scenario import Scenario

ROOT = Path(__file__).resolve().parents[2]


class SimulationError(GeneratorError):
    """The harness failed or the simulation diverged."""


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
    compiler = c_compiler()
    if compiler is None:
        raise SimulationError("no C compiler found (install gcc)")
    target_dir = ROOT / "build" / "harness" / desc.name
    binary = target_dir / "harness"
    cmd = [compiler, *STRICT_FLAGS, *OPTIMISE_FLAGS, "-DSL_LITE", f'-DH_BINDING="{desc.name}_harness.h"',
           f"-I{ROOT / 'sfunctions'}", f"-I{folder}", *map(str, sources), "-o", str(binary), "-lm"]
    digest = hashlib.sha256(" ".join(cmd).encode())
    for path in sources + headers:
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    stamp = target_dir / "sources.sha256"
    if binary.is_file() and stamp.is_file() and stamp.read_text() == digest.hexdigest():
        return binary
    target_dir.mkdir(parents=True, exist_ok=True)
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        raise SimulationError(f"building the harness failed: {result.stderr.strip().splitlines()[-1]}")
    stamp.write_text(digest.hexdigest())
    return binary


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
    return {
        "scenario": scenario.name,
        "title": scenario.title,
        "figure": scenario.figure,
        "robot": scenario.robot.name,
        "controller": scenario.controller.kind,
        "completed": returncode == 0,
        "message": message,
        "joints": joints,
        "saturation_engaged": bool(np.any(log["ctrl_status"] == 16)),
        "trajectory_status_max": int(np.max(log["traj_status"])),
        "simulated_s": simulated,
        "wall_s": wall,
        "steps": steps,
        "steps_per_second": steps / wall if wall > 0 else None,
        "gains": scenario.gains,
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
    config.write_text("\n".join([*harness_config(scenario), f"log {log_path}"]) + "\n")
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
    if plots:
        from .plots import write_figures

        summary["figures"] = write_figures(scenario, log, out)
    (out / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
    return RunResult(scenario, log_path, summary, result.returncode, message)
