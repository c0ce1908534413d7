"""``sim --animate``: the arm moving, as the thesis' Fig. 4.2 draws it.

The arm is a 3-D stick figure through the origins of its frames, base to
tool: ``R T_0`` (the base), ``R T_1 .. R T_n`` and the tool point of
``R T_E``. Those points are the model's own frames
(:attr:`generator.derive.kinematics.KinematicModel.frames` and
``tool_pose``), compiled once by the derivation's numeric evaluator and
evaluated at the logged joint positions with the plant's parameters (the
arm the harness simulated; the log's actual tool path ``r`` uses them too).
A C kernel is not needed for a figure: the frames exist symbolically
already, and a registry quantity would add a kernel, its MEX and its docs to
every robot's generated C for one picture.

The desired (``rd``) and actual (``r``) tool paths are drawn under the arm.
At most :data:`MAX_FRAMES` frames, subsampled evenly from the log (the
first and the last row always among them), played at the simulated rate
when that is at most :data:`MAX_FPS` frames per second, slower otherwise:
with the figure's :data:`FIGURE_INCHES` at :data:`DPI` the GIF stays
around 1 MB.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import sympy as sp  # noqa: E402
from matplotlib.animation import PillowWriter  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from ..derive.model import derive_model  # noqa: E402
from ..derive.numeric import lambdify_matrix  # noqa: E402

if TYPE_CHECKING:
    from ..describe.robot import RobotDescription
    from .scenario import Scenario

#: Most frames of one animation.
MAX_FRAMES = 150
#: Highest frame rate (frames per second); GIF delays are whole centiseconds.
MAX_FPS = 25
#: Figure size (inches) and resolution (dots per inch) of each frame.
FIGURE_INCHES = (5.0, 4.2)
DPI = 80
#: The file ``sim --animate`` writes into the result folder.
ANIMATION_FILE = "arm.gif"


@dataclass(frozen=True)
class ArmFrames:
    """The stick figure at the animated log rows.

    Attributes:
        rows: indices of the animated log rows (increasing, the last row last).
        t: their times (s).
        points: shape (frames, n + 2, 3), m: per frame the origins of
            ``R T_0 .. R T_n`` and the tool point, in the reference frame.
    """

    rows: np.ndarray
    t: np.ndarray
    points: np.ndarray


@dataclass(frozen=True)
class AnimationWritten:
    """What :func:`write_animation` wrote.

    Attributes:
        name: the file's name in the result folder.
        frames: frames in the GIF.
        fps: its frame rate (frames per second).
        bytes: its size.
        seconds: wall time of drawing and writing it.
        drawn_tip: the tool point the arm's line held in the last frame
            written (m), read back from the figure.
    """

    name: str
    frames: int
    fps: int
    bytes: int
    seconds: float
    drawn_tip: np.ndarray


def frame_rows(count: int, max_frames: int = MAX_FRAMES) -> np.ndarray:
    """Up to ``max_frames`` evenly spaced indices of ``count`` log rows,
    first and last included, without repeats."""
    if count < 1:
        raise ValueError("the log has no rows")
    return np.unique(np.rint(np.linspace(0, count - 1, min(count, max_frames))).astype(int))


def arm_points_function(desc: "RobotDescription") -> Callable[[np.ndarray, np.ndarray], np.ndarray]:
    """The stick figure's function of robot ``desc``, compiled once:
    ``(p, q)`` -> :func:`arm_points` (for a caller that evaluates it often,
    the ``rt`` dashboard at its plot rate)."""
    kin = derive_model(desc, dynamics=False).kin
    columns = [frame[:3, 3] for frame in kin.frames] + [kin.tool_pose[:3, 3]]
    function = lambdify_matrix((kin.q, desc.parameter_symbols), sp.Matrix.hstack(*columns))

    def points(p: np.ndarray, q: np.ndarray) -> np.ndarray:
        q = np.atleast_2d(np.asarray(q, dtype=float))
        p = np.tile(np.asarray(p, dtype=float).reshape(1, -1), (q.shape[0], 1))
        return np.transpose(function.batch(q, p), (0, 2, 1))

    return points


def arm_points(desc: "RobotDescription", p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """The stick figure of robot ``desc`` with parameters ``p`` (declaration
    order) at the joint positions ``q`` (rad or m), shape (states, n): an
    array (states, n + 2, 3) in m, the origins of the model's frames
    ``R T_0 .. R T_n`` and the tool point of ``R T_E``."""
    return arm_points_function(desc)(p, q)


def arm_frames(scenario: "Scenario", log: dict[str, np.ndarray], max_frames: int = MAX_FRAMES) -> ArmFrames:
    """The stick figure at up to ``max_frames`` rows of a harness log, with
    the plant's parameters (the arm the harness simulated)."""
    rows = frame_rows(log["t"].size, max_frames)
    q = np.stack([log[f"q{i + 1}"][rows] for i in range(scenario.robot.dof)], axis=1)
    points = arm_points(scenario.robot, np.asarray(scenario.plant_parameters), q)
    return ArmFrames(rows=rows, t=log["t"][rows], points=points)


def frame_rate(t: np.ndarray, max_fps: int = MAX_FPS) -> int:
    """Frames per second that play frames at times ``t`` (s) in simulated
    time, at most ``max_fps`` and at least 1."""
    span = float(t[-1] - t[0]) if t.size > 1 else 0.0
    if span <= 0.0:
        return max_fps
    return int(min(max_fps, max(1, round((t.size - 1) / span))))


def _cube(ax, points: np.ndarray) -> None:
    """Equal scales on the three axes around every point drawn (m)."""
    low, high = points.min(axis=0), points.max(axis=0)
    middle = (low + high) / 2
    half = max(float(np.max(high - low)) / 2, 0.05) * 1.05
    ax.set_xlim(middle[0] - half, middle[0] + half)
    ax.set_ylim(middle[1] - half, middle[1] + half)
    ax.set_zlim(middle[2] - half, middle[2] + half)
    ax.set_box_aspect((1, 1, 1))


def write_animation(scenario: "Scenario", log: dict[str, np.ndarray], out: Path,
                    max_frames: int = MAX_FRAMES) -> AnimationWritten:
    """Draw the arm at up to ``max_frames`` log rows with the desired and
    actual tool paths, and write ``out / arm.gif`` (PillowWriter)."""
    start = time.perf_counter()
    frames = arm_frames(scenario, log, max_frames)
    fps = frame_rate(frames.t)
    desired = np.stack([log["rdx"], log["rdy"], log["rdz"]], axis=1)
    actual = np.stack([log["rx"], log["ry"], log["rz"]], axis=1)
    label = f"{scenario.name} ({scenario.figure})" if scenario.figure else scenario.name

    fig = plt.figure(figsize=FIGURE_INCHES)
    ax = fig.add_subplot(projection="3d")
    ax.plot(desired[:, 0], desired[:, 1], desired[:, 2], "--", color="tab:blue", lw=1, label="desired tool path")
    ax.plot(actual[:, 0], actual[:, 1], actual[:, 2], color="tab:orange", lw=1, label="actual tool path")
    first = frames.points[0]
    (arm,) = ax.plot(first[:, 0], first[:, 1], first[:, 2], "-o", color="k", lw=2.5, ms=4, label="arm")
    (tip,) = ax.plot(first[-1:, 0], first[-1:, 1], first[-1:, 2], "o", color="tab:red", ms=5)
    _cube(ax, np.concatenate([frames.points.reshape(-1, 3), desired, actual]))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):  # tick labels are most of a frame's drawing time
        axis.set_major_locator(MaxNLocator(4))
        axis.set_tick_params(labelsize=7)
    ax.legend(loc="upper left", fontsize=7)
    title = ax.set_title("", fontsize=9)

    path = out / ANIMATION_FILE
    writer = PillowWriter(fps=fps)
    with writer.saving(fig, str(path), DPI):  # one draw per frame (FuncAnimation draws each twice)
        for k, t in enumerate(frames.t):
            points = frames.points[k]
            arm.set_data_3d(points[:, 0], points[:, 1], points[:, 2])
            tip.set_data_3d(points[-1:, 0], points[-1:, 1], points[-1:, 2])
            title.set_text(f"{label}: t = {t:.3f} s")
            writer.grab_frame()
    drawn = np.array([np.asarray(axis, dtype=float)[-1] for axis in arm.get_data_3d()])
    plt.close(fig)
    return AnimationWritten(name=ANIMATION_FILE, frames=len(frames.rows), fps=fps, bytes=path.stat().st_size,
                            seconds=time.perf_counter() - start, drawn_tip=drawn)
