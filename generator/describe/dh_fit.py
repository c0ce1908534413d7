"""A serial chain at q = 0 -> a Denavit-Hartenberg table (``import --dh``).

The input is the origin-form chain of :func:`generator.describe.urdf.import_urdf`
at q = 0: every joint's frame in the reference frame (4x4) and its unit axis
in that frame, and the tip frame. Each joint axis is a line in space; DH
frame z axes lie along those lines, pointing the way the joint's axis points
(so the DH joint variable is the URDF's, ``theta: q + offset`` or
``d: q + offset``, and the limits carry over unchanged). The x axes follow
the common normals of consecutive axes:

* ``modified`` (Craig): frame i lies on axis i, x_i along the common normal
  from axis i to axis i+1; ``i-1 T_i = Tx(a) Rx(alpha) Tz(d) Rz(theta)``.
* ``standard`` (Denavit-Hartenberg, Spong, Paul): frame i lies on axis i+1,
  x_i along the common normal from axis i to axis i+1;
  ``i-1 T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha)``.

Choices where the geometry leaves freedom, so that the table is the one a
person writes:

* parallel axes: the common normal through the previous frame's origin
  (modified: through the point where x_{i-1} meets axis i), so d = 0;
* intersecting axes: a = 0, x along z_i x z_{i+1};
* collinear axes: a = 0, d = 0, x kept from the previous frame;
* the sign of x: the one within 90 degrees of the previous frame's x (so
  joint offsets are 0 where they can be), else the canonical one (from axis
  i to axis i+1, or z_i x z_{i+1}); this gives a negative ``a`` where the
  published tables have one (UR5: a2 = -0.425);
* frame 0 lies on axis 1 at the foot of the reference origin, with x_0 = x_1
  (theta offset 0); what is left of the reference frame is ``base:``;
* the last frame: modified, where x_{n-1} meets axis n (d_n = 0); standard,
  at the foot of the tip point on axis n with a_n = 0, alpha_n = 0
  (d_n the tool distance); both with x_n = x_{n-1}. What is left up to the
  tip frame is ``tool:``;
* a prismatic joint's axis is the line through its joint frame's origin.

Twists and offsets are then snapped by the caller's rule (exact multiples of
pi/2), lengths lose the rounding noise of the coordinates they were
computed from (:func:`denoise`; within :data:`ZERO` of 0 they are 0), and the frames are
recomposed from the written rows, so ``tool`` and the inertials are placed
on the frames the derivation will build.

All functions are pure and numeric (numpy); failures are
:class:`DHFitError` naming the joint, which the importer turns into a
:class:`~generator.errors.DescriptionError`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from itertools import pairwise
from typing import Literal

import numpy as np

DHConvention = Literal["modified", "standard"]

#: Two axes whose directions differ by a sine below this are parallel.
PARALLEL = 1e-12
#: ...and between PARALLEL and this they are neither: the common normal is
#: ill-defined (its feet move by length/angle), so no DH form is offered.
ILL_CONDITIONED = 1e-6
#: Lengths (m) within this of 0 are 0; two lines this close meet.
ZERO = 1e-12
#: A common normal whose feet lie farther than this many chain lengths away
#: from the previous frame's origin is refused (a nearly parallel pair).
FAR = 100.0


class DHFitError(ValueError):
    """No well-conditioned DH form at joint ``joint`` (its name)."""

    def __init__(self, joint: str, message: str) -> None:
        self.joint = joint
        self.message = message
        super().__init__(f"joint {joint}: {message}")


@dataclass(frozen=True)
class ChainJoint:
    """One moving joint of the chain at q = 0.

    Attributes:
        name: the joint's name (for messages).
        prismatic: True for a prismatic joint, False for a revolute one.
        frame: the joint frame (= child link frame) in the reference frame, (4, 4).
        axis: the unit joint axis in the joint frame, (3,).
    """

    name: str
    prismatic: bool
    frame: np.ndarray
    axis: np.ndarray


@dataclass(frozen=True)
class DHValues:
    """The constant parts of one DH row (m, rad). The joint variable adds to
    ``theta`` (revolute) or ``d`` (prismatic). In the modified convention
    ``a`` and ``alpha`` are a_{i-1}, alpha_{i-1}."""

    a: float
    alpha: float
    d: float
    theta: float


@dataclass(frozen=True)
class DHTable:
    """The fitted table.

    Attributes:
        convention: ``modified`` or ``standard``.
        rows: one per joint, snapped and cleaned.
        base: reference frame -> DH frame 0, (4, 4).
        tool: DH frame n -> tip frame, (4, 4).
        frames: DH frames 1..n in the reference frame at q = 0, composed from
            ``base`` and ``rows``, (4, 4) each.
        snapped: (joint index, "alpha" or "theta", fitted value, written
            value) of every angle the snap rule changed by more than
            rounding noise (1e-12).
        scale: the size of the coordinates (m, at least 1) whose rounding
            noise :func:`denoise` removes from lengths.
    """

    convention: DHConvention
    rows: tuple[DHValues, ...]
    base: np.ndarray
    tool: np.ndarray
    frames: tuple[np.ndarray, ...]
    snapped: tuple[tuple[int, str, float, float], ...]
    scale: float


# --------------------------------------------------------------------------
# rigid-body arithmetic


def cos_sin(angle: float) -> tuple[float, float]:
    """cos and sin, exact (0, +-1) at the doubles nearest to multiples of pi/2,
    so that snapped frames compose without rounding noise."""
    k = round(angle / (math.pi / 2))
    if angle == k * (math.pi / 2):
        return ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[k % 4]
    return math.cos(angle), math.sin(angle)


def _rot_x(angle: float) -> np.ndarray:
    c, s = cos_sin(angle)
    return np.array([[1.0, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])


def _rot_z(angle: float) -> np.ndarray:
    c, s = cos_sin(angle)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1]])


def _trans(x: float, y: float, z: float) -> np.ndarray:
    out = np.eye(4)
    out[:3, 3] = (x, y, z)
    return out


def dh_matrix(row: DHValues, convention: DHConvention, q: float = 0.0, prismatic: bool = False) -> np.ndarray:
    """``i-1 T_i`` of one row at joint value ``q``. Shape (4, 4)."""
    theta = row.theta if prismatic else row.theta + q
    d = row.d + q if prismatic else row.d
    if convention == "modified":
        return _trans(row.a, 0, 0) @ _rot_x(row.alpha) @ _trans(0, 0, d) @ _rot_z(theta)
    return _rot_z(theta) @ _trans(0, 0, d) @ _trans(row.a, 0, 0) @ _rot_x(row.alpha)


def inverse(frame: np.ndarray) -> np.ndarray:
    """Inverse of a rigid transform. Shape (4, 4)."""
    out = np.eye(4)
    out[:3, :3] = frame[:3, :3].T
    out[:3, 3] = -frame[:3, :3].T @ frame[:3, 3]
    return out


def move_inertial(com: np.ndarray, inertia: np.ndarray, frame: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """COM (3,) and inertia about the COM (3, 3), given in a link frame that
    sits at ``frame`` (4, 4) in the new frame: the same in the new frame."""
    rotation = frame[:3, :3]
    return rotation @ com + frame[:3, 3], rotation @ inertia @ rotation.T


# --------------------------------------------------------------------------
# lines


@dataclass(frozen=True)
class _Line:
    point: np.ndarray
    direction: np.ndarray
    name: str


@dataclass(frozen=True)
class _Normal:
    """The common normal of two lines: its feet on the first and the second
    line and its unit direction from the first to the second (canonical sign),
    or None when the lines are collinear."""

    foot: np.ndarray
    other: np.ndarray
    direction: np.ndarray | None


def _project(point: np.ndarray, line: _Line) -> np.ndarray:
    return line.point + line.direction * float(line.direction @ (point - line.point))


def _common_normal(first: _Line, second: _Line, through: np.ndarray, far: float) -> _Normal:
    cross = np.cross(first.direction, second.direction)
    sine = float(np.linalg.norm(cross))
    if sine <= PARALLEL:
        foot = _project(through, first)
        other = _project(foot, second)
        gap = other - foot
        length = float(np.linalg.norm(gap))
        return _Normal(foot, foot if length <= ZERO else other, None if length <= ZERO else gap / length)
    if sine < ILL_CONDITIONED:
        raise DHFitError(second.name, f"its axis is parallel to the axis of joint {first.name} within "
                         f"{math.degrees(math.asin(sine)):.3g} degrees but not exactly: the common "
                         "normal is ill-defined, so there is no well-conditioned DH form")
    w = first.point - second.point
    b = float(first.direction @ second.direction)
    d, e = float(first.direction @ w), float(second.direction @ w)
    foot = first.point + first.direction * ((b * e - d) / sine**2)
    other = second.point + second.direction * ((e - b * d) / sine**2)
    distance = float(np.linalg.norm(foot - through))
    if distance > far:
        raise DHFitError(second.name, f"the common normal of its axis and the axis of joint {first.name} "
                         f"lies {distance:.3g} m away (axes {math.degrees(math.asin(min(sine, 1.0))):.3g} "
                         "degrees from parallel): no well-conditioned DH form")
    gap = other - foot
    # the direction from the cross product (normal to both axes to rounding),
    # its sign from the gap
    if float(np.linalg.norm(gap)) <= ZERO:
        return _Normal(foot, foot, cross / sine)
    return _Normal(foot, other, cross / sine if float(cross @ gap) > 0 else -cross / sine)


def _oriented(direction: np.ndarray, previous: np.ndarray | None) -> np.ndarray:
    """``direction`` or its opposite: the one within 90 degrees of the
    previous x axis (a zero joint offset where possible), else as given."""
    if previous is not None and float(direction @ previous) < -1e-9:
        return -direction
    return direction


def _perpendicular(z: np.ndarray) -> np.ndarray:
    """A unit vector normal to unit ``z``: the reference x axis made normal
    (the y axis when z is within 26 degrees of x)."""
    hint = np.array([1.0, 0.0, 0.0]) if abs(float(z[0])) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = hint - z * float(z @ hint)
    return x / float(np.linalg.norm(x))


def _frame(x: np.ndarray, z: np.ndarray, origin: np.ndarray) -> np.ndarray:
    out = np.eye(4)
    out[:3, 0], out[:3, 1], out[:3, 2], out[:3, 3] = x, np.cross(z, x), z, origin
    return out


def _angle(first: np.ndarray, second: np.ndarray, about: np.ndarray) -> float:
    """The angle turning unit ``first`` into unit ``second`` about ``about``
    (all three mutually consistent: first, second normal to about)."""
    return math.atan2(float(np.cross(first, second) @ about), float(first @ second))


def _row_between(before: np.ndarray, after: np.ndarray, convention: DHConvention) -> DHValues:
    """The DH row from frame ``before`` to frame ``after`` (DH-placed frames)."""
    step = after[:3, 3] - before[:3, 3]
    x0, z0, x1, z1 = before[:3, 0], before[:3, 2], after[:3, 0], after[:3, 2]
    if convention == "modified":
        return DHValues(a=float(x0 @ step), alpha=_angle(z0, z1, x0), d=float(z1 @ step),
                        theta=_angle(x0, x1, z1))
    return DHValues(a=float(x1 @ step), alpha=_angle(z0, z1, x1), d=float(z0 @ step), theta=_angle(x0, x1, z0))


# --------------------------------------------------------------------------
# the fit


def _lines(joints: Sequence[ChainJoint]) -> list[_Line]:
    lines = []
    for joint in joints:
        direction = joint.frame[:3, :3] @ np.asarray(joint.axis, dtype=float)
        lines.append(_Line(joint.frame[:3, 3].copy(), direction / float(np.linalg.norm(direction)), joint.name))
    return lines


def _geometric_frames(lines: list[_Line], tip: np.ndarray, convention: DHConvention, far: float) -> list[np.ndarray]:
    """DH frames 0..n at q = 0 in the reference frame, from the axis lines."""
    n = len(lines)
    origin0 = _project(np.zeros(3), lines[0])
    xs: list[np.ndarray | None] = [None] * (n + 1)
    origins: list[np.ndarray] = [origin0] + [origin0] * n
    meet = origin0   # modified: where x_{i-1} meets axis i
    for i in range(1, n):
        first, second = lines[i - 1], lines[i]
        through = origins[i - 1] if convention == "standard" else meet
        normal = _common_normal(first, second, through, far)
        previous = xs[i - 1]
        if normal.direction is None:
            xs[i] = previous if previous is not None else _perpendicular(first.direction)
        else:
            xs[i] = _oriented(normal.direction, previous)
        if convention == "standard":
            origins[i] = normal.other
        else:
            origins[i], meet = normal.foot, normal.other
        if i == 1:
            xs[0] = xs[1]
    if n == 1:
        xs[0] = _perpendicular(lines[0].direction)
    xs[n] = xs[n - 1]
    origins[n] = _project(tip[:3, 3], lines[n - 1]) if convention == "standard" else meet
    if convention == "standard":
        zs = [line.direction for line in lines] + [lines[-1].direction]
    else:
        zs = [lines[0].direction] + [line.direction for line in lines]
    return [_frame(x, z, o) for x, z, o in zip(xs, zs, origins)]  # type: ignore[arg-type]


def denoise(value: float, scale: float) -> float:
    """A length without the rounding noise of coordinates of size ``scale``:
    0 within :data:`ZERO`, else the value with the fewest decimals within
    8 ulp(scale) of it (0.3839999999999999 -> 0.384 at scale 1)."""
    if abs(value) <= ZERO:
        return 0.0
    noise = 8 * math.ulp(scale)
    for decimals in range(18):
        rounded = round(value, decimals)
        if abs(rounded - value) <= noise:
            return rounded
    return value


def _clean_frame(frame: np.ndarray, scale: float) -> np.ndarray:
    """Rounding noise removed: rotation entries below 1e-15 set to +0 (so
    angles read from it are exact), translations :func:`denoise`d."""
    out = np.where(np.abs(frame) < 1e-15, 0.0, frame)
    out[:3, 3] = [denoise(float(v), scale) for v in out[:3, 3]]
    return out


def fit_dh(joints: Sequence[ChainJoint], tip: np.ndarray, convention: DHConvention,
           snap: Callable[[float], float]) -> DHTable:
    """The DH table of a chain at q = 0.

    Args:
        joints: the moving joints, base to tip (at least one).
        tip: the tip (tool) frame in the reference frame, (4, 4).
        convention: ``modified`` or ``standard``.
        snap: the import's snap rule for angles: returns the value as
            written (an exact multiple of pi/2 within its tolerance, or the
            value unchanged).

    Returns:
        The table, ``base``, ``tool`` and the composed DH frames.

    Raises:
        DHFitError: two consecutive axes are nearly but not exactly parallel
            (or their common normal lies far outside the robot).
    """
    lines = _lines(joints)
    points = [np.zeros(3)] + [line.point for line in lines] + [tip[:3, 3]]
    length = sum(float(np.linalg.norm(b - a)) for a, b in pairwise(points))
    frames = _geometric_frames(lines, tip, convention, FAR * max(length, 0.1))
    scale = max([1.0] + [float(np.abs(p).max()) for p in points])
    base = _clean_frame(frames[0], scale)
    rows, snapped = [], []
    composed = [base]
    for index, (before, after) in enumerate(pairwise(frames)):
        raw = _row_between(before, after, convention)
        angles = {}
        for field in ("alpha", "theta"):
            value = getattr(raw, field)
            written = snap(value)
            if written == -math.pi:
                written = math.pi
            if abs(written - value) > 1e-12:
                snapped.append((index, field, value, written))
            angles[field] = written
        row = DHValues(a=denoise(raw.a, scale), alpha=angles["alpha"], d=denoise(raw.d, scale),
                       theta=angles["theta"])
        rows.append(row)
        composed.append(composed[-1] @ dh_matrix(row, convention))
    tool = _clean_frame(inverse(composed[-1]) @ tip, scale)
    return DHTable(convention=convention, rows=tuple(rows), base=base, tool=tool,
                   frames=tuple(composed[1:]), snapped=tuple(snapped), scale=scale)
