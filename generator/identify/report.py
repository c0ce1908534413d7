"""The files of ``identify``'s output folder (issue 13): ``identified.json``,
``report.md``, ``params.yaml`` and the validation figure, as bytes (the CLI
writes the folder atomically)."""

from __future__ import annotations

import io
import json
from collections.abc import Sequence
from typing import Any

import numpy as np

from .base import BaseParameters
from .offline import MOVING_FRACTION, Estimate, Overlay, PhysicalCheck, Result
from .physical import LinkReport

FIGURE = "validation_torque.png"


def _finite(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None


def _estimate_json(e: Estimate, names: Sequence[str]) -> dict[str, Any]:
    return {"values": dict(zip(names, map(float, e.values))),
            "sigma": dict(zip(names, map(float, e.sigma))),
            "sigma_percent": {n: _finite(s) for n, s in zip(names, e.relative_sigma)},
            "residual_sigma": [float(v) for v in e.residual_sigma],
            "weights": [float(v) for v in e.weights]}


def identified_record(robot: str, base: BaseParameters, result: Result, overlay: Overlay,
                      inputs: dict[str, Any]) -> dict[str, Any]:
    """The JSON record: base names, groupings, nominal, OLS and WLS, condition, validation RMS."""
    c = result.conditioning
    names = list(base.base_names)
    return {
        "written_by": "robogen identify",
        "robot": robot,
        "inputs": inputs,
        "base": [{"name": n, "grouping": str(g), "nominal": float(v)}
                 for n, g, v in zip(names, base.grouping, result.nominal)],
        "exact_groupings": base.exact,
        "chosen": result.chosen,
        "ordinary": _estimate_json(result.identification.ordinary, names),
        "weighted": _estimate_json(result.identification.weighted, names),
        "condition": result.identification.condition,
        "rows": result.identification.rows,
        "filter": {"rate_hz": c.rate, "cutoff_hz": c.cutoff, "bandwidth_hz": c.bandwidth, "order": c.order,
                   "edge_samples": c.edge, "decimation": c.decimation, "kept_rate_hz": c.kept_rate},
        "validation": {"source": result.validation_source, "samples": result.validation.count,
                       "moving_samples": [int(v) for v in result.in_motion.sum(axis=0)],
                       "rms": [float(v) for v in result.rms],
                       "rms_unfiltered": [float(v) for v in result.rms_unfiltered]},
        "physical": _physical_json(result.physical, result.standard_names),
        "overlay": {"fitted": list(overlay.fitted), "undetermined": list(overlay.undetermined),
                    "residual_sigma_units": dict(zip(names, map(float, overlay.residual))),
                    "residual_norm": float(np.linalg.norm(overlay.residual)),
                    "unrepresented": list(overlay.unrepresented)},
    }


def _links_json(links: Sequence[LinkReport]) -> list[dict[str, Any]]:
    return [{"link": r.link, "mass": r.mass, "min_eigenvalue_J": r.min_eigenvalue, "triangle": list(r.triangle),
             "violations": list(r.violations)} for r in links]


def _physical_json(check: PhysicalCheck, names: Sequence[str]) -> dict[str, Any]:
    c = check.consistent
    return {"unconstrained": dict(zip(names, map(float, check.unconstrained))),
            "unconstrained_links": _links_json(check.unconstrained_links),
            "consistent": dict(zip(names, map(float, c.pi))), "consistent_links": _links_json(c.links),
            "residual_ratio": check.residual_ratio, "solver": {"iterations": c.iterations, "message": c.message}}


def _g(x: float) -> str:
    return f"{x:.6g}" if np.isfinite(x) else "inf"


def report_markdown(robot: str, base: BaseParameters, result: Result, overlay: Overlay, units: Sequence[str]) -> str:
    """``report.md``: the conditioning, the table of base parameters and the validation."""
    c = result.conditioning
    e = result.estimate
    ident = result.identification
    lines = [f"# Identification of {robot}", ""]
    band = f" (10 x the estimated bandwidth {c.bandwidth:.3g} Hz)" if c.bandwidth is not None else " (--cutoff)"
    lines += [f"- filter: Butterworth order {c.order}, zero phase, cutoff {c.cutoff:.4g} Hz{band}; "
              f"{c.edge} samples dropped at each end; 1 sample in {c.decimation} of {c.rate:.6g} Hz kept",
              f"- {ident.rows} stacked rows, {base.count} base parameters, cond(W) = {ident.condition:.4g} "
              "(columns scaled to unit norm)",
              f"- estimate shown: {'weighted' if result.chosen == 'weighted' else 'ordinary'} least squares "
              f"(residual sigma per joint: {', '.join(_g(v) for v in e.residual_sigma)})",
              f"- validation on {result.validation_source}, {result.validation.count} samples; a joint's RMS "
              f"is over the samples where it moves (|dq| at least {MOVING_FRACTION:.0%} of its largest speed: "
              f"{', '.join(str(int(v)) for v in result.in_motion.sum(axis=0))}); at rest its friction is static, "
              "which the model does not describe; the same rule selects the identification rows", ""]
    lines += ["| base parameter | grouping | nominal | identified | sigma % | OLS | OLS sigma % |",
              "|---|---|---|---|---|---|---|"]
    ols = ident.ordinary
    for k, (name, g) in enumerate(zip(base.base_names, base.grouping)):
        lines.append(f"| {name} | `{g}` | {_g(result.nominal[k])} | {_g(e.values[k])} | {_g(e.relative_sigma[k])} "
                     f"| {_g(ols.values[k])} | {_g(ols.relative_sigma[k])} |")
    lines += ["", "| joint | validation torque RMS (filtered) | RMS against the unfiltered torque | unit |",
              "|---|---|---|---|"]
    for j, (a, b) in enumerate(zip(result.rms, result.rms_unfiltered)):
        lines.append(f"| {j + 1} | {_g(a)} | {_g(b)} | {units[j]} |")
    lines += _physical_lines(result.physical)
    lines += ["", f"Parameter overlay `params.yaml`: fitted {', '.join(overlay.fitted) or 'nothing'}; "
              f"fit residual |(pi_base(p) - identified) / sigma| = {np.linalg.norm(overlay.residual):.4g}."]
    if overlay.undetermined:
        lines.append(f"Not determined by the base parameters (kept near nominal): {', '.join(overlay.undetermined)}.")
    if overlay.unrepresented:
        lines.append("Identified base parameters the robot file's parameters cannot represent (off by more "
                     f"than 3 sigma): {', '.join(overlay.unrepresented)}.")
    lines += ["", f"![measured and predicted torque]({FIGURE})", ""]
    return "\n".join(lines)


def _physical_lines(check: PhysicalCheck) -> list[str]:
    """The physical consistency of the standard parameters behind the base ones."""
    lines = ["", "## Physical consistency (pseudo-inertia J of each link, I-52)", "",
             "The standard parameters nearest the nominal ones that reproduce the identified base parameters "
             "(unconstrained), and the least-squares estimate over the log-Cholesky parametrisation "
             "(Rucker and Wensing 2022), which keeps every J positive definite:", "",
             "| link | unconstrained: min eig J | violations | consistent: min eig J | violations |",
             "|---|---|---|---|---|"]
    for free, fixed in zip(check.unconstrained_links, check.consistent.links):
        lines.append(f"| {free.link} | {_g(free.min_eigenvalue)} | {', '.join(free.violations) or 'none'} "
                     f"| {_g(fixed.min_eigenvalue)} | {', '.join(fixed.violations) or 'none'} |")
    bad = [r.link for r in check.unconstrained_links if r.violations]
    verdict = (f"links {', '.join(map(str, bad))} of the unconstrained estimate are not physical"
               if bad else "every link of the unconstrained estimate is physical")
    lines += ["", f"{verdict}; the consistent estimate's weighted torque residual is "
              f"{check.residual_ratio:.6f} times the unconstrained one's."]
    return lines


def validation_figure(result: Result, robot: str, units: Sequence[str]) -> bytes:
    """PNG: measured (filtered) and predicted torque per joint on the validation data."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = result.validation
    n = s.tau.shape[1]
    fig, axes = plt.subplots(n, 1, figsize=(7, 1.9 * n + 0.8), sharex=True, squeeze=False)
    fig.suptitle(f"{robot}: measured and predicted torque ({result.validation_source})"[:110], fontsize=9)
    for j, ax in enumerate(axes[:, 0]):
        ax.plot(s.t, s.tau[:, j], label="measured (filtered)")
        ax.plot(s.t, result.predicted[:, j], "--", label="predicted")
        still = ~result.in_motion[:, j]
        if still.any():
            ax.plot(s.t[still], s.tau[still, j], "k.", markersize=3, label="at rest (not in the RMS)")
        ax.set_ylabel(f"tau{j + 1} ({units[j]})")
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(loc="best", fontsize=8)
    axes[-1, 0].set_xlabel("t (s)")
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=90, metadata={"Software": None})
    plt.close(fig)
    return buffer.getvalue()


def dumps(record: dict[str, Any]) -> str:
    return json.dumps(record, indent=1, sort_keys=True, allow_nan=False) + "\n"
