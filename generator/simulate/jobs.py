"""One run of a batch, the unit both ``sim --jobs`` (a forked process pool)
and ``sweep`` (dask workers) hand to another process.

Each function takes and returns plain picklable values, so that whatever
runs it (``concurrent.futures``, ``dask.distributed``, this process) gets
the same numbers. Loading a job of an unchanged scenario file reads its
stored plan (:mod:`generator.simulate.plan`) and imports no SymPy.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .plan import RunPlan, load_plan, plan_path, store_plan

if TYPE_CHECKING:
    from .scenario import Scenario


def load_job(path: str, overlay: str | None) -> RunPlan:
    """The plan of the scenario file ``path`` with the parameter overlay file
    ``overlay``: the stored one while its inputs are unchanged, else the
    scenario validated now (``sim`` checks every file before it runs any).

    Raises:
        DescriptionError: invalid scenario or overlay (file, key and problem named).
    """
    stored = plan_path(Path(path), Path(overlay) if overlay is not None else None)
    plan = load_plan(stored)
    if plan is None:
        scenario = load_scenario_job(path, overlay)
        from .runner import plan_and_source

        plan, source = plan_and_source(scenario)
        inputs = [Path(path), Path(scenario.robot.source)] + ([Path(overlay)] if overlay is not None else [])
        store_plan(stored, replace(plan, model_origin=source.found), inputs)
    return plan


def load_scenario_job(path: str, overlay: str | None) -> Scenario:
    """The validated scenario of ``path`` with the overlay file ``overlay``."""
    from .scenario import load_scenario

    if overlay is None:
        return load_scenario(path)
    from ..describe.overlay import load_overlay

    return load_scenario(path, load_overlay(overlay))


def run_job(plan: RunPlan, out: Path, plots: bool,
            scenario: Scenario | None = None) -> tuple[dict[str, Any], int, str, str | None]:
    """Run one plan into the result folder ``out``: its summary, the
    harness' exit status, the model origin and the sampled loop check's
    warning, if any. With ``scenario`` (the plan's validated scenario) the
    arm's animation is written too."""
    from .runner import run_plan

    result = run_plan(plan, out, plots=plots, scenario=scenario, animate=scenario is not None)
    return result.summary, result.returncode, result.model, plan.loop_warning


def run_scenario_job(scenario: Scenario, out: Path, plots: bool) -> tuple[dict[str, Any], int, str, str | None]:
    """:func:`run_job` of a validated scenario (``sweep``'s varied copies, which have no file)."""
    from .runner import plan_of

    return run_job(plan_of(scenario), out, plots)
