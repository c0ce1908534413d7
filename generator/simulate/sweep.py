"""Parameter sweeps and Monte Carlo runs of one scenario (``sweep``).

A sweep is a list of runs of one scenario file, each with some of its
values changed: a grid (the cartesian product of ``--vary KEY=START:STOP:COUNT``
axes, last axis fastest) or Monte Carlo draws (every inertial parameter of the
plant scaled by a seeded factor in [1 - spread, 1 + spread]). The runs are
tasks of a ``dask.distributed`` cluster; each one edits the parsed file
(:func:`varied_data`), validates it with the scenario reader and runs it with
the same function as ``sim --jobs`` (:func:`generator.simulate.jobs.run_job`, by :func:`~generator.simulate.jobs.run_scenario_job`).
A run that the reader rejects, that diverges, loses tracking or fails is a
row with its status; the rows come back in run order, whatever order the
workers finish in.

Variable keys (anything else is a one-line error naming the key):

* ``controller.omega``, ``controller.zeta``: the model-based gains' design;
  ``controller.kp``, ``controller.ki``, ``controller.kd``: that gain, the same
  for every joint (it replaces the designed one);
* ``payload.mass`` (kg): the mass of every payload perturbation of the file,
  or of one picked up at t = 0 when it has none;
* ``robot.NAME``: the plant's value of the robot parameter NAME (the
  scenario's ``plant_parameters``; the controller keeps the nominal model);
* ``perturbations[K].value`` (a torque or voltage perturbation's amplitude),
  ``perturbations[K].mass`` (a payload's), K counted from 0 as in the file.
"""

from __future__ import annotations

import copy
import itertools
import math
import re
import tempfile
import time
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp

from ..describe.reader import parse_yaml, read_bytes
from ..describe.robot import RobotDescription
from ..errors import GeneratorError, UsageError
from .scenario import Scenario, scenario_from_data

#: Most values of one axis and most runs of one sweep.
MAX_AXIS_POINTS = 1000
MAX_RUNS = 10_000
#: How often dask reruns a task that raised (a worker that died is handled by
#: the scheduler's own ``allowed-failures``: its tasks go to another worker).
RETRIES = 2
#: The largest Monte Carlo spread: every factor stays positive.
MAX_SPREAD = 0.9
#: Percentiles of the Monte Carlo bands.
PERCENTILES = (5, 50, 95)

#: The variable keys as the error lists them.
VARIABLE_KEYS = ("controller.omega", "controller.zeta", "controller.kp", "controller.ki", "controller.kd",
                 "payload.mass", "robot.NAME", "perturbations[K].value", "perturbations[K].mass")
_CONTROLLER_KEYS = ("omega", "zeta", "kp", "ki", "kd")
_PERTURBATION = re.compile(r"perturbations\[([0-9]{1,6})\]\.(value|mass)\Z")
#: Harness exit status -> row status (see generator.simulate.runner).
STATUSES = {0: "ok", 3: "diverged", 5: "tracking_lost", 6: "joint_limit"}


@dataclass(frozen=True)
class Axis:
    """One ``--vary`` axis: a key and its values (inclusive linspace)."""

    key: str
    values: tuple[float, ...]


@dataclass(frozen=True)
class SweepPlan:
    """Every run of a sweep, in order.

    Attributes:
        source: the scenario file as given (errors name it).
        folder: its folder, absolute (its ``robot`` path is relative to it).
        data: the parsed file.
        base: the file's own scenario, validated.
        keys: the varied keys, the columns of ``results.csv``.
        points: one ``{key: value}`` per run.
        axes: the grid's axes (empty for Monte Carlo).
        samples, seed, spread: the Monte Carlo draws (samples 0 for a grid).
    """

    source: str
    folder: str
    data: Any
    base: Scenario
    keys: tuple[str, ...]
    points: tuple[dict[str, float], ...]
    axes: tuple[Axis, ...] = ()
    samples: int = 0
    seed: int = 0
    spread: float = 0.0

    @property
    def monte_carlo(self) -> bool:
        return self.samples > 0


# ------------------------------------------------------------------ keys and values


def axis_values(key: str, start: float, stop: float, count: int) -> Axis:
    """``count`` values from ``start`` to ``stop`` inclusive (one: ``start``)."""
    if not 1 <= count <= MAX_AXIS_POINTS:
        raise UsageError(f"--vary {key}: the count must be from 1 to {MAX_AXIS_POINTS}, got {count}")
    if count == 1 and stop != start:
        raise UsageError(f"--vary {key}: one value from {start:g} to {stop:g}: give the count 2 or more")
    return Axis(key, tuple(float(v) for v in np.linspace(start, stop, count)))


def check_key(key: str, scenario: Scenario, data: Mapping[str, Any]) -> None:
    """Raise a one-line :class:`UsageError` naming ``key`` unless a sweep can vary it in this scenario."""
    where = f"--vary {key}"
    controller = data.get("controller") if isinstance(data.get("controller"), dict) else {}
    perturbations = data.get("perturbations") or []
    if key.startswith("controller.") and key.split(".", 1)[1] in _CONTROLLER_KEYS:
        if scenario.controller.kind == "none":
            raise UsageError(f"{where}: the scenario has no controller (kind none)")
        if key.split(".", 1)[1] in ("omega", "zeta") and {"kp", "kd"} <= set(controller):
            raise UsageError(f"{where}: the scenario sets kp and kd itself; omega and zeta design no gain")
        return
    if key == "payload.mass":
        return
    if key.startswith("robot."):
        name = key.split(".", 1)[1]
        if name not in [q.name for q in scenario.robot.parameters]:
            raise UsageError(f"{where}: {scenario.robot.name} has no parameter {name!r}")
        return
    match = _PERTURBATION.match(key)
    if match:
        index, field = int(match.group(1)), match.group(2)
        if index >= len(perturbations):
            raise UsageError(f"{where}: the scenario has {len(perturbations)} perturbation(s), "
                             f"counted from 0")
        kind = perturbations[index].get("kind") if isinstance(perturbations[index], dict) else None
        wanted = "payload" if field == "mass" else ("torque", "voltage")
        if kind not in wanted:
            raise UsageError(f"{where}: perturbation {index} is a {kind} perturbation, which has no {field}")
        return
    raise UsageError(f"{where}: not a variable key (variable: {', '.join(VARIABLE_KEYS)})")


def varied_data(data: Mapping[str, Any], values: Mapping[str, float], dof: int) -> dict[str, Any]:
    """A copy of a parsed scenario file with ``values`` set (keys as
    :func:`check_key` accepts them); ``dof`` sizes the per-joint gains."""
    out = copy.deepcopy(dict(data))
    for key, value in values.items():
        value = float(value)
        if key.startswith("controller."):
            name = key.split(".", 1)[1]
            out["controller"] = dict(out["controller"])
            out["controller"][name] = [value] * dof if name in ("kp", "ki", "kd") else value
        elif key == "payload.mass":
            items = [dict(p) for p in out.get("perturbations") or []]
            payloads = [p for p in items if p.get("kind") == "payload"]
            for p in payloads:
                p["mass"] = value
            if not payloads:
                items.append({"kind": "payload", "time": 0.0, "mass": value})
            out["perturbations"] = items
        elif key.startswith("robot."):
            plant = dict(out.get("plant_parameters") or {})
            plant[key.split(".", 1)[1]] = value
            out["plant_parameters"] = plant
        else:
            match = _PERTURBATION.match(key)
            assert match is not None, key  # check_key let it through
            items = [dict(p) for p in out["perturbations"]]
            items[int(match.group(1))][match.group(2)] = value
            out["perturbations"] = items
    return out


def inertial_parameters(desc: RobotDescription) -> tuple[str, ...]:
    """The parameters (in the robot file's order) that only the links'
    inertial data use (masses, centres of mass, inertias): a length that
    also places a joint or the tool is kinematic, and is not one."""
    inertial: set[sp.Symbol] = set()
    other: set[sp.Symbol] = set()

    def symbols(values: Iterable[Any]) -> set[sp.Symbol]:
        found: set[sp.Symbol] = set()
        for value in values:
            if isinstance(value, sp.Basic):
                found |= value.free_symbols
        return found

    for joint in desc.joints:
        i = joint.inertial
        inertial |= symbols([i.mass, *i.com, *i.inertia])
        if joint.dh is not None:
            other |= symbols([joint.dh.a, joint.dh.alpha, joint.dh.d, joint.dh.theta])
        if joint.placement is not None:
            other |= symbols([*joint.placement.xyz, *joint.placement.rpy, *joint.placement.axis])
        if joint.drive is not None:
            other |= symbols(vars(joint.drive).values())
        other |= symbols(vars(joint.friction).values())
    other |= symbols([*desc.gravity, desc.base, desc.tool])
    names = inertial - other
    return tuple(q.name for q, s in zip(desc.parameters, desc.parameter_symbols) if s in names)


def monte_carlo_points(scenario: Scenario, samples: int, seed: int, spread: float) -> list[dict[str, float]]:
    """``samples`` draws of the plant's inertial parameters: each the
    scenario's plant value times a factor uniform in [1 - spread, 1 + spread],
    drawn from ``numpy.random.default_rng([seed, sample])`` (a sample's draw
    depends on the seed and its index only)."""
    if not 0.0 <= spread <= MAX_SPREAD:
        raise UsageError(f"--spread: must be from 0 to {MAX_SPREAD:g}, got {spread:g}")
    names = inertial_parameters(scenario.robot)
    if not names:
        raise UsageError(f"--samples: {scenario.robot.name} has no parameter used by its inertial data only")
    plant = dict(zip([q.name for q in scenario.robot.parameters], scenario.plant_parameters))
    points = []
    for sample in range(samples):
        factors = np.random.default_rng([seed, sample]).uniform(1.0 - spread, 1.0 + spread, len(names))
        points.append({f"robot.{name}": float(plant[name] * f) for name, f in zip(names, factors)})
    return points


def plan_sweep(path: str, axes: Sequence[Axis] = (), samples: int = 0, seed: int = 0,
               spread: float = 0.2) -> SweepPlan:
    """Validate the scenario file and the sweep's keys; list its runs.

    Raises:
        DescriptionError: the scenario file itself is invalid.
        UsageError: a key that cannot vary, a repeated key, too many runs,
            both or neither of a grid and Monte Carlo draws.
    """
    if axes and samples:
        raise UsageError("--samples: Monte Carlo draws and --vary axes are exclusive: give one")
    if not axes and not samples:
        raise UsageError("sweep: give --vary KEY=START:STOP:COUNT axes or --samples N")
    source = str(path)
    data = parse_yaml(read_bytes(path), source)
    folder = Path(path).resolve().parent
    base = scenario_from_data(data, source, folder)
    seen: set[str] = set()
    for axis in axes:
        if axis.key in seen:
            raise UsageError(f"--vary {axis.key}: given twice")
        seen.add(axis.key)
        check_key(axis.key, base, data)
    if samples:
        points = monte_carlo_points(base, samples, seed, spread)
        keys = tuple(points[0])
    else:
        runs = math.prod(len(a.values) for a in axes)
        if runs > MAX_RUNS:
            raise UsageError(f"--vary: {runs} runs; a sweep has at most {MAX_RUNS}")
        keys = tuple(a.key for a in axes)
        points = [dict(zip(keys, combo)) for combo in itertools.product(*(a.values for a in axes))]
    return SweepPlan(source=source, folder=str(folder), data=data, base=base, keys=keys, points=tuple(points),
                     axes=tuple(axes), samples=samples, seed=seed, spread=spread)


# ------------------------------------------------------------------ one run (in a worker)


def run_point(source: str, folder: str, data: Any, values: dict[str, float], dof: int) -> dict[str, Any]:
    """One run of a sweep, in whatever process runs it: the varied file
    validated and simulated in a temporary folder. Returns its row (plain
    values): ``status`` (``ok``, ``diverged``, ``tracking_lost``,
    ``joint_limit``, ``invalid``: the reader rejected the values, ``failed``:
    the harness did), ``message``, the summary's numbers (rad, N m, s) and
    ``t``, ``error`` (s, rad): max over the joints of |qd - q| at each log row."""
    from .jobs import run_scenario_job
    from .runner import read_log

    start = time.perf_counter()
    row: dict[str, Any] = {"status": "invalid", "message": ""}
    try:
        scenario = scenario_from_data(varied_data(data, values, dof), source, Path(folder))
    except GeneratorError as exc:
        row["message"] = str(exc)
        row["task_s"] = time.perf_counter() - start
        return row
    with tempfile.TemporaryDirectory(prefix="robogen-sweep-") as tmp:
        out = Path(tmp) / "run"
        try:
            summary, returncode, _, warning = run_scenario_job(scenario, out, False)
        except GeneratorError as exc:
            row.update(status="failed", message=str(exc), task_s=time.perf_counter() - start)
            return row
        log = read_log(out / "log.csv")
    joints = summary["joints"]
    n = len(joints)
    row.update(
        status=STATUSES.get(returncode, f"exit {returncode}"),
        message="" if returncode == 0 else summary["message"],
        loop_check=warning or "",
        max_error=max(j["max_abs_error"] for j in joints),
        rms_error=math.sqrt(sum(j["rms_error"] ** 2 for j in joints) / n),
        max_torque=max(j["peak_torque"] for j in joints),
        simulated_s=summary["simulated_s"], wall_s=summary["wall_s"],
        t=log["t"], error=np.max(np.abs(np.stack([log[f"qd{i}"] - log[f"q{i}"] for i in range(1, n + 1)])),
                                 axis=0))
    for j in joints:
        row[f"max_error_{j['joint']}"] = j["max_abs_error"]
    row["task_s"] = time.perf_counter() - start
    return row


# ------------------------------------------------------------------ the cluster


@contextmanager
def dask_client(scheduler: str | None, workers: int) -> Iterator[Any]:
    """A ``dask.distributed`` client: of the cluster at ``scheduler``, or of
    a new LocalCluster of ``workers`` processes, one thread each (the runs
    hold the GIL in the reader and a C process in the harness)."""
    import logging

    from dask.distributed import Client, LocalCluster

    if scheduler is not None:
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError, ValueError) as exc:
            raise UsageError(f"--scheduler {scheduler}: cannot connect ({str(exc).splitlines()[0][:200]})") from None
        with client:
            yield client
        return
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=logging.CRITICAL) as cluster, Client(cluster) as client:
        yield client


def run_sweep(plan: SweepPlan, client: Any, *, task: Callable[..., dict[str, Any]] = run_point,
              progress: Callable[[int, int], None] | None = None) -> list[dict[str, Any]]:
    """Every run of ``plan`` as a task of ``client``'s cluster; their rows in
    run order. The harness is built here, once, before any task starts: the
    workers find it by its content hash. A task that raised even after
    :data:`RETRIES` retries, or whose workers kept dying, is a row with the
    status ``error``."""
    from dask.distributed import as_completed

    from .runner import scenario_harness

    scenario_harness(plan.base)
    count = len(plan.points)
    dof = plan.base.robot.dof
    futures = client.map(task, [plan.source] * count, [plan.folder] * count, [plan.data] * count,
                         list(plan.points), [dof] * count, retries=RETRIES, pure=False)
    for done, _ in enumerate(as_completed(futures), start=1):
        if progress is not None:
            progress(done, count)
    rows = []
    for future in futures:
        if future.status == "finished":
            rows.append(future.result())
        else:
            exc = future.exception()
            rows.append({"status": "error", "message": (f"{type(exc).__name__}: {exc}".splitlines() or [""])[0]})
    for future in futures:
        future.release()
    return rows
