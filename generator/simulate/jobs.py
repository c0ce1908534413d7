"""One run of a batch, the unit both ``sim --jobs`` (a forked process pool)
and ``sweep`` (dask workers) hand to another process.

Each function takes and returns plain picklable values, so that whatever
runs it (``concurrent.futures``, ``dask.distributed``, this process) gets
the same numbers.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ..describe.overlay import ParameterOverlay
from .scenario import Scenario, load_scenario


def load_job(path: str, overlay: ParameterOverlay | None) -> Scenario:
    """The validated scenario of ``path`` (``sim`` checks every file first)."""
    return load_scenario(path, overlay)


def run_job(scenario: Scenario, out: Path, plots: bool, animate: bool = False) -> tuple[dict[str, Any], int, str, str | None]:
    """Run one scenario into the result folder ``out``: its summary, the
    harness' exit status, the model origin and the sampled loop check's
    warning, if any (the check only warns: the thesis runs some unstable
    cases on purpose, and a sweep looks for them)."""
    from .loopcheck import scenario_loop_check
    from .runner import run_scenario

    loop = scenario_loop_check(scenario)
    warning = loop.warning() if loop is not None else None
    result = run_scenario(scenario, out, plots=plots, animate=animate)
    return result.summary, result.returncode, result.model, warning
