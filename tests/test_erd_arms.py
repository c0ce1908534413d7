"""Real arms from example-robot-data, imported and compared with Pinocchio.

For each arm (UR5, UR10, Franka Panda to ``panda_link8``, Unitree Z1), the
robot file written by ``python -m generator import`` is derived, checked,
generated into C, compiled and simulated, and its model equals Pinocchio's
``buildModelFromUrdf`` of the same URDF at 200 seeded states:

* the tool pose and the geometric Jacobian of the tip frame,
* M (CRBA), tau (RNEA), g, and forward dynamics (ABA),

in four forms: the two symbolic formulations (Newton-Euler and Lagrange,
evaluated numerically), the compiled C with runtime parameters, and the
compiled specialised C (parameters folded in).

The oracle side reads the URDF file only (Pinocchio's own parser); joints
the import drops (a gripper's fingers beyond the chosen tip) are cut from
the XML by this file's own lines before Pinocchio reads it, so both sides
model the same chain. The UR5 is the shipped ``robots/ur5.yaml`` (its C is
the committed ``generated/ur5/``), and that file must still be what the
import writes today.
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from generator.cli import main
from generator.derive.model import NumericModel, derive_model
from generator.describe import load_description
from generator.emit.pipeline import specialised_prefix
from generator.native.models import model_source
from generator.verify.checks import run_checks

from .ckernels import CompiledModel
from .test_urdf_import import example_robot_data

ROOT = Path(__file__).resolve().parents[1]
ERD = "cmeel.prefix/share/example-robot-data/robots/"
STATES = 200
TOL = 1e-10


@dataclass(frozen=True)
class Arm:
    name: str
    urdf: str   #: path inside example-robot-data
    tip: str
    shipped: bool = False


ARMS = {
    "ur5": Arm("ur5", "ur_description/urdf/ur5_robot.urdf", "tool0", shipped=True),
    "ur10": Arm("ur10", "ur_description/urdf/ur10_robot.urdf", "tool0"),
    "panda": Arm("panda", "panda_description/urdf/panda.urdf", "panda_link8"),
    "z1": Arm("z1", "z1_description/urdf/z1.urdf", "gripperStator"),
}


def _pinocchio_urdf(urdf: Path, keep: set[str], folder: Path) -> Path:
    """The URDF without the moving joints outside ``keep`` and everything
    below them (what the import drops), for Pinocchio to read."""
    root = ET.fromstring(urdf.read_bytes())
    children: dict[str, list[ET.Element]] = {}
    for joint in root.findall("joint"):
        children.setdefault(joint.find("parent").get("link"), []).append(joint)
    cut: list[ET.Element] = [j for j in root.findall("joint")
                             if j.get("type") != "fixed" and j.get("name") not in keep]
    links: set[str] = set()
    while cut:
        joint = cut.pop()
        if joint in list(root):
            root.remove(joint)
        link = joint.find("child").get("link")
        links.add(link)
        cut.extend(children.get(link, []))
    for link in root.findall("link"):
        if link.get("name") in links:
            root.remove(link)
    out = folder / urdf.name
    out.write_bytes(ET.tostring(root))
    return out


@dataclass
class Imported:
    arm: Arm
    robot: Path
    desc: object
    model: object
    folder: Path
    pinocchio: pin.Model


@pytest.fixture(scope="module", params=sorted(ARMS))
def imported(request, tmp_path_factory) -> Imported:
    arm = ARMS[request.param]
    folder = tmp_path_factory.mktemp(arm.name)
    urdf = example_robot_data(ERD + arm.urdf)
    written = folder / f"{arm.name}.yaml"
    assert main(["import", str(urdf), "--tip", arm.tip, "--name", arm.name, "--out", str(written)]) == 0
    robot = written
    if arm.shipped:
        shipped = ROOT / "robots" / f"{arm.name}.yaml"
        # the shipped file is today's import (but for the command line in its first comment)
        assert shipped.read_text().splitlines()[1:] == written.read_text().splitlines()[1:], \
            f"robots/{arm.name}.yaml is not what the import writes now: re-import it"
        robot = shipped
    desc = load_description(robot)
    source = model_source(desc)  # the committed generated/ur5, else built once into the model cache
    assert source.folder.is_dir()
    if arm.shipped:
        assert source.folder == ROOT / "generated" / arm.name
    pinocchio = pin.buildModelFromUrdf(str(_pinocchio_urdf(urdf, {j.name for j in desc.joints}, folder)))
    return Imported(arm, robot, desc, derive_model(desc), source.folder, pinocchio)


def _states(n: int, seed: int):
    rng = np.random.default_rng(seed)
    for _ in range(STATES):
        yield rng.uniform(-math.pi, math.pi, n), rng.uniform(-2, 2, n), rng.uniform(-3, 3, n)


def _form(arm: Imported, form: str):
    """``evaluate(name, **inputs)`` of one of the four forms."""
    if form in ("newton-euler", "lagrange"):
        numeric = NumericModel(arm.model, method=form)
        return numeric.evaluate
    build = arm.folder.parent / f"lib-{arm.arm.name}"
    build.mkdir(exist_ok=True)
    prefix = specialised_prefix(arm.desc.name) if form == "specialised-c" else None
    compiled = CompiledModel(arm.desc.name, build, arm.desc.dof, arm.desc.parameter_vector(),
                             prefix=prefix, folder=arm.folder)
    return compiled.evaluate


@pytest.mark.slow
@pytest.mark.parametrize("form", ["newton-euler", "lagrange", "c", "specialised-c"])
def test_imported_arm_equals_pinocchio(imported, form):
    evaluate = _form(imported, form)
    model = imported.pinocchio
    data = model.createData()
    n = imported.desc.dof
    assert model.nv == n and [model.names[i] for i in range(1, model.njoints)] == \
        [j.name for j in imported.desc.joints]
    tip = model.getFrameId(imported.arm.tip)
    worst: dict[str, float] = {}

    def record(key: str, ours, theirs) -> None:
        theirs = np.asarray(theirs, dtype=float)
        error = float(np.abs(np.asarray(ours, dtype=float).reshape(theirs.shape) - theirs).max())
        worst[key] = max(worst.get(key, 0.0), error / max(1.0, float(np.abs(theirs).max())))

    for q, dq, ddq in _states(n, seed=2027):
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        record("pose", evaluate("tool_pose", q=q), data.oMf[tip].homogeneous)
        record("jacobian", evaluate("jacobian", q=q),
               pin.computeFrameJacobian(model, data, q, tip, pin.LOCAL_WORLD_ALIGNED))
        mass = pin.crba(model, data, q)
        record("M", evaluate("mass_matrix", q=q), np.triu(mass) + np.triu(mass, 1).T)
        friction = np.asarray(evaluate("friction", dq=dq), dtype=float).ravel()  # Pinocchio has none
        tau = pin.rnea(model, data, q, dq, ddq)
        record("tau", np.asarray(evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq)).ravel() - friction, tau)
        record("g", evaluate("gravity", q=q), pin.computeGeneralizedGravity(model, data, q))
        record("aba", evaluate("forward_dynamics", q=q, dq=dq, tau=tau + friction), pin.aba(model, data, q, dq, tau))
    assert set(worst) == {"pose", "jacobian", "M", "tau", "g", "aba"}
    assert max(worst.values()) < TOL, worst


@pytest.mark.slow
def test_imported_arm_passes_check(imported):
    report = run_checks(imported.model, samples=20)
    assert report.passed, report


def _via_points(desc, count: int = 4) -> list[list[float]]:
    """Joint-space via points inside the limits (cut to one turn)."""
    points = []
    for k in range(count):
        row = []
        for i, joint in enumerate(desc.joints):
            lo, hi = max(joint.limits.lower, -math.pi), min(joint.limits.upper, math.pi)
            row.append(round(lo + (hi - lo) * (0.5 + 0.25 * math.sin(1.3 * k + 0.7 * i)), 4))
        points.append(row)
    return points


@pytest.mark.slow
def test_imported_arm_runs_pid_and_computed_torque(imported, tmp_path):
    points = _via_points(imported.desc)
    scenarios = []
    for controller in ("pid", "ctc"):
        path = tmp_path / f"{imported.arm.name}_{controller}.yaml"
        path.write_text(
            f"name: {imported.arm.name}_{controller}\n"
            f"robot: {imported.robot}\n"
            "trajectory: {kind: via, times: [0.0, 0.5, 1.0, 1.5], "
            f"points: {points}, sample_time: 1.0e-3}}\n"
            f"controller: {{kind: {controller}, omega: 40, sample_time: 1.0e-3}}\n"
            "drive: {mode: torque}\nsolver: {method: ode1, step: 1.0e-4}\nduration: 2.0\n")
        scenarios.append(str(path))
    out = tmp_path / "runs"
    assert main(["sim", *scenarios, "--out", str(out), "--no-plots"]) == 0
    for controller, bound in (("pid", 0.05), ("ctc", 0.01)):
        summary = json.loads((out / f"{imported.arm.name}_{controller}" / "summary.json").read_text())
        assert summary["completed"], summary
        worst = max(j["max_abs_error"] for j in summary["joints"])
        assert 0 < worst < bound, (controller, worst)
