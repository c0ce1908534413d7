"""The origin (URDF) joint form of robot files: joints placed by an origin
(xyz, rpy) and an axis, inertials given in their own frame.

The oracle is Pinocchio's own URDF parser: each test arm is written twice by
this file's own lines, once as a URDF and once as a robot file, and the
model derived from the robot file must equal ``pinocchio.buildModelFromXML``
of the URDF: forward kinematics of the tool, the Jacobian, M, tau, g, and
forward dynamics, at seeded states."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from generator.describe import parse_description
from generator.derive.model import NumericModel, derive_model
from generator.errors import DescriptionError
from generator.verify.checks import run_checks

#: its module fixtures are built once: its tests stay on one pytest-xdist worker
pytestmark = pytest.mark.xdist_group("test_origin_form")

# (name, type, origin xyz, origin rpy, axis, mass, inertial xyz, inertial rpy, (ixx iyy izz ixy ixz iyz))
ARM = (
    ("j1", "revolute", (0.0, 0.0, 0.3), (0.0, 0.0, 0.4), (0, 0, 1), 2.0, (0.01, 0.02, 0.1), (0.1, 0.0, 0.0),
     (0.03, 0.04, 0.02, 0.001, 0.0, 0.002)),
    ("j2", "revolute", (0.05, 0.0, 0.1), (1.5707963267948966, 0.0, 0.0), (0, -1, 0), 1.5, (0.2, 0.0, 0.01),
     (0.0, 0.3, 0.2), (0.01, 0.05, 0.05, 0.0, 0.003, 0.0)),
    ("j3", "prismatic", (0.4, 0.0, 0.0), (0.0, -0.5, 0.0), (1, 0, 0), 0.8, (0.1, 0.0, 0.0), (0.0, 0.0, 0.0),
     (0.002, 0.01, 0.01, 0.0, 0.0, 0.0)),
    ("j4", "revolute", (0.1, 0.02, 0.0), (0.2, 0.1, -0.3), (0, 0.6, 0.8), 0.5, (0.0, 0.03, 0.05),
     (0.0, 0.0, 0.7), (0.004, 0.003, 0.002, 0.0002, 0.0, 0.0)),
)
TOOL = ((0.0, 0.0, 0.12), (0.0, 1.5707963267948966, 0.0))
GRAVITY = (0.0, 0.0, -9.81)
LIMITS = {"revolute": (-3.0, 3.0), "prismatic": (-0.2, 0.3)}


def _v(values) -> str:
    return " ".join(repr(float(v)) for v in values)


def urdf_text() -> str:
    links = ['<link name="base"/>']
    joints = []
    parent = "base"
    for name, kind, xyz, rpy, axis, mass, cxyz, crpy, inertia in ARM:
        child = f"link_{name}"
        ixx, iyy, izz, ixy, ixz, iyz = inertia
        links.append(f'<link name="{child}"><inertial><origin xyz="{_v(cxyz)}" rpy="{_v(crpy)}"/>'
                     f'<mass value="{mass!r}"/><inertia ixx="{ixx!r}" iyy="{iyy!r}" izz="{izz!r}" '
                     f'ixy="{ixy!r}" ixz="{ixz!r}" iyz="{iyz!r}"/></inertial></link>')
        lower, upper = LIMITS[kind]
        joints.append(f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
                      f'<origin xyz="{_v(xyz)}" rpy="{_v(rpy)}"/><axis xyz="{_v(axis)}"/>'
                      f'<limit lower="{lower}" upper="{upper}" effort="10" velocity="2"/></joint>')
        parent = child
    links.append('<link name="tool"/>')
    joints.append(f'<joint name="tool_joint" type="fixed"><parent link="{parent}"/><child link="tool"/>'
                  f'<origin xyz="{_v(TOOL[0])}" rpy="{_v(TOOL[1])}"/></joint>')
    return '<?xml version="1.0"?>\n<robot name="arm">' + "".join(links + joints) + "</robot>\n"


def robot_text() -> str:
    lines = ["name: originarm", "title: a test arm in the origin form", f"gravity: [{_v(GRAVITY).replace(' ', ', ')}]",
             f"tool: {{xyz: [{', '.join(map(repr, TOOL[0]))}], rpy: [{', '.join(map(repr, TOOL[1]))}]}}", "joints:"]
    for name, kind, xyz, rpy, axis, mass, cxyz, crpy, inertia in ARM:
        keys = ("xx", "yy", "zz", "xy", "xz", "yz")
        tensor = ", ".join(f"{k}: {v!r}" for k, v in zip(keys, inertia))
        lower, upper = LIMITS[kind]
        lines += [f"  - name: {name}", f"    type: {kind}",
                  f"    origin: {{xyz: {list(xyz)}, rpy: {list(rpy)}}}", f"    axis: {list(axis)}",
                  f"    limits: {{position: [{lower}, {upper}]}}",
                  f"    inertial: {{mass: {mass!r}, origin: {{xyz: {list(cxyz)}, rpy: {list(crpy)}}},"
                  f" inertia: {{{tensor}}}}}"]
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def models():
    desc = parse_description(robot_text(), source="originarm.yaml")
    model = derive_model(desc)
    pinocchio = pin.buildModelFromXML(urdf_text())
    return desc, model, pinocchio


def _states(rng, n, count):
    for _ in range(count):
        q = rng.uniform(-1.5, 1.5, n)
        q[2] = rng.uniform(-0.2, 0.3)
        yield q, rng.uniform(-2, 2, n), rng.uniform(-3, 3, n)


@pytest.mark.parametrize("method", ["newton-euler", "lagrange"])
def test_origin_form_equals_pinocchio_urdf_parser(models, method):
    desc, model, pinocchio = models
    data = pinocchio.createData()
    numeric = NumericModel(model, method=method)
    tool = pinocchio.getFrameId("tool")
    rng = np.random.default_rng(2026)
    for q, dq, ddq in _states(rng, desc.dof, 60):
        pin.forwardKinematics(pinocchio, data, q)
        pin.updateFramePlacements(pinocchio, data)
        assert np.allclose(numeric.evaluate("tool_pose", q=q), data.oMf[tool].homogeneous, atol=1e-12, rtol=0)
        jacobian = pin.computeFrameJacobian(pinocchio, data, q, tool, pin.LOCAL_WORLD_ALIGNED)
        assert np.allclose(numeric.evaluate("jacobian", q=q), jacobian, atol=1e-11, rtol=0)
        mass = pin.crba(pinocchio, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        assert np.allclose(numeric.evaluate("mass_matrix", q=q), mass, atol=1e-12, rtol=0)
        tau = pin.rnea(pinocchio, data, q, dq, ddq)
        assert np.allclose(numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq).ravel(), tau,
                           atol=1e-10, rtol=0)
        assert np.allclose(numeric.evaluate("gravity", q=q).ravel(),
                           pin.computeGeneralizedGravity(pinocchio, data, q), atol=1e-11, rtol=0)
        acc = pin.aba(pinocchio, data, q, dq, tau)
        assert np.allclose(numeric.evaluate("forward_dynamics", q=q, dq=dq, tau=tau).ravel(), acc,
                           atol=1e-8, rtol=1e-9)


def test_origin_form_passes_every_model_check(models):
    desc, model, _ = models
    report = run_checks(model, samples=20)
    assert report.passed, report


@pytest.mark.parametrize(("edit", "key", "fragment"), [
    (lambda t: t.replace("axis: [0, 0, 1]", "axis: [0, 0, 0]", 1), "joints[0].axis", "zero length"),
    (lambda t: t.replace("    axis: [0, 0, 1]\n", "", 1), "joints[0].axis", "missing required key"),
    (lambda t: t.replace("    origin: {xyz: [0.0, 0.0, 0.3]", "    dh: {a: 0}\n    origin: {xyz: [0.0, 0.0, 0.3]", 1),
     "dh_convention", "the joints give DH rows"),
    (lambda t: "dh_convention: modified\n" + t, "joints[0].origin", "unknown key"),
    (lambda t: t.replace("inertial: {mass: 2.0, origin:", "inertial: {mass: 2.0, com: [0, 0, 0], origin:", 1),
     "joints[0].inertial.com", "unknown key"),
    (lambda t: t.replace("axis: [0, 0, 1]", "axis: [0, 0, l]", 1), "joints[0].axis[2]", "unknown name"),
])
def test_bad_origin_form_names_the_key(edit, key, fragment):
    with pytest.raises(DescriptionError) as info:
        parse_description(edit(robot_text()), source="bad.yaml")
    assert info.value.key == key and fragment in str(info.value), str(info.value)
