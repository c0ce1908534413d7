"""The output folder of a sweep: ``results.csv``, its figures and ``report.md``.

* ``results.csv``: one row per run, in run order: the run's index (and its
  sample for Monte Carlo), the varied values, status, max |qd - q| over the
  joints and per joint (rad), the RMS error over joints and time (rad), the
  largest |u| (N m), simulated and harness wall time, the whole task's time
  in its worker (s), the loop check's warning and the message. Numbers are
  written with ``repr``: they read back as the very doubles of the runs.
* ``max_error.png``: for a grid, max |qd - q| over one axis (a line) or two
  (a heatmap; more axes: the worst over the others); runs that did not
  complete are marked with their status.
* ``bands.png`` and ``bands.csv``: for Monte Carlo, the 5, 50 and 95
  percentiles over the completed runs of max_j |qd_j - q_j| at each log time.
* ``report.md``: what ran and what came out, in a few lines and tables.

The folder is written whole in a staging folder and renamed into place
(:mod:`generator.outputs`); an existing one is replaced only when a sweep
wrote it.
"""

from __future__ import annotations

import csv
import io
import json
import shutil
from collections import Counter
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..outputs import MANIFEST, commit_folder, folder_manifest_fields, owned_files, staging_folder
from .sweep import PERCENTILES, SweepPlan

#: The numeric columns of a row, after the varied values and the status.
_TAIL = ("max_error", "rms_error", "max_torque", "simulated_s", "wall_s", "task_s")
#: Short labels of the statuses in the heatmap's cells.
_LABELS = {"diverged": "div", "tracking_lost": "lost", "joint_limit": "limit", "invalid": "inv",
           "failed": "fail", "error": "err"}
WHAT = "sweep folder"


def check_out(out: Path) -> set[str] | None:
    """The files of ``out`` a sweep wrote (None: no folder); raises
    :class:`generator.outputs.OutputError` when it is in the way (checked
    before anything runs)."""
    return owned_files(out, WHAT)


def _number(value: Any) -> str:
    return "" if value is None else repr(float(value))


def results_csv(plan: SweepPlan, rows: Sequence[dict[str, Any]]) -> str:
    """The text of ``results.csv``."""
    n = plan.base.robot.dof
    head = ["run"] + (["sample"] if plan.monte_carlo else []) + list(plan.keys) + ["status"]
    numbers = ["max_error"] + [f"max_error_{j}" for j in range(1, n + 1)] + list(_TAIL[1:])
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(head + numbers + ["loop_check", "message"])
    for index, (point, row) in enumerate(zip(plan.points, rows)):
        line = [str(index)] + ([str(index)] if plan.monte_carlo else [])
        line += [_number(point[k]) for k in plan.keys] + [row["status"]]
        line += [_number(row.get(name)) for name in numbers]
        writer.writerow(line + [row.get("loop_check", ""), row.get("message", "")])
    return buffer.getvalue()


def _grid(plan: SweepPlan, rows: Sequence[dict[str, Any]]) -> tuple[np.ndarray, np.ndarray]:
    """Max error and 'completed' on the grid's first two axes (one axis: a
    row of one), the worst over any further axes."""
    shape = [len(a.values) for a in plan.axes]
    error = np.array([r.get("max_error", np.nan) if r["status"] == "ok" else np.nan for r in rows], dtype=float)
    ok = np.array([r["status"] == "ok" for r in rows])
    if len(shape) == 1:
        shape = [1, shape[0]]
    error = error.reshape(shape[0], shape[1], -1)
    ok = ok.reshape(shape[0], shape[1], -1).all(axis=2)
    worst = np.full(ok.shape, np.nan)
    for index in np.ndindex(ok.shape):
        if ok[index]:
            worst[index] = np.max(error[index])
    return worst, ok


def _first_status(plan: SweepPlan, rows: Sequence[dict[str, Any]]) -> np.ndarray:
    """The status shown in each cell of :func:`_grid` (the first not ok)."""
    shape = [len(a.values) for a in plan.axes]
    if len(shape) == 1:
        shape = [1, shape[0]]
    statuses = np.array([r["status"] for r in rows], dtype=object).reshape(shape[0], shape[1], -1)
    out = np.empty(statuses.shape[:2], dtype=object)
    for index in np.ndindex(out.shape):
        bad = [s for s in statuses[index] if s != "ok"]
        out[index] = bad[0] if bad else "ok"
    return out


def write_grid_figure(plan: SweepPlan, rows: Sequence[dict[str, Any]], out: Path) -> str:
    """``max_error.png`` of a grid; returns its name."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    worst, ok = _grid(plan, rows)
    status = _first_status(plan, rows)
    title = f"{plan.base.name}: max |qd - q| (rad)"
    if len(plan.axes) == 1:
        axis = plan.axes[0]
        fig, ax = plt.subplots(figsize=(7, 4))
        x = np.array(axis.values)
        ax.semilogy(x[ok[0]], worst[0][ok[0]], "o-", label="completed")
        for xi, s in zip(x[~ok[0]], status[0][~ok[0]]):
            ax.axvline(xi, color="tab:red", alpha=0.3)
            ax.annotate(_LABELS.get(s, s), (xi, 0.98), xycoords=("data", "axes fraction"), ha="center",
                        va="top", fontsize=7, color="tab:red")
        ax.set_xlabel(axis.key)
        ax.set_ylabel("max |qd - q| (rad)")
        ax.grid(True, which="both", alpha=0.3)
    else:
        a0, a1 = plan.axes[0], plan.axes[1]
        fig, ax = plt.subplots(figsize=(1.2 + 0.55 * max(len(a1.values), 6), 1.2 + 0.45 * max(len(a0.values), 5)))
        finite = worst[np.isfinite(worst) & (worst > 0)]
        norm = LogNorm(vmin=finite.min(), vmax=finite.max()) if finite.size and finite.min() < finite.max() else None
        cmap = matplotlib.colormaps["viridis"].with_extremes(bad="lightgrey")
        image = ax.imshow(np.ma.masked_invalid(worst), origin="lower", aspect="auto", cmap=cmap, norm=norm)
        fig.colorbar(image, ax=ax, label="max |qd - q| (rad)")
        small = worst.size <= 225
        for (i, j), value in np.ndenumerate(worst):
            if not ok[i, j]:
                ax.text(j, i, _LABELS.get(status[i, j], status[i, j]), ha="center", va="center", fontsize=7)
            elif small:
                ax.text(j, i, f"{value:.2g}", ha="center", va="center", fontsize=6, color="white")
        ax.set_xticks(range(len(a1.values)), [f"{v:.3g}" for v in a1.values], rotation=45, fontsize=7)
        ax.set_yticks(range(len(a0.values)), [f"{v:.3g}" for v in a0.values], fontsize=7)
        ax.set_xlabel(a1.key)
        ax.set_ylabel(a0.key)
        if len(plan.axes) > 2:
            title += f", worst over {', '.join(a.key for a in plan.axes[2:])}"
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "max_error.png", dpi=110)
    plt.close(fig)
    return "max_error.png"


def bands(rows: Sequence[dict[str, Any]]) -> tuple[np.ndarray, np.ndarray, int] | None:
    """(t, percentiles x times, runs) over the completed runs of the longest
    log, or None when no run completed."""
    done = [r for r in rows if r["status"] == "ok" and "error" in r]
    if not done:
        return None
    length = max(len(r["t"]) for r in done)
    full = [r for r in done if len(r["t"]) == length]
    errors = np.stack([np.asarray(r["error"], dtype=float) for r in full])
    return np.asarray(full[0]["t"], dtype=float), np.percentile(errors, PERCENTILES, axis=0), len(full)


def write_bands(plan: SweepPlan, rows: Sequence[dict[str, Any]], out: Path) -> list[str]:
    """``bands.png`` and ``bands.csv`` of Monte Carlo runs; their names."""
    result = bands(rows)
    if result is None:
        return []
    t, p, runs = result
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lines = ["t," + ",".join(f"p{q}" for q in PERCENTILES)]
    lines += [",".join(repr(float(v)) for v in (t[k], *p[:, k])) for k in range(t.size)]
    (out / "bands.csv").write_text("\n".join(lines) + "\n")
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.fill_between(t, p[0], p[2], alpha=0.3, label=f"{PERCENTILES[0]}-{PERCENTILES[2]} %")
    ax.plot(t, p[1], label="median")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("max_j |qd_j - q_j| (rad)")
    ax.set_title(f"{plan.base.name}: {runs} runs, inertial parameters x [1 - {plan.spread:g}, 1 + {plan.spread:g}]",
                 fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "bands.png", dpi=110)
    plt.close(fig)
    return ["bands.png", "bands.csv"]


def _g(value: Any) -> str:
    return "-" if value is None else f"{float(value):.4g}"


def report_md(plan: SweepPlan, rows: Sequence[dict[str, Any]], command: str, wall: float, workers: str,
              figures: Sequence[str]) -> str:
    """The text of ``report.md``."""
    counts = Counter(r["status"] for r in rows)
    lines = [f"# Sweep of {plan.base.name}", "", f"`{command}`", "",
             f"Scenario `{plan.source}` ({plan.base.title}), controller {plan.base.controller.kind}.",
             f"{len(rows)} runs in {wall:.1f} s on {workers}: "
             + ", ".join(f"{counts[s]} {s}" for s in sorted(counts)) + ".", ""]
    ok = [(i, r) for i, r in enumerate(rows) if r["status"] == "ok"]
    if ok:
        best = min(ok, key=lambda item: item[1]["max_error"])
        worst = max(ok, key=lambda item: item[1]["max_error"])
        for label, (i, r) in (("Smallest", best), ("Largest", worst)):
            values = ", ".join(f"{k} = {plan.points[i][k]:.4g}" for k in plan.keys) if not plan.monte_carlo \
                else f"sample {i}"
            lines.append(f"{label} max |qd - q| of a completed run: {r['max_error']:.4g} rad ({values}).")
        lines.append("")
    if plan.monte_carlo:
        names = ", ".join(k.split(".", 1)[1] for k in plan.keys)
        lines += [(f"Monte Carlo: {plan.samples} samples, seed {plan.seed}; every inertial parameter of the "
                   f"plant ({names}) times a factor uniform in [{1 - plan.spread:g}, {1 + plan.spread:g}]; "
                   "the controller keeps the nominal model."), ""]
        if ok:
            errors = np.array([r["max_error"] for _, r in ok])
            q = np.percentile(errors, PERCENTILES)
            lines += ["| percentile of max error over the completed runs | " + " | ".join(f"{p} %" for p in
                                                                                    PERCENTILES) + " |",
                      "|---|" + "---|" * len(PERCENTILES),
                      "| max \\|qd - q\\| (rad) | " + " | ".join(f"{v:.4g}" for v in q) + " |", ""]
    else:
        bad = [(i, r) for i, r in enumerate(rows) if r["status"] != "ok"]
        if bad:
            lines.append("Runs that did not complete:")
            lines.append("")
            for i, r in bad[:20]:
                values = ", ".join(f"{k} = {plan.points[i][k]:.4g}" for k in plan.keys)
                lines.append(f"- run {i} ({values}): {r['status']}" + (f": {r['message']}" if r.get("message") else ""))
            if len(bad) > 20:
                lines.append(f"- ... and {len(bad) - 20} more (results.csv)")
            lines.append("")
        if len(plan.axes) <= 2:
            lines += _first_failures(plan, rows) + _grid_table(plan, rows)
    lines += ["Files: results.csv" + "".join(f", {f}" for f in figures) + ".", ""]
    return "\n".join(lines)


def _first_failures(plan: SweepPlan, rows: Sequence[dict[str, Any]]) -> list[str]:
    """Where runs stop completing along the first axis (each value of the
    second axis, if any): the first value of the first axis whose run did
    not complete, e.g. the omega at which a controller degrades."""
    first = plan.axes[0]
    others = plan.axes[1].values if len(plan.axes) == 2 else (None,)
    status = np.array([r["status"] for r in rows], dtype=object).reshape(len(first.values), len(others))
    lines = []
    for j, other in enumerate(others):
        bad = [i for i in range(len(first.values)) if status[i, j] != "ok"]
        where = f" at {plan.axes[1].key} = {other:.4g}" if other is not None else ""
        if bad:
            lines.append(f"- {where.strip() or 'all runs'}: the first {first.key} whose run did not complete is "
                         f"{first.values[bad[0]]:.4g} ({status[bad[0], j]})")
        else:
            lines.append(f"- {where.strip() or 'all runs'}: every {first.key} from {first.values[0]:.4g} to "
                         f"{first.values[-1]:.4g} completed")
    return [f"Along {first.key}:", "", *lines, ""]


def _grid_table(plan: SweepPlan, rows: Sequence[dict[str, Any]]) -> list[str]:
    """max |qd - q| (rad) on a grid of one or two axes, the status where a run did not complete."""
    if len(rows) > 400:
        return []
    worst, ok = _grid(plan, rows)
    status = _first_status(plan, rows)
    columns = plan.axes[-1]
    label = plan.axes[0].key if len(plan.axes) == 2 else ""
    lines = [f"max |qd - q| (rad); columns: {columns.key}" + (f", rows: {label}" if label else ""), "",
             f"| {label} | " + " | ".join(f"{v:.4g}" for v in columns.values) + " |",
             "|---|" + "---|" * len(columns.values)]
    for i in range(worst.shape[0]):
        head = f"{plan.axes[0].values[i]:.4g}" if len(plan.axes) == 2 else ""
        cells = [f"{worst[i, j]:.3g}" if ok[i, j] else str(status[i, j]) for j in range(worst.shape[1])]
        lines.append(f"| {head} | " + " | ".join(cells) + " |")
    return lines + [""]


def write_sweep(plan: SweepPlan, rows: Sequence[dict[str, Any]], out: Path, command: str, wall: float,
                workers: str) -> list[str]:
    """Write the sweep folder ``out`` atomically; the names of its files."""
    old = check_out(out)
    staging = staging_folder(out)
    try:
        (staging / "results.csv").write_text(results_csv(plan, rows))
        figures = write_bands(plan, rows, staging) if plan.monte_carlo else [write_grid_figure(plan, rows, staging)]
        (staging / "report.md").write_text(report_md(plan, rows, command, wall, workers, figures))
        manifest = {"robogen": "sweep result", "scenario": plan.base.name, **folder_manifest_fields(staging)}
        (staging / MANIFEST).write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
        names = sorted(p.name for p in staging.iterdir())
        commit_folder(staging, out, old)
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)
    return names
