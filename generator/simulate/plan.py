"""A scenario resolved for the harness, in plain values, and its on-disk cache.

Validating a scenario derives the robot's model with SymPy, solves its
inverse kinematics and designs its gains: about a second before the
harness runs for a few milliseconds. What the run needs from all of that is
small and plain: the harness configuration, the generated C to build it
from, and the few names and numbers the summary and the figures print
(:class:`RunPlan`). ``sim`` keeps the plan of each scenario file it
validated, so that running an unchanged scenario again starts the harness
without importing SymPy.

A plan is stored as JSON under the model cache (``ROBOGEN_CACHE``; ``off``
keeps none), named by the hash of the scenario file's place and bytes, of
the overlay's bytes and of the generator itself; it lists every file its
validation read with its sha256, and is used only while they all still
hold those bytes and its generated folder still matches its manifest.
Anything else (missing, stale, unreadable) validates the scenario again.
This module imports neither SymPy nor the scenario reader.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib.metadata
import json
import os
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from ..cache import cache_dir

#: Bumped when the plan's fields change: older plan files are then never read.
PLAN_FORMAT = 1
#: Above this expected log size (bytes), ``sim`` says how large the log will be.
LARGE_LOG_BYTES = 100 * 10**6


@dataclass(frozen=True)
class RunInfo:
    """What a run's summary and figures name: plain values of a scenario."""

    name: str
    title: str
    figure: str
    robot: str  #: the robot's name
    dof: int
    controller: str  #: the controller's kind ("pid", "ctc", "none", ...)
    step: float  #: s, the harness's base step
    max_tracking_error: float | None  #: rad or m; None: not checked
    gains: dict[str, list[float]] | None  #: kp, ki, kd per joint; None without a controller
    payload_events: tuple[tuple[float, float], ...] = ()  #: (time s, payload kg) of the plant


@dataclass(frozen=True)
class RunPlan:
    """A validated scenario as the harness runs it.

    Attributes:
        info: the names and numbers of its summary and figures.
        config: the lines of ``harness.cfg``.
        model_folder: the generated C the harness is built from.
        model_origin: that folder as ``sim`` reports it.
        loop_warning: the sampled loop check's warning, if any.
        expected_log_bytes: an upper bound of the size of ``log.csv``.
    """

    info: RunInfo
    config: tuple[str, ...]
    model_folder: str
    model_origin: str
    loop_warning: str | None
    expected_log_bytes: int


def plan_to_json(plan: RunPlan) -> dict[str, Any]:
    return asdict(plan)


def plan_from_json(data: dict[str, Any]) -> RunPlan:
    """The plan :func:`plan_to_json` wrote (KeyError, TypeError or ValueError when it is not one)."""
    info = dict(data["info"])
    info["payload_events"] = tuple((float(t), float(m)) for t, m in info["payload_events"])
    fields = dict(data)
    fields["info"] = RunInfo(**info)
    fields["config"] = tuple(str(line) for line in data["config"])
    plan = RunPlan(**fields)
    if not isinstance(plan.model_folder, str) or not isinstance(plan.info.dof, int):
        raise ValueError("not a run plan")
    return plan


def file_sha256(path: Path) -> str | None:
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return None


def _versions() -> str:
    """The numerical libraries whose results a plan holds (IK, gains)."""
    found = []
    for package in ("numpy", "scipy", "sympy"):
        try:
            found.append(f"{package} {importlib.metadata.version(package)}")
        except importlib.metadata.PackageNotFoundError:
            found.append(f"{package} -")
    return ", ".join(found)


def plan_path(scenario: Path, overlay: Path | None) -> Path | None:
    """Where the plan of ``scenario`` (with ``overlay``) is kept; None when
    caching is off or a file cannot be read (then it is validated, and
    that names the problem)."""
    from ..native.models import generator_digest

    folder = cache_dir()
    scenario_sha = file_sha256(scenario)
    overlay_sha = file_sha256(overlay) if overlay is not None else "-"
    if folder is None or scenario_sha is None or overlay_sha is None:
        return None
    key = hashlib.sha256("\n".join((f"robogen run plan {PLAN_FORMAT}", generator_digest(), _versions(),
                                    str(scenario.resolve()), scenario_sha, overlay_sha)).encode())
    return folder / "plans" / f"{key.hexdigest()[:32]}.json"


def load_plan(path: Path | None) -> RunPlan | None:
    """The plan stored at ``path`` when every input it lists still holds its
    bytes and its generated folder matches its manifest, else None."""
    from ..outputs import verify_folder

    if path is None or not path.is_file():
        return None
    try:
        data = json.loads(path.read_bytes())
        inputs = data["inputs"]
        plan = plan_from_json(data["plan"])
    except (OSError, ValueError, KeyError, TypeError):
        return None
    if not isinstance(inputs, dict) or any(file_sha256(Path(p)) != sha for p, sha in inputs.items()):
        return None
    folder = Path(plan.model_folder)
    if not folder.is_dir() or verify_folder(folder) is not None:
        return None
    return plan


def store_plan(path: Path | None, plan: RunPlan, inputs: list[Path]) -> None:
    """Keep ``plan`` at ``path`` with the sha256 of each of ``inputs``
    (atomically: a temporary file renamed; a failure to write is no error)."""
    if path is None:
        return
    shas = {str(p.resolve()): file_sha256(p) for p in inputs}
    if any(sha is None for sha in shas.values()):
        return
    text = json.dumps({"inputs": shas, "plan": plan_to_json(plan)}, indent=1, sort_keys=True)
    temporary: str | None = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile("w", dir=path.parent, delete=False, suffix=".tmp") as handle:
            temporary = handle.name
            handle.write(text)
        os.replace(temporary, path)
    except OSError:
        if temporary is not None:  # the file this call made, never another's
            with contextlib.suppress(OSError):
                os.unlink(temporary)
