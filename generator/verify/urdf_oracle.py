"""``check ROBOT.yaml --against-urdf FILE.urdf``: our model of a robot against
Pinocchio's model of the URDF it was imported from.

The oracle is Pinocchio's own URDF parser (``pinocchio.buildModelFromXML`` of
the file's text), reading the user's URDF with no help from our importer:
joints are matched by name to the description's joints, and the moving
joints the description does not have (a gripper's fingers beyond the tip,
which the import drops with the links below them) are cut from the XML
first, so that Pinocchio models the same chain and does not lump the
dropped links into the last body. Pinocchio's world is the URDF's root
link (the import's default base). What a URDF cannot say is taken from the
description: gravity, and the drives' reflected rotor inertia Gr^2 Ma,
which is Pinocchio's ``armature``. Friction is not compared (Pinocchio has
none): our side subtracts it.

At seeded states the tool pose, the geometric Jacobian, M, tau, g and the
forward dynamics of each formulation are compared with Pinocchio's; the
error of a quantity is its largest difference max |ours - Pinocchio| over
the states and entries, over max(1, max |Pinocchio|) over the same: so a
value near zero at one state (gravity torque of an arm held upright) is
measured against the quantity's size, not its own. Our ``jacobian`` is [J_v; J_w] of the tool origin in the
reference frame's axes, which is Pinocchio's ``LOCAL_WORLD_ALIGNED`` frame
Jacobian (rows v_x, v_y, v_z, w_x, w_y, w_z).

Pinocchio is optional in the product (a test dependency): without it the
verb is a one-line error naming the pin to install.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

from ..describe.reader import read_bytes
from ..describe.robot import RobotDescription
from ..errors import DescriptionError, GeneratorError

#: The Pinocchio the comparison is pinned to (pyproject's test dependency).
PINOCCHIO_REQUIREMENT = "pin==4.1.0"
#: URDF joint types that move (Pinocchio gives each a joint of the model).
MOVING_TYPES = ("revolute", "continuous", "prismatic", "floating", "planar")
#: The formulations compared, in report order.
METHODS = ("newton-euler", "lagrange")
#: The compared quantities, in report order: (row name, what Pinocchio computes).
QUANTITIES = (
    ("pose", "tip frame placement oMf"),
    ("jacobian", "computeFrameJacobian LOCAL_WORLD_ALIGNED"),
    ("M", "crba"),
    ("tau", "rnea"),
    ("g", "computeGeneralizedGravity"),
    ("ddq", "aba"),
)
DEFAULT_STATES = 200
MAX_STATES = 100_000
DEFAULT_TOLERANCE = 1e-10
MAX_URDF_BYTES = 50_000_000


def load_pinocchio() -> ModuleType:
    """The ``pinocchio`` module, or a one-line error naming the pin to install."""
    try:
        import pinocchio
    except ImportError:
        raise GeneratorError(f"check --against-urdf needs Pinocchio: pip install {PINOCCHIO_REQUIREMENT}") from None
    return pinocchio


# --------------------------------------------------------------------------
# the URDF, as XML


def read_urdf(path: str | Path) -> ET.Element:
    """The root ``<robot>`` element of the URDF file ``path``.

    Raises:
        DescriptionError: the file cannot be read, is too large, or is not
            well-formed XML with a ``<robot>`` root.
    """
    source = str(path)
    raw = read_bytes(path, MAX_URDF_BYTES)
    try:
        root = ET.fromstring(raw)
    except ET.ParseError as exc:
        raise DescriptionError(source, "", f"XML is not well formed ({exc})") from None
    if root.tag != "robot":
        raise DescriptionError(source, "", f"the root element is <{root.tag}>, not <robot>")
    return root


def _joint_links(joint: ET.Element, source: str) -> tuple[str, str]:
    parent, child = joint.find("parent"), joint.find("child")
    if parent is None or child is None or not parent.get("link") or not child.get("link"):
        raise DescriptionError(source, f"joint {joint.get('name')}", "needs <parent link=...> and <child link=...>")
    return str(parent.get("link")), str(child.get("link"))


@dataclass(frozen=True)
class UrdfTree:
    """The joints of a URDF by name, and by parent and child link."""

    joints: dict[str, ET.Element]
    parent_link: dict[str, str]            #: joint name -> parent link
    child_link: dict[str, str]             #: joint name -> child link
    joint_above: dict[str, str]            #: link -> the joint whose child it is
    joints_below: dict[str, list[str]]     #: link -> the joints whose parent it is, in file order

    def is_moving(self, joint: str) -> bool:
        return self.joints[joint].get("type") in MOVING_TYPES


def urdf_tree(root: ET.Element, source: str) -> UrdfTree:
    """The joint structure of ``root`` (its direct ``<joint>`` children only:
    a ``<transmission>`` names joints too)."""
    joints: dict[str, ET.Element] = {}
    parent_link: dict[str, str] = {}
    child_link: dict[str, str] = {}
    joint_above: dict[str, str] = {}
    joints_below: dict[str, list[str]] = {}
    for joint in root.findall("joint"):
        name = joint.get("name")
        if not name:
            raise DescriptionError(source, "joint", "a joint has no name")
        parent, child = _joint_links(joint, source)
        joints[name] = joint
        parent_link[name], child_link[name] = parent, child
        if child in joint_above:
            raise DescriptionError(source, f"joint {name}", f"link {child!r} is already the child of joint "
                                   f"{joint_above[child]!r}: not a tree")
        joint_above[child] = name
        joints_below.setdefault(parent, []).append(name)
    return UrdfTree(joints, parent_link, child_link, joint_above, joints_below)


def _moving_joint_above(tree: UrdfTree, link: str) -> str | None:
    """The nearest moving joint above ``link`` (None: only fixed joints up to the root)."""
    seen: set[str] = set()
    while link in tree.joint_above and link not in seen:
        seen.add(link)
        joint = tree.joint_above[link]
        if tree.is_moving(joint):
            return joint
        link = tree.parent_link[joint]
    return None


def match_joints(tree: UrdfTree, names: Sequence[str], source: str) -> None:
    """Check that the description's joints ``names`` are, in this order, the
    URDF's chain of moving joints from its root (other moving joints may
    branch off or hang below, and are cut).

    Raises:
        DescriptionError: naming the first joint that is missing from the
            URDF, fixed there, or in another place of its chain.
    """
    moving = sorted(j for j in tree.joints if tree.is_moving(j))
    for index, name in enumerate(names):
        if name not in tree.joints:
            raise DescriptionError(source, f"joint {name}", "not in the URDF (its moving joints: "
                                   f"{', '.join(moving) or 'none'})")
        if not tree.is_moving(name):
            raise DescriptionError(source, f"joint {name}", f"is a {tree.joints[name].get('type')} "
                                   "joint in the URDF, not a moving one")
        above = _moving_joint_above(tree, tree.parent_link[name])
        expected = names[index - 1] if index > 0 else None
        if above == expected:
            continue
        if above is None:
            raise DescriptionError(source, f"joint {name}", f"in another order: it is the URDF's first "
                                   f"moving joint, the description's joint {index + 1}")
        if above in names:
            raise DescriptionError(source, f"joint {name}", f"in another order: it follows joint "
                                   f"{above!r} in the URDF, {expected!r} in the description")
        raise DescriptionError(source, f"joint {name}", f"below the URDF's moving joint {above!r}, "
                               "which the description does not have")


def cut_urdf(root: ET.Element, tree: UrdfTree, keep: Sequence[str]) -> tuple[ET.Element, tuple[str, ...]]:
    """A copy of ``root`` without the moving joints outside ``keep``, the
    links below them and every joint and link below those.

    Returns:
        The cut ``<robot>`` element, and the names of the moving joints cut
        (sorted; the joints below them are gone too).
    """
    kept = set(keep)
    cut = sorted(j for j in tree.joints if tree.is_moving(j) and j not in kept)
    drop_joints: set[str] = set()
    drop_links: set[str] = set()
    stack = list(cut)
    while stack:
        joint = stack.pop()
        if joint in drop_joints:
            continue
        drop_joints.add(joint)
        link = tree.child_link[joint]
        drop_links.add(link)
        stack.extend(tree.joints_below.get(link, []))
    copy = ET.fromstring(ET.tostring(root))
    for element in list(copy):
        if (element.tag == "joint" and element.get("name") in drop_joints) or \
                (element.tag == "link" and element.get("name") in drop_links):
            copy.remove(element)
    return copy, cut


def fixed_below(tree: UrdfTree, link: str) -> list[str]:
    """``link`` and the links attached below it through fixed joints only."""
    found, stack = [], [link]
    while stack:
        current = stack.pop()
        if current in found:
            continue
        found.append(current)
        stack.extend(tree.child_link[j] for j in tree.joints_below.get(current, []) if not tree.is_moving(j))
    return found


def choose_tip(tree: UrdfTree, last_joint: str, tip: str | None, links: Sequence[str], source: str) -> str:
    """The tip link: ``tip`` (checked to be fixed below ``last_joint``'s
    child), or the unique leaf link fixed below that child.

    Raises:
        DescriptionError: ``tip`` is not a link, or not rigidly attached
            below the last joint; or, with no ``tip``, several leaves.
    """
    child = tree.child_link[last_joint]
    rigid = fixed_below(tree, child)
    if tip is not None:
        if tip not in links:
            raise DescriptionError(source, f"link {tip}", "--tip: no such link in the URDF")
        if tip not in rigid:
            raise DescriptionError(source, f"link {tip}", f"--tip: not fixed below {child!r}, the child of "
                                   f"the description's last joint {last_joint!r} "
                                   f"(links there: {', '.join(sorted(rigid))})")
        return tip
    leaves = sorted(link for link in rigid if not tree.joints_below.get(link))
    if len(leaves) != 1:
        raise DescriptionError(source, f"link {child}", f"{len(leaves)} leaf links below joint {last_joint!r} "
                               f"({', '.join(leaves)}): choose one with --tip")
    return leaves[0]


def near_right_angles(root: ET.Element, relative: float = 1e-6) -> tuple[int, float]:
    """How many ``origin`` rpy angles of ``root`` lie within ``relative`` of
    a non-zero multiple k pi/2 (|k| <= 4) without being the nearest double
    to it, and the largest such offset (rad). The import writes these as
    the exact multiple; Pinocchio keeps them as written."""
    count, largest = 0, 0.0
    for origin in root.iter("origin"):
        for word in (origin.get("rpy") or "").split():
            try:
                value = float(word)
            except ValueError:
                continue
            k = round(value / (math.pi / 2))
            exact = k * (math.pi / 2)
            if 0 < abs(k) <= 4 and value != exact and abs(value - exact) <= relative * abs(exact):
                count += 1
                largest = max(largest, abs(value - exact))
    return count, largest


# --------------------------------------------------------------------------
# the oracle


@dataclass(frozen=True)
class Oracle:
    """Pinocchio's model of the (cut) URDF, ready to compare with ``desc``."""

    model: Any                 #: pinocchio.Model
    tip: str                   #: the tip link
    tip_frame: int             #: its frame index in ``model``
    cut: tuple[str, ...]       #: moving joints of the URDF cut (not in the description)
    armature: tuple[float, ...]
    gravity: tuple[float, float, float]
    pinocchio_version: str
    near_right_angles: tuple[int, float]   #: URDF angles near a multiple of pi/2: count, largest offset


def _number(expr: Any, subs: dict[Any, Any]) -> float | None:
    """``expr`` with the parameters substituted, as a finite float (None if it is not one)."""
    import sympy as sp

    try:
        value = float(sp.sympify(expr).xreplace(subs))
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def description_armature(desc: RobotDescription, p: np.ndarray) -> tuple[float, ...]:
    """Gr^2 Ma of each joint (0 without a drive), at parameters ``p``.

    Raises:
        GeneratorError: a drive's rotor inertia or gear ratio is not a
            finite number here, so it cannot be Pinocchio's armature.
    """
    subs = dict(zip(desc.parameter_symbols, (float(v) for v in p)))
    values = []
    for joint in desc.joints:
        if joint.drive is None:
            values.append(0.0)
            continue
        armature = _number(joint.drive.gear_ratio**2 * joint.drive.rotor_inertia, subs)
        if armature is None or armature < 0:
            raise GeneratorError(f"{desc.source}: joint {joint.name}: drive Gr^2 Ma is not a finite number >= 0 "
                                 "at the default parameters; cannot map it to Pinocchio's armature")
        values.append(armature)
    return tuple(values)


def description_gravity(desc: RobotDescription, p: np.ndarray) -> tuple[float, float, float]:
    """The description's gravity vector at parameters ``p`` (a URDF has none)."""
    subs = dict(zip(desc.parameter_symbols, (float(v) for v in p)))
    values = [_number(v, subs) for v in desc.gravity]
    if any(v is None for v in values):
        raise GeneratorError(f"{desc.source}: gravity is not three finite numbers at the default parameters")
    x, y, z = (float(v) for v in values if v is not None)
    return x, y, z


def build_oracle(pin: ModuleType, desc: RobotDescription, urdf: str | Path, tip: str | None) -> Oracle:
    """Pinocchio's model of ``urdf``, cut to the description's joints, with
    the description's armature and gravity, and its tip frame.

    Raises:
        DescriptionError / GeneratorError: one line naming the joint or link
            when the URDF does not have the description's chain, the tip is
            ambiguous, or Pinocchio cannot read the file.
    """
    source = str(urdf)
    root = read_urdf(urdf)
    tree = urdf_tree(root, source)
    names = [j.name for j in desc.joints]
    match_joints(tree, names, source)
    links = [str(link.get("name")) for link in root.findall("link")]
    tip = choose_tip(tree, names[-1], tip, links, source)
    cut_root, cut = cut_urdf(root, tree, names)
    try:
        model = pin.buildModelFromXML(ET.tostring(cut_root, encoding="unicode"))
    except (RuntimeError, ValueError) as exc:
        first = (str(exc).strip().splitlines() or ["no message"])[0]
        raise DescriptionError(source, "", f"Pinocchio cannot read it: {first}") from None
    theirs = [str(model.names[i]) for i in range(1, model.njoints)]
    if theirs != names or model.nv != desc.dof:
        raise DescriptionError(source, "", f"Pinocchio's joints ({', '.join(theirs)}; nv = {model.nv}) are not "
                               f"the description's ({', '.join(names)})")
    p = desc.parameter_vector()
    armature = description_armature(desc, p)
    gravity = description_gravity(desc, p)
    model.armature = np.array(armature, dtype=float)
    model.gravity.linear = np.array(gravity, dtype=float)
    if not model.existFrame(tip, pin.FrameType.BODY):
        raise DescriptionError(source, f"link {tip}", "Pinocchio has no body frame of this link")
    frame = int(model.getFrameId(tip, pin.FrameType.BODY))
    return Oracle(model, tip, frame, cut, armature, gravity, str(pin.__version__), near_right_angles(cut_root))


def pinocchio_configuration(model: Any, q: np.ndarray) -> np.ndarray:
    """Pinocchio's configuration vector of joint positions ``q`` (a
    continuous joint's is (cos q, sin q))."""
    out = np.zeros(model.nq)
    for joint, value in zip(list(model.joints)[1:], q):
        if joint.nq == 2:
            out[joint.idx_q:joint.idx_q + 2] = (math.cos(value), math.sin(value))
        else:
            out[joint.idx_q] = value
    return out


# --------------------------------------------------------------------------
# the comparison


def seeded_states(desc: RobotDescription, count: int, seed: int) -> Iterator[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """``count`` states (q, dq, ddq): q uniform in the joint limits cut to
    [-pi, pi], dq in [-2, 2], ddq in [-3, 3], from ``default_rng(seed)``."""
    lower, upper = [], []
    for joint in desc.joints:
        lo, hi = max(joint.limits.lower, -math.pi), min(joint.limits.upper, math.pi)
        if lo > hi:  # limits entirely outside one turn (a long prismatic joint): use them
            lo, hi = joint.limits.lower, joint.limits.upper
        lower.append(lo)
        upper.append(hi)
    n = desc.dof
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield rng.uniform(lower, upper), rng.uniform(-2.0, 2.0, n), rng.uniform(-3.0, 3.0, n)


def largest_difference(ours: Any, reference: Any) -> tuple[float, float]:
    """(max |ours - reference|, max |reference|), shapes matched to the reference's."""
    ref = np.asarray(reference, dtype=float)
    mine = np.asarray(ours, dtype=float).reshape(ref.shape)
    return float(np.abs(mine - ref).max()), float(np.abs(ref).max())


def pinocchio_values(pin: ModuleType, oracle: Oracle, data: Any, q: np.ndarray, dq: np.ndarray,
                     ddq: np.ndarray) -> dict[str, np.ndarray]:
    """Pinocchio's side of every compared quantity at one state (``tau`` is
    also the torque the forward dynamics of both sides are given)."""
    model = oracle.model
    qp = pinocchio_configuration(model, q)
    pin.framesForwardKinematics(model, data, qp)
    pose = np.array(data.oMf[oracle.tip_frame].homogeneous)
    jacobian = np.array(pin.computeFrameJacobian(model, data, qp, oracle.tip_frame, pin.LOCAL_WORLD_ALIGNED))
    mass = np.array(pin.crba(model, data, qp))
    mass = np.triu(mass) + np.triu(mass, 1).T
    tau = np.array(pin.rnea(model, data, qp, dq, ddq))
    gravity = np.array(pin.computeGeneralizedGravity(model, data, qp))
    accel = np.array(pin.aba(model, data, qp, dq, tau))
    return {"pose": pose, "jacobian": jacobian, "M": mass, "tau": tau, "g": gravity, "ddq": accel}


def our_values(evaluate: Callable[..., np.ndarray], q: np.ndarray, dq: np.ndarray, ddq: np.ndarray,
               tau: np.ndarray) -> dict[str, np.ndarray]:
    """Our side at one state: friction taken out of tau and put into the
    torque of the forward dynamics (Pinocchio has none)."""
    friction = np.asarray(evaluate("friction", dq=dq), dtype=float).ravel()
    return {
        "pose": evaluate("tool_pose", q=q),
        "jacobian": evaluate("jacobian", q=q),
        "M": evaluate("mass_matrix", q=q),
        "tau": np.asarray(evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq), dtype=float).ravel() - friction,
        "g": evaluate("gravity", q=q),
        "ddq": evaluate("forward_dynamics", q=q, dq=dq, tau=tau + friction),
    }


@dataclass(frozen=True)
class Row:
    """The error of one quantity of one formulation over the states."""

    quantity: str
    method: str
    error: float        #: max |ours - Pinocchio| / max(1, max |Pinocchio|), both over all states
    state: int          #: index (from 0) of the state of the largest difference
    passed: bool


@dataclass(frozen=True)
class OracleReport:
    """The comparison of a description with Pinocchio's model of a URDF."""

    robot: str
    urdf: str
    tip: str
    states: int
    seed: int
    tolerance: float
    pinocchio_version: str
    cut: tuple[str, ...]
    armature: tuple[float, ...]
    gravity: tuple[float, float, float]
    rows: tuple[Row, ...]
    near_right_angles: tuple[int, float] = (0, 0.0)  #: URDF angles the import snaps: count, largest offset

    @property
    def passed(self) -> bool:
        return all(r.passed for r in self.rows)

    def failures(self) -> list[Row]:
        return [r for r in self.rows if not r.passed]

    def format(self) -> str:
        """The report as text: a header, one row per quantity and formulation, a verdict."""
        doing = dict(QUANTITIES)
        title = (f"{self.robot} against Pinocchio {self.pinocchio_version}'s model of {self.urdf} "
                 f"(tip {self.tip}, {self.states} states, seed {self.seed})")
        armature = list(self.armature) if any(self.armature) else "none"
        lines = [
            title,
            f"  cut from the URDF (moving joints not in the description): {', '.join(self.cut) or 'none'}",
            f"  from the description (a URDF has no field): gravity {list(self.gravity)}, armature Gr^2 Ma {armature}",
        ]
        count, offset = self.near_right_angles
        if count:
            lines.append(f"  {count} URDF origin angles are within 1e-6 (relative) of a multiple of pi/2, largest "
                         f"offset {offset:.2g} rad: the import writes the exact multiple, Pinocchio keeps them, "
                         "so errors of that order come from there")
        lines += [
            f"  {'quantity':<9} {'method':<13} {'worst error':>11}  {'at state':>8}  {'':<4}  Pinocchio",
        ]
        for r in self.rows:
            lines.append(f"  {r.quantity:<9} {r.method:<13} {r.error:>11.3e}  {r.state:>8}  "
                         f"{'ok' if r.passed else 'FAIL':<4}  {doing[r.quantity]}")
        measure = "error = max |ours - Pinocchio| / max(1, max |Pinocchio|) over all states"
        if self.passed:
            lines.append(f"PASS: every error < {self.tolerance:g} ({measure})")
        else:
            worst = ", ".join(f"{r.quantity} ({r.method}) {r.error:.3e} at state {r.state}" for r in self.failures())
            lines.append(f"FAIL: the model differs from Pinocchio's by more than {self.tolerance:g}: {worst} "
                         f"({measure})")
        return "\n".join(lines)

    def as_json(self) -> dict[str, Any]:
        return {
            "robot": self.robot, "urdf": self.urdf, "tip": self.tip, "states": self.states, "seed": self.seed,
            "tolerance": self.tolerance, "pinocchio": self.pinocchio_version, "passed": self.passed,
            "cut": list(self.cut), "near_right_angles": {"count": self.near_right_angles[0],
                                                         "largest_offset": self.near_right_angles[1]}, "armature": list(self.armature), "gravity": list(self.gravity),
            "rows": [{"quantity": r.quantity, "method": r.method, "error": r.error, "state": r.state,
                      "passed": r.passed} for r in self.rows],
        }


def compare(pin: ModuleType, oracle: Oracle, desc: RobotDescription,
            evaluators: dict[str, Callable[..., np.ndarray]], states: int, seed: int,
            tolerance: float, urdf: str) -> OracleReport:
    """Compare each formulation's ``evaluate(name, **inputs)`` (keyed by
    method) with Pinocchio at ``states`` seeded states.

    Raises:
        GeneratorError: a value of ours is not finite (the report could not
            be trusted).
    """
    data = oracle.model.createData()
    keys = [(name, method) for name, _ in QUANTITIES for method in evaluators]
    difference = {key: (0.0, 0) for key in keys}   # largest |ours - Pinocchio| and its state
    scale = {key: 0.0 for key in keys}             # largest |Pinocchio|
    for index, (q, dq, ddq) in enumerate(seeded_states(desc, states, seed)):
        theirs = pinocchio_values(pin, oracle, data, q, dq, ddq)
        for method, evaluate in evaluators.items():
            ours = our_values(evaluate, q, dq, ddq, theirs["tau"])
            for name, _ in QUANTITIES:
                diff, size = largest_difference(ours[name], theirs[name])
                if not math.isfinite(diff):
                    raise GeneratorError(f"{desc.name}: {name} ({method}) is not finite at state {index}")
                if diff > difference[(name, method)][0]:
                    difference[(name, method)] = (diff, index)
                scale[(name, method)] = max(scale[(name, method)], size)
    rows = []
    for name, method in keys:
        diff, index = difference[(name, method)]
        error = diff / max(1.0, scale[(name, method)])
        rows.append(Row(name, method, error, index, error < tolerance))
    return OracleReport(desc.name, urdf, oracle.tip, states, seed, tolerance, oracle.pinocchio_version,
                        oracle.cut, oracle.armature, oracle.gravity, tuple(rows),
                        oracle.near_right_angles)
