"""Figures of a simulation run, in the thesis' style (Figures 4.6 to 4.43):
desired and actual joint angles, tracking errors, control signals and
currents, the end-effector path in 3D, and the manipulability along the
path (the measure the thesis' trajectory tool plots, Fig. 4.1)."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..machine import may_fork_helper  # noqa: E402
from .plan import RunInfo  # noqa: E402


#: Figure margins in inches (left, right, bottom, top: title and axis labels),
#: set once rather than measured from the drawn text by tight_layout, which
#: took more time than drawing the figures.
_MARGINS = (1.0, 0.2, 0.55, 0.5)


def _fixed_margins(fig, *, hspace: float = 0.0) -> None:
    """The axes of ``fig`` placed within :data:`_MARGINS`."""
    width, height = fig.get_size_inches()
    left, right, bottom, top = _MARGINS
    fig.subplots_adjust(left=left / width, right=1 - right / width, bottom=bottom / height,
                        top=1 - top / height, hspace=hspace)


def _joint_grid(n: int, title: str):
    fig, axes = plt.subplots(n, 1, figsize=(7, 1.9 * n + 0.8), sharex=True, squeeze=False)
    fig.suptitle(title, fontsize=10)
    _fixed_margins(fig, hspace=0.22)
    for ax in axes[:, 0]:  # short tick labels, the power of ten above the axis: the margin holds them
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
    return fig, axes[:, 0]


def _joints(info: RunInfo, log: dict[str, np.ndarray], label: str):
    fig, axes = _joint_grid(info.dof, f"{label}: desired and actual joint positions")
    for i, ax in enumerate(axes, start=1):
        ax.plot(log["t"], log[f"qd{i}"], "--", label="desired")
        ax.plot(log["t"], log[f"q{i}"], label="actual")
        ax.set_ylabel(f"q{i} (rad)")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("t (s)")
    return fig


def _errors(info: RunInfo, log: dict[str, np.ndarray], label: str):
    fig, axes = _joint_grid(info.dof, f"{label}: tracking errors qd - q")
    for i, ax in enumerate(axes, start=1):
        ax.plot(log["t"], log[f"qd{i}"] - log[f"q{i}"])
        ax.set_ylabel(f"e{i} (rad)")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("t (s)")
    return fig


def _control(info: RunInfo, log: dict[str, np.ndarray], label: str):
    fig, axes = _joint_grid(info.dof, f"{label}: control torque and motor current")
    for i, ax in enumerate(axes, start=1):
        ax.plot(log["t"], log[f"u{i}"], label="torque command (N m)")
        if np.any(log[f"i{i}"]):
            ax.plot(log["t"], log[f"i{i}"], label="current (A)")
        ax.set_ylabel(f"joint {i}")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("t (s)")
    return fig


def _path(info: RunInfo, log: dict[str, np.ndarray], label: str):
    fig = plt.figure(figsize=(6, 5))
    ax = fig.add_subplot(projection="3d")
    ax.plot(log["rdx"], log["rdy"], log["rdz"], "--", label="desired")
    ax.plot(log["rx"], log["ry"], log["rz"], label="actual")
    points = np.concatenate([np.stack([log["rdx"], log["rdy"], log["rdz"]]),
                             np.stack([log["rx"], log["ry"], log["rz"]])], axis=1)
    middle = (points.max(axis=1) + points.min(axis=1)) / 2
    half = max(float(np.max(points.max(axis=1) - points.min(axis=1))) / 2, 0.05)
    ax.set_xlim(middle[0] - half, middle[0] + half)
    ax.set_ylim(middle[1] - half, middle[1] + half)
    ax.set_zlim(middle[2] - half, middle[2] + half)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.legend(fontsize=8)
    ax.set_title(f"{label}: end-effector path", fontsize=10)
    fig.subplots_adjust(left=0.0, right=0.95, bottom=0.03, top=0.93)
    return fig


def _manipulability(info: RunInfo, log: dict[str, np.ndarray], label: str):
    fig, ax = plt.subplots(figsize=(7, 2.6))
    ax.plot(log["t"], log["w"])
    ax.set_xlabel("t (s)")
    ax.set_ylabel("w")
    ax.set_title(f"{label}: manipulability w = sqrt(det(J J^T)) along the path", fontsize=10)
    ax.grid(True, alpha=0.3)
    _fixed_margins(fig)
    return fig


#: A figure: its file name and the function that draws it from (run, log, label).
Figure = tuple[str, Callable[[RunInfo, dict[str, np.ndarray], str], Any]]


def _figures(log: dict[str, np.ndarray]) -> list[Figure]:
    """The figures of a log, in the order ``summary.json`` lists them."""
    figures: list[Figure] = [("joints.png", _joints), ("errors.png", _errors), ("control.png", _control),
                             ("path.png", _path), ("manipulability.png", _manipulability)]
    if "theta1" in log or "rls1" in log:
        figures.append(("estimates.png", _estimates))
    return figures


def _write(figures: list[Figure], info: RunInfo, log: dict[str, np.ndarray], label: str, out: Path) -> None:
    for name, draw in figures:
        fig = draw(info, log, label)
        fig.savefig(out / name, dpi=90)
        plt.close(fig)


def write_figures(info: RunInfo, log: dict[str, np.ndarray], out: Path, *, fork: bool | None = None) -> list[str]:
    """Write the PNG figures of the run ``info`` into ``out``; return their file
    names. With a second core (``fork`` None) a forked process draws every
    other figure meanwhile (Agg draws the same bytes in either process); if it
    fails, this process draws its figures too."""
    label = f"{info.name} ({info.figure})" if info.figure else info.name
    figures = _figures(log)
    mine, theirs = figures[0::2], figures[1::2]
    child = os.fork() if (may_fork_helper() if fork is None else fork) and theirs else -1
    if child == 0:  # pragma: no cover - the forked process, which leaves by os._exit
        status = 1
        try:
            _write(theirs, info, log, label, out)
            status = 0
        finally:
            os._exit(status)
    if child < 0:
        mine, theirs = figures, []
    _write(mine, info, log, label, out)
    if child > 0:
        _, status = os.waitpid(child, 0)
        if status != 0:
            _write(theirs, info, log, label, out)
    return [name for name, _ in figures]


def _estimates(info: RunInfo, log: dict[str, np.ndarray], label: str):
    """The payload estimates over time (the adaptive controller's, the RLS
    estimator's), with the plant's payload (its parameter events) as the reference."""
    fig, ax = plt.subplots(figsize=(7, 2.6))
    estimators = []
    for column, name in (("theta1", "adaptive controller"), ("rls1", "RLS estimator")):
        if column in log:
            ax.plot(log["t"], log[column], label=f"{name}'s estimate")
            estimators.append(name)
    truth = np.zeros_like(log["t"])
    for time, mass in info.payload_events:
        truth[log["t"] >= time] = mass
    ax.plot(log["t"], truth, "--", label="payload of the plant")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("payload (kg)")
    ax.set_title(f"{label}: payload mass estimated by the {' and the '.join(estimators)}", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    _fixed_margins(fig)
    return fig
