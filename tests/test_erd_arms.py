"""Real arms from example-robot-data, imported and compared with Pinocchio.

For each arm (UR5, UR10, Franka Panda to ``panda_link8``, Unitree Z1), the
robot file written by ``python -m generator import`` is derived, checked,
generated into C, compiled and simulated, and its model equals Pinocchio's
``buildModelFromUrdf`` of the same URDF at 200 seeded states:

* the tool pose and the geometric Jacobian of the tip frame,
* M (CRBA), tau (RNEA), g, and forward dynamics (ABA),

in four forms: the two symbolic formulations (Newton-Euler and Lagrange,
evaluated numerically), the compiled C with runtime parameters, and the
compiled specialised C (parameters folded in). The UR10 (the UR5's structure
with other numbers) is compared in the two symbolic forms only.

The oracle side reads the URDF file only (Pinocchio's own parser); joints
the import drops (a gripper's fingers beyond the chosen tip) are cut from
the XML by this file's own lines before Pinocchio reads it, so both sides
model the same chain, and the truncated multiples of pi/2 the UR files
write (``1.57079632679``, ``3.14159265359``), which the import snaps by
design, are written at full precision (Pinocchio keeping the truncated value
moves the UR5's g by up to 1.3e-10 N m where it nearly cancels; the
truncated file itself is compared in tests/test_check_urdf.py). The UR5 is the shipped ``robots/ur5.yaml`` (its C is
the committed ``generated/ur5/``), and that file must still be what the
import writes today.
"""

from __future__ import annotations

import functools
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
    shipped: bool = False  #: robots/<name>.yaml, with its C in generated/
    #: generated into C, compiled and simulated too; the UR10 is the UR5's
    #: structure (one xacro macro) with other numbers: its symbolic model is
    #: compared with Pinocchio, and the UR5 covers the rest of the pipeline
    pipeline: bool = True


ARMS = {
    "ur5": Arm("ur5", "ur_description/urdf/ur5_robot.urdf", "tool0", shipped=True),
    "ur10": Arm("ur10", "ur_description/urdf/ur10_robot.urdf", "tool0", pipeline=False),
    "panda": Arm("panda", "panda_description/urdf/panda.urdf", "panda_link8"),
    "z1": Arm("z1", "z1_description/urdf/z1.urdf", "gripperStator"),
}
FORMS = ("newton-euler", "lagrange", "c", "specialised-c")


def _on_one_worker(*values):
    """A test case of one arm, kept on the pytest-xdist worker that builds it."""
    return pytest.param(*values, marks=pytest.mark.xdist_group(f"example-robot-data-{values[0]}"))


CASES = [_on_one_worker(arm, form) for arm in sorted(ARMS) for form in FORMS
         if ARMS[arm].pipeline or form in ("newton-euler", "lagrange")]
EACH_ARM = [_on_one_worker(arm) for arm in sorted(ARMS)]
PIPELINE_ARMS = [_on_one_worker(arm) for arm in sorted(ARMS) if ARMS[arm].pipeline]


def _pinocchio_urdf(urdf: Path, keep: set[str], folder: Path) -> Path:
    """The URDF without the moving joints outside ``keep`` and everything
    below them (what the import drops), for Pinocchio to read."""
    text = urdf.read_text()
    for truncated, exact in (("1.57079632679", math.pi / 2), ("3.14159265359", math.pi)):
        text = text.replace(truncated, repr(exact))
    root = ET.fromstring(text.encode())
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
    scratch: Path   #: this test run's own folder (compiled libraries)
    pinocchio: pin.Model

    @functools.cached_property
    def folder(self) -> Path:
        """The generated C (read only: generated/ur5 for the shipped arm), the
        committed folder or else built once into the model cache (the whole
        folder, as `regenerate` writes it)."""
        source = model_source(self.desc)
        assert source.folder.is_dir()
        if self.arm.shipped:
            assert source.folder == ROOT / "generated" / self.arm.name
        return source.folder


_BUILT: dict[str, Imported] = {}


@pytest.fixture
def imported(request, tmp_path_factory) -> Imported:
    """The arm ``request.param`` imported, loaded, derived and generated,
    once per process (pytest would set a module fixture up again whenever
    the parameters of consecutive tests differ)."""
    if request.param not in _BUILT:
        _BUILT[request.param] = _build(ARMS[request.param], tmp_path_factory)
    return _BUILT[request.param]


def _build(arm: Arm, tmp_path_factory) -> Imported:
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
    pinocchio = pin.buildModelFromUrdf(str(_pinocchio_urdf(urdf, {j.name for j in desc.joints}, folder)))
    return Imported(arm, robot, desc, derive_model(desc), folder, pinocchio)


def _states(n: int, seed: int):
    rng = np.random.default_rng(seed)
    for _ in range(STATES):
        yield rng.uniform(-math.pi, math.pi, n), rng.uniform(-2, 2, n), rng.uniform(-3, 3, n)


def _form(arm: Imported, form: str):
    """``evaluate(name, **inputs)`` of one of the four forms."""
    if form in ("newton-euler", "lagrange"):
        numeric = NumericModel(arm.model, method=form)
        return numeric.evaluate
    build = arm.scratch
    prefix = specialised_prefix(arm.desc.name) if form == "specialised-c" else None
    compiled = CompiledModel(arm.desc.name, build, arm.desc.dof, arm.desc.parameter_vector(),
                             prefix=prefix, folder=arm.folder)
    return compiled.evaluate


@pytest.mark.slow
@pytest.mark.parametrize(("imported", "form"), CASES, indirect=["imported"])
def test_imported_arm_equals_pinocchio(imported, form):
    evaluate = _form(imported, form)
    model = imported.pinocchio
    data = model.createData()
    n = imported.desc.dof
    assert model.nv == n and [model.names[i] for i in range(1, model.njoints)] == \
        [j.name for j in imported.desc.joints]
    tip = model.getFrameId(imported.arm.tip, pin.FrameType.BODY)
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
@pytest.mark.parametrize("imported", EACH_ARM, indirect=True)
def test_imported_arm_passes_check(imported):
    report = run_checks(imported.model, samples=20)
    assert report.passed, report


def _via_points(desc, count: int = 4) -> list[list[float]]:
    """Joint-space via points in the middle fifth of the limits (cut to one turn)."""
    points = []
    for k in range(count):
        row = []
        for i, joint in enumerate(desc.joints):
            lo, hi = max(joint.limits.lower, -math.pi), min(joint.limits.upper, math.pi)
            row.append(round(lo + (hi - lo) * (0.5 + 0.1 * math.sin(1.3 * k + 0.7 * i)), 4))
        points.append(row)
    return points


@pytest.mark.slow
@pytest.mark.parametrize("imported", PIPELINE_ARMS, indirect=True)
def test_imported_arm_runs_pid_and_computed_torque(imported, tmp_path):
    """The UR5 runs its shipped scenarios (scenarios/ur5/, 1 kHz controller).
    The others run both controllers at 10 kHz: the decentralised PID of IV.7
    (gains from max M_jj, coupling ignored) sampled at 1 kHz diverges on the
    Panda within 0.1 s; at 10 kHz it tracks."""
    name = imported.arm.name
    runs = {}
    for controller in ("pid", "ctc"):
        if imported.arm.shipped:
            runs[controller] = (ROOT / "scenarios" / name / f"{controller}_via_points.yaml",
                                f"{name}_{controller}_via_points")
            continue
        path = tmp_path / f"{name}_{controller}.yaml"
        path.write_text(
            f"name: {name}_{controller}\n"
            f"robot: {imported.robot}\n"
            "trajectory: {kind: via, times: [0.0, 1.0, 2.0, 3.0], "
            f"points: {_via_points(imported.desc)}, sample_time: 1.0e-4}}\n"
            f"controller: {{kind: {controller}, omega: 20, sample_time: 1.0e-4}}\n"
            "drive: {mode: torque}\nsolver: {method: ode1, step: 1.0e-4}\nduration: 3.5\n"
            "max_tracking_error: 1.0\n")  # the Z1's PID lags by 0.8 rad (below), beyond the 0.5 default
        runs[controller] = (path, f"{name}_{controller}")
    out = tmp_path / "runs"
    assert main(["sim", *(str(path) for path, _ in runs.values()), "--out", str(out), "--no-plots"]) == 0
    worst = {}
    for controller in runs:
        summary = json.loads((out / runs[controller][1] / "summary.json").read_text())
        assert summary["completed"], summary
        worst[controller] = max(j["max_abs_error"] for j in summary["joints"])
    # computed torque tracks to 1e-2 rad and better than the decentralised PID, which stays
    # bounded (on the Z1 its last joint, M66 = 5.7e-4 kg m^2, lags by 0.8 rad: coupling)
    assert 0 < worst["ctc"] < 1e-2 and worst["ctc"] < worst["pid"] < 1.0, worst
