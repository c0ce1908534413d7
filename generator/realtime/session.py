"""One real-time run: the runner process, its reports, and its recording.

A :class:`Session` writes the scenario's harness configuration into a
staging folder beside the output folder, starts the runner there (its
``log.csv`` and ``events.csv`` go there), reads the runner's report lines
and hands them to its listeners as JSON-ready records (samples in batches
of :data:`BATCH_S`), and at the run's end writes ``summary.json`` (the
``sim`` summary, :func:`generator.simulate.runner.summarise`, plus the
measured timing under ``realtime``) and the manifest, and renames the
staging folder into place (:mod:`generator.outputs`).
"""

from __future__ import annotations

import asyncio
import json
import shutil
import sys
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import GeneratorError
from ..outputs import MANIFEST, commit_folder, folder_manifest_fields, owned_files, staging_folder
from ..simulate.animation import arm_points_function
from ..simulate.config import harness_config
from ..simulate.runner import _die_with_parent, read_log, run_info, summarise
from ..simulate.scenario import Scenario
from .build import build_runner

#: Seconds between two batches of samples sent to the listeners (50 Hz).
BATCH_S = 0.02
#: Samples of the runner's report stream per controller sample (1 in DECIMATE).
DECIMATE = 5
#: Longest run (s) and its default when the scenario's own is not wanted.
MAX_DURATION = 3600.0
#: The result folder's files (the figures of sim are not drawn).
RT_FILES = ("harness.cfg", "log.csv", "events.csv", "summary.json")
#: The runner's end status of a run ended before its duration (``quit``).
END_QUIT = 7


class RealtimeError(GeneratorError):
    """The runner could not be started or ended badly."""


def _fields(words: list[str]) -> dict[str, Any]:
    """``key=value`` words as a record (numbers where they parse)."""
    out: dict[str, Any] = {}
    for word in words:
        key, _, value = word.partition("=")
        try:
            out[key] = int(value)
        except ValueError:
            try:
                out[key] = float(value)
            except ValueError:
                out[key] = value
    return out


def parse_report(line: str, nq: int) -> dict[str, Any] | None:
    """One report line of the runner as a record; None for a line it does not know."""
    words = line.split()
    if not words:
        return None
    kind = words[0]
    if kind == "s" and len(words) == 1 + 1 + 4 * nq:
        v = [float(w) for w in words[1:]]
        return {"type": "sample", "row": v}
    if kind == "ack" and len(words) == 4:
        return {"type": "ack", "name": words[1], "value": float(words[2]), "t": float(words[3])}
    if kind == "error":
        return {"type": "error", "message": " ".join(words[1:])}
    if kind in ("stat", "stats", "ready"):
        return {"type": kind, **_fields(words[1:])}
    if kind == "end" and len(words) >= 2:
        return {"type": "end", "status": int(words[1])}
    return None


class Session:
    """A run of a scenario on the real-time runner, recorded into ``out``."""

    def __init__(self, scenario: Scenario, out: Path, duration: float | None = None,
                 plant_process: bool = False):
        self.plant_process = plant_process  #: the plant in its own process, over shared memory
        self.scenario = scenario if duration is None else replace(scenario, duration=float(duration))
        self.out = out
        self.nq = scenario.robot.dof
        self.listeners: list[Callable[[dict[str, Any]], None]] = []
        self.ready: dict[str, Any] = {}
        self.last_stat: dict[str, Any] = {}
        self.final: dict[str, Any] | None = None
        self.saved: Path | None = None
        self.summary: dict[str, Any] | None = None  #: summary.json's record, once saved
        self.events: list[dict[str, Any]] = []
        self.errors: list[str] = []
        self.running = False
        self.done = asyncio.Event()
        self._pending: list[list[float]] = []
        self._process: asyncio.subprocess.Process | None = None
        self._old: set[str] | None = None
        self._staging: Path | None = None
        self._tasks: list[asyncio.Task[None]] = []
        self._started = 0.0
        self._arm: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None
        self._arm_p = np.zeros(0)

    # ------------------------------------------------------------ lifetime
    async def open(self) -> None:
        """Build (when needed) and start the runner; returns when it is ready.

        Raises:
            generator.outputs.OutputError: ``out`` is in the way.
            RealtimeError: the runner did not start.
        """
        self._old = owned_files(self.out, "result folder")
        binary = build_runner(self.scenario)
        # the 3-D view: the model's frames (the animation's function), with the plant's parameters
        self._arm = await asyncio.to_thread(arm_points_function, self.scenario.robot)
        self._arm_p = np.asarray(self.scenario.plant_parameters, dtype=float)
        self._staging = staging_folder(self.out)
        config = self._staging / "harness.cfg"
        config.write_text("\n".join(harness_config(self.scenario)) + "\n")
        preexec = _die_with_parent if sys.platform.startswith("linux") else None
        self._process = await asyncio.create_subprocess_exec(
            str(binary), str(config), str(self._staging / "log.csv"), str(self._staging / "events.csv"),
            str(DECIMATE), *(["plant-process"] if self.plant_process else []), stdin=asyncio.subprocess.PIPE, stdout=asyncio.subprocess.PIPE,
            stderr=asyncio.subprocess.PIPE, preexec_fn=preexec)
        assert self._process.stdout is not None
        line = await self._process.stdout.readline()
        report = parse_report(line.decode(errors="replace"), self.nq)
        if report is None or report["type"] != "ready":
            stderr = (await self._process.stderr.read()).decode(errors="replace").strip() if self._process.stderr else ""
            self._discard()
            raise RealtimeError(f"the real-time runner did not start: {stderr or line.decode(errors='replace')}")
        self.ready = report
        self._tasks = [asyncio.create_task(self._read()), asyncio.create_task(self._flush())]

    async def send(self, line: str) -> None:
        """One command line to the runner (already validated)."""
        if self._process is None or self._process.stdin is None or self.done.is_set():
            raise RealtimeError("the run has ended")
        if line == "start" and not self.running and not self._started:
            self._started = time.perf_counter()
        self._process.stdin.write((line + "\n").encode())
        await self._process.stdin.drain()

    async def close(self) -> None:
        """End the run (``quit`` when it is still going) and wait for its recording."""
        if not self.done.is_set() and self._process is not None and self._process.returncode is None:
            try:
                await self.send("quit")
            except (RealtimeError, ConnectionError):
                pass
        await self.done.wait()
        for task in self._tasks:
            task.cancel()
        self._discard()

    def _discard(self) -> None:
        if self._staging is not None and self._staging.exists():
            shutil.rmtree(self._staging, ignore_errors=True)

    # ------------------------------------------------------------- reports
    def _emit(self, record: dict[str, Any]) -> None:
        for listener in list(self.listeners):
            listener(record)

    async def _flush(self) -> None:
        while True:
            await asyncio.sleep(BATCH_S)
            if self._pending:
                rows, self._pending = self._pending, []
                self._emit({"type": "samples", "rows": rows, **self._arm_record(rows[-1])})

    def _arm_record(self, row: list[float]) -> dict[str, Any]:
        """The 3-D view's stick figure at a sample row (t, qd.., q.., ...): ``arm``
        with its time, its q and the frame origins R T_0 .. R T_n and the tool point (m)."""
        if self._arm is None:
            return {}
        q = row[1 + self.nq:1 + 2 * self.nq]
        points = self._arm(self._arm_p, np.asarray(q))[0]
        return {"arm": {"t": row[0], "q": q, "points": points.tolist()}}

    async def _read(self) -> None:
        assert self._process is not None and self._process.stdout is not None
        status = None
        try:
            async for raw in self._process.stdout:
                report = parse_report(raw.decode(errors="replace"), self.nq)
                if report is None:
                    continue
                kind = report["type"]
                if kind == "sample":
                    self._pending.append(report["row"])
                    continue
                if kind == "ack":
                    self.events.append(report)
                    if report["name"] in ("start", "stop"):
                        self.running = report["name"] == "start"
                elif kind == "error":
                    self.errors.append(report["message"])
                elif kind == "stat":
                    self.last_stat = report
                elif kind == "stats":
                    self.final = report
                elif kind == "end":
                    status = report["status"]
                self._emit(report)
            await self._process.wait()
            stderr = (await self._process.stderr.read()).decode(errors="replace").strip() \
                if self._process.stderr else ""
            self.running = False
            if self._pending:
                rows, self._pending = self._pending, []
                self._emit({"type": "samples", "rows": rows, **self._arm_record(rows[-1])})
            self._save(status, stderr)
        except Exception as exc:  # noqa: BLE001 - reported to the page and the CLI, never swallowed
            self.errors.append(f"recording failed: {exc}")
            self._emit({"type": "error", "message": f"recording failed: {exc}"})
        finally:
            self.done.set()

    # ----------------------------------------------------------- recording
    def _save(self, status: int | None, stderr: str) -> None:
        """summary.json and the manifest into the staging folder, renamed to ``out``."""
        staging = self._staging
        assert staging is not None
        if status is None or not (staging / "log.csv").is_file():
            raise RealtimeError(f"the runner ended without its recording: {stderr or 'no end report'}")
        if len((staging / "log.csv").read_bytes().splitlines()) < 2:
            self._emit({"type": "error", "message": "nothing was recorded: the run was never started"})
            self.errors.append("nothing was recorded: the run was never started")
            return
        log = read_log(staging / "log.csv")
        final = self.final or {}
        message = {0: "ok", END_QUIT: f"ended by the user at t = {final.get('t', 0.0):.6g} s"}.get(
            status, stderr or f"runner status {status}")
        wall = time.perf_counter() - self._started if self._started else 0.0
        summary = summarise(run_info(self.scenario), log, wall, 0 if status in (0, END_QUIT) else status, message)
        summary["realtime"] = {
            "scheduler": self.ready.get("scheduler"), "period_s": self.ready.get("period"),
            "plant": self.ready.get("plant"),
            "ended": "duration" if status == 0 else ("user" if status == END_QUIT else "error"),
            "events": len(self.events), **{k: v for k, v in final.items() if k != "type"}}
        (staging / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
        manifest = {"robogen": "rt result", "scenario": self.scenario.name, **folder_manifest_fields(staging)}
        (staging / MANIFEST).write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
        commit_folder(staging, self.out, self._old)
        self.saved = self.out
        self.summary = summary
        self._emit({"type": "saved", "out": str(self.out), "rows": int(log["t"].size)})


async def run_headless(scenario: Scenario, out: Path, duration: float | None,
                       commands: list[tuple[float, str]] | None = None, plant_process: bool = False) -> Session:
    """A run without the dashboard: start, the ``commands`` (simulated time s,
    validated command line) as the run passes them, to the run's end.

    Raises:
        RealtimeError: the runner failed or the recording could not be written.
    """
    session = Session(scenario, out, duration, plant_process)
    queue = sorted(commands or [])

    def on_report(record: dict[str, Any]) -> None:
        if record["type"] == "samples" and queue:
            t = record["rows"][-1][0]
            while queue and queue[0][0] <= t:
                asyncio.get_running_loop().create_task(session.send(queue.pop(0)[1]))

    session.listeners.append(on_report)
    await session.open()
    await session.send("start")
    await session.done.wait()
    await session.close()
    if session.saved is None:
        raise RealtimeError("; ".join(session.errors) or "the run was not recorded")
    return session
