"""``import --dh modified|standard``: URDF -> robot file of the DH form.

The oracles are Pinocchio's model of the same URDF (``buildModelFromUrdf``)
and the published UR5 DH table. The DH rows of the written file are turned
into frames here by the textbook formulas written out (not the generator's
``dh_transform``), and the file is also loaded and derived by the generator
and compared with Pinocchio's M, tau, g and tool pose
(:func:`tests.test_urdf_import.dynamics_against_pinocchio`).
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml

from generator.cli import main
from generator.describe.urdf import import_urdf
from generator.errors import DescriptionError
from tests.test_urdf_import import (
    ERD_UR5,
    _joint,
    _link,
    arm_urdf,
    dynamics_against_pinocchio,
    example_robot_data,
    pinocchio_q,
    written_transform,
)

ROOT = Path(__file__).resolve().parents[1]
ERD_PANDA = "cmeel.prefix/share/example-robot-data/robots/panda_description/urdf/panda.urdf"
CONVENTIONS = ("modified", "standard")


# --------------------------------------------------------------------------
# the written DH rows as frames (test-side formulas)


def _rx(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _rz(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _tr(x: float, y: float, z: float) -> np.ndarray:
    out = np.eye(4)
    out[:3, 3] = (x, y, z)
    return out


def entry(text, params: dict, q: float = 0.0) -> float:
    """A written DH entry as a number (parameters, pi and q resolved)."""
    if isinstance(text, (int, float)):
        return float(text)
    names = {name: float(p["value"]) for name, p in params.items()}
    return float(eval(str(text), {"__builtins__": {}}, {"pi": math.pi, "q": q, **names}))


def dh_frames(data: dict, q: np.ndarray) -> tuple[list[np.ndarray], np.ndarray]:
    """Link frames 1..n and the tool pose of a written DH file at ``q``."""
    params = data.get("parameters", {})
    pose = written_transform(data["base"], params) if "base" in data else np.eye(4)
    frames = []
    for row, angle in zip(data["joints"], q):
        a, alpha, d, theta = (entry(row["dh"][k], params, angle) for k in ("a", "alpha", "d", "theta"))
        if data["dh_convention"] == "modified":
            step = _tr(a, 0, 0) @ _rx(alpha) @ _tr(0, 0, d) @ _rz(theta)
        else:
            step = _rz(theta) @ _tr(0, 0, d) @ _tr(a, 0, 0) @ _rx(alpha)
        pose = pose @ step
        frames.append(pose)
    return frames, pose @ (written_transform(data["tool"], params) if "tool" in data else np.eye(4))


def structure_against_pinocchio(data: dict, urdf: Path, tip: str, states: int = 20) -> dict[str, float]:
    """Largest differences between the written DH file and Pinocchio's model
    of ``urdf``: tip pose, and every body's mass, COM and inertia about the
    COM in the reference frame, at seeded states."""
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(urdf))
    pdata = model.createData()
    params = data.get("parameters", {})
    assert model.nv == len(data["joints"])
    frame = model.getFrameId(tip)
    worst = {"pose": 0.0, "mass": 0.0, "com": 0.0, "inertia": 0.0}
    rng = np.random.default_rng(21)
    for _ in range(states):
        q = rng.uniform(-math.pi, math.pi, model.nv)
        pin.framesForwardKinematics(model, pdata, pinocchio_q(model, q))
        frames, tool = dh_frames(data, q)
        worst["pose"] = max(worst["pose"], float(np.abs(pdata.oMf[frame].homogeneous - tool).max()))
        for index, (row, ours) in enumerate(zip(data["joints"], frames), start=1):
            inertial = row["inertial"]
            body, placement = model.inertias[index], pdata.oMi[index]
            i = {k: entry(v, params) for k, v in inertial["inertia"].items()}
            local = np.array([[i["xx"], i["xy"], i["xz"]], [i["xy"], i["yy"], i["yz"]],
                              [i["xz"], i["yz"], i["zz"]]])
            com = ours[:3, :3] @ np.array([entry(v, params) for v in inertial["com"]]) + ours[:3, 3]
            worst["mass"] = max(worst["mass"], abs(entry(inertial["mass"], params) - body.mass))
            worst["com"] = max(worst["com"], float(np.abs(com - placement.act(body.lever)).max()))
            theirs = placement.rotation @ body.inertia @ placement.rotation.T
            worst["inertia"] = max(worst["inertia"], float(np.abs(ours[:3, :3] @ local @ ours[:3, :3].T
                                                                  - theirs).max()))
    return worst


# --------------------------------------------------------------------------
# URDFs


def panda_arm(folder: Path) -> Path:
    """example-robot-data's Panda without its fingers (mimic joints, which
    the import refuses; Pinocchio reads the same file)."""
    root = ET.fromstring(example_robot_data(ERD_PANDA).read_bytes())
    fingers = set()
    for joint in root.findall("joint"):
        if joint.get("type") == "prismatic":
            fingers.add(joint.find("child").get("link"))
            root.remove(joint)
    for link in root.findall("link"):
        if link.get("name") in fingers:
            root.remove(link)
    path = folder / "panda_arm.urdf"
    path.write_bytes(ET.tostring(root))
    return path


_I = dict(m=1.0, xyz=(0.02, -0.01, 0.05), rpy=(0.2, -0.1, 0.3), I=(0.01, 0.012, 0.008, 0.001, -0.0005, 0.0002))
_LIMIT = '<limit lower="-2" upper="2" effort="10" velocity="2"/>'


def zoo_urdf() -> str:
    """Every case of the fit in one chain: parallel axes (j1, j2), collinear
    (j2, j3), a skew prismatic (j4), antiparallel (j4, j5), intersecting
    (j5, j6), and a tool frame."""
    parts = [_link("base", None)] + [_link(f"l{i}", dict(_I, m=1.0 + 0.1 * i)) for i in range(1, 7)]
    parts += [_link("tip", None)]
    joints = [
        ("j1", "revolute", dict(xyz=(0.0, 0.0, 0.2), rpy=(0.0, 0.0, 0.0)), "0 0 1"),
        ("j2", "revolute", dict(xyz=(0.3, 0.1, 0.05), rpy=(0.0, 0.0, 0.7)), "0 0 1"),
        ("j3", "revolute", dict(xyz=(0.0, 0.0, 0.1), rpy=(0.0, 0.0, -0.4)), "0 0 1"),
        ("j4", "prismatic", dict(xyz=(0.1, 0.05, 0.0), rpy=(0.4, 0.0, 0.0)), "0 0 1"),
        ("j5", "revolute", dict(xyz=(0.05, 0.0, 0.1), rpy=(0.0, 0.0, 0.5)), "0 0 -1"),
        ("j6", "revolute", dict(xyz=(0.0, 0.0, 0.08), rpy=(0.0, 0.6, 0.0)), "1 0 0"),
    ]
    for index, (name, kind, origin, axis) in enumerate(joints):
        parent = "base" if index == 0 else f"l{index}"
        parts.append(_joint(name, kind, parent, f"l{index + 1}", origin, f'<axis xyz="{axis}"/>{_LIMIT}'))
    parts.append(_joint("tip_joint", "fixed", "l6", "tip", dict(xyz=(0.01, 0.02, 0.03), rpy=(0.1, 0.2, 0.3))))
    return '<?xml version="1.0"?>\n<robot name="zoo">\n' + "\n".join(parts) + "\n</robot>\n"


def two_axes_urdf(axis: str, origin: tuple[float, float, float] = (0.1, 0.0, 0.2)) -> str:
    parts = [_link("base", None), _link("l1", _I), _link("l2", _I),
             _joint("j1", "revolute", "base", "l1", dict(xyz=(0, 0, 0.1), rpy=(0, 0, 0)),
                    f'<axis xyz="0 0 1"/>{_LIMIT}'),
             _joint("j2", "revolute", "l1", "l2", dict(xyz=origin, rpy=(0, 0, 0)),
                    f'<axis xyz="{axis}"/>{_LIMIT}')]
    return '<?xml version="1.0"?>\n<robot name="two">\n' + "\n".join(parts) + "\n</robot>\n"


# --------------------------------------------------------------------------
# the published UR5 table


def test_ur5_standard_is_the_published_table():
    # Universal Robots' DH table of the UR5 (standard convention):
    # d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465,
    # d6 = 0.0823, alpha = pi/2, 0, 0, pi/2, -pi/2, 0, no joint offsets;
    # the URDF's world frame is UR's base frame turned by pi about z
    data = import_urdf(example_robot_data(ERD_UR5), tip="tool0", dh="standard").data
    params = data["parameters"]
    rows = [j["dh"] for j in data["joints"]]
    assert data["dh_convention"] == "standard"
    assert [r["alpha"] for r in rows] == ["pi/2", 0, 0, "pi/2", "-pi/2", 0]
    assert [r["theta"] for r in rows] == ["q"] * 6
    assert [r["a"] for r in rows] == [0, "a2", "a3", 0, 0, 0]
    assert [r["d"] for r in rows] == ["d1", 0, 0, "d4", "d5", "d6"]
    published = {"d1": 0.089159, "a2": -0.425, "a3": -0.39225, "d4": 0.10915, "d5": 0.09465, "d6": 0.0823}
    assert {k: params[k]["value"] for k in published} == published
    assert data["base"] == {"xyz": [0, 0, 0], "rpy": [0, 0, "pi"]}
    assert "tool" not in data   # frame 6 is tool0


def test_ur5_modified_table():
    data = import_urdf(example_robot_data(ERD_UR5), tip="tool0", dh="modified").data
    params = data["parameters"]
    rows = [j["dh"] for j in data["joints"]]
    assert [r["alpha"] for r in rows] == [0, "pi/2", 0, 0, "pi/2", "-pi/2"]
    assert [r["a"] for r in rows] == [0, 0, "a2", "a3", 0, 0]
    assert [r["d"] for r in rows] == ["d1", 0, 0, "d4", "d5", 0]
    assert params["a2"]["value"] == -0.425 and params["a3"]["value"] == -0.39225
    assert data["tool"] == {"xyz": [0, 0, "tool_z"], "rpy": [0, 0, 0]} and params["tool_z"]["value"] == 0.0823


# --------------------------------------------------------------------------
# geometry and inertials against Pinocchio (no derivation)


@pytest.mark.parametrize("convention", CONVENTIONS)
def test_zoo_matches_pinocchio_structure(tmp_path, convention):
    urdf = tmp_path / "zoo.urdf"
    urdf.write_text(zoo_urdf())
    data = import_urdf(urdf, dh=convention).data
    rows = [j["dh"] for j in data["joints"]]
    # parallel j1, j2: d through the previous origin is 0; collinear j2, j3:
    # a = 0 and d = 0; antiparallel j4, j5: twist pi
    twist = 1 if convention == "standard" else 2     # the row holding alpha between j1 and j2
    assert rows[twist - 1]["alpha"] == 0
    assert rows[2 - (convention == "standard")]["a"] == 0
    assert "pi" in [r["alpha"] for r in rows]
    assert rows[3]["d"].startswith("q")       # the prismatic joint's variable
    worst = structure_against_pinocchio(data, urdf, "tip")
    assert max(worst.values()) < 1e-12, worst


@pytest.mark.parametrize("convention", CONVENTIONS)
def test_robots_match_pinocchio_structure(tmp_path, convention):
    (tmp_path / "exact.urdf").write_text(arm_urdf(exact=True))
    (tmp_path / "arm.urdf").write_text(arm_urdf())
    cases = [(tmp_path / "arm.urdf", tmp_path / "exact.urdf", "tool", 1e-13),
             (example_robot_data(ERD_UR5), example_robot_data(ERD_UR5), "tool0", 1e-10),
             (panda_arm(tmp_path), tmp_path / "panda_arm.urdf", "panda_link8", 1e-13)]
    for source, oracle, tip, tol in cases:
        data = import_urdf(source, tip=tip, dh=convention).data
        worst = structure_against_pinocchio(data, oracle, tip)
        assert max(worst.values()) < tol, (source.name, worst)


def test_snapped_twist_is_listed(tmp_path):
    # j2's axis is 1e-8 rad from normal to j1's: alpha is written pi/2, and said so
    urdf = tmp_path / "two.urdf"
    urdf.write_text(two_axes_urdf("0 1 1e-8"))
    imported = import_urdf(urdf, dh="standard")
    assert imported.data["joints"][0]["dh"]["alpha"] == "-pi/2"
    snaps = [n for n in imported.notes if n.startswith("snapped DH")]
    assert len(snaps) == 1 and snaps[0].startswith("snapped DH alpha of joint j1 -1.57079631679")
    assert snaps[0].endswith("to -pi/2")


# --------------------------------------------------------------------------
# no well-conditioned DH form: one line naming the joint, exit 2

ILL = {
    "nearly_parallel": ("0 1e-8 1", (0.1, 0.0, 0.2), "parallel to the axis of joint j1 within"),
    "far_common_normal": ("1e-4 0 1", (0.1, 0.0, 0.2), "lies 1e+03 m away"),
}


@pytest.mark.parametrize("case", list(ILL))
def test_ill_conditioned_axes_fail_with_one_line(tmp_path, case):
    axis, origin, fragment = ILL[case]
    urdf = tmp_path / "two.urdf"
    urdf.write_text(two_axes_urdf(axis, origin))
    out = tmp_path / "two.yaml"
    for convention in CONVENTIONS:
        result = subprocess.run([sys.executable, "-m", "generator", "import", str(urdf), "--dh", convention,
                                 "--out", str(out)], check=False, cwd=ROOT, capture_output=True, text=True, timeout=120,
                                env=dict(os.environ, PYTHONPATH=str(ROOT)))
        assert result.returncode == 2, (result.stdout, result.stderr)
        lines = result.stderr.splitlines()
        assert len(lines) == 1, result.stderr
        assert lines[0].startswith(f"error: {urdf}: joint j2: --dh {convention}: "), lines[0]
        assert fragment in lines[0], lines[0]
        assert not out.exists()


def test_well_conditioned_pair_imports(tmp_path):
    # j2 tilted 1e-3 rad about the line between the axes: their common
    # normal is that line (a = 0.1 m); tilted the other way, it lies 100 m off
    urdf = tmp_path / "two.urdf"
    urdf.write_text(two_axes_urdf("0 1e-3 1", (0.1, 0.0, 0.2)))
    imported = import_urdf(urdf, dh="modified")
    assert imported.data["parameters"]["a1"]["value"] == 0.1
    urdf.write_text(two_axes_urdf("1e-3 0 1", (0.1, 0.0, 0.2)))
    with pytest.raises(DescriptionError, match="joint j2: --dh modified: the common normal .* lies 99.7 m away"):
        import_urdf(urdf, dh="modified")


# --------------------------------------------------------------------------
# the written file


def test_written_file_is_deterministic_and_loads(tmp_path):
    (tmp_path / "arm.urdf").write_text(arm_urdf())
    runs = []
    for seed in ("0", "1"):
        result = subprocess.run([sys.executable, "-m", "generator", "import", "arm.urdf", "--tip", "tool",
                                 "--dh", "standard", "--out", "arm.yaml"], check=False, cwd=tmp_path,
                                capture_output=True,
                                text=True, timeout=120, env=dict(os.environ, PYTHONPATH=str(ROOT),
                                                                 PYTHONHASHSEED=seed))
        assert result.returncode == 0, result.stderr
        runs.append((result.stdout, (tmp_path / "arm.yaml").read_bytes()))
        (tmp_path / "arm.yaml").unlink()
    assert runs[0] == runs[1]
    text = runs[0][1].decode()
    assert text.splitlines()[:2] == [
        "# written by: python -m generator import arm.urdf --tip tool --dh standard --out arm.yaml",
        "# DH joint form (standard); edit freely, or re-run the command"]
    (tmp_path / "arm.yaml").write_bytes(runs[0][1])
    from generator.describe import load_description

    desc = load_description(tmp_path / "arm.yaml")
    assert desc.convention == "standard" and desc.dof == 3
    data = yaml.safe_load(text)
    assert data["joints"][2]["dh"]["d"] == "q + d3" and data["joints"][2]["type"] == "prismatic"


def test_without_dh_the_origin_form_is_unchanged(tmp_path):
    (tmp_path / "arm.urdf").write_text(arm_urdf())
    data = import_urdf(tmp_path / "arm.urdf", tip="tool").data
    assert "dh_convention" not in data and all("origin" in j and "dh" not in j for j in data["joints"])


# --------------------------------------------------------------------------
# loaded and derived, against Pinocchio: M, tau, g, tool pose


@pytest.mark.slow
@pytest.mark.parametrize("convention", CONVENTIONS)
def test_arm_dh_dynamics_match_pinocchio(tmp_path, convention):
    (tmp_path / "arm.urdf").write_text(arm_urdf())
    (tmp_path / "exact.urdf").write_text(arm_urdf(exact=True))
    out = tmp_path / "arm.yaml"
    assert main(["import", str(tmp_path / "arm.urdf"), "--tip", "tool", "--dh", convention, "--out", str(out)]) == 0
    dynamics_against_pinocchio(out, tmp_path / "exact.urdf", "tool")


@pytest.mark.slow
@pytest.mark.parametrize("convention", CONVENTIONS)
def test_ur5_dh_dynamics_match_pinocchio(tmp_path, convention):
    urdf = example_robot_data(ERD_UR5)
    out = tmp_path / "ur5.yaml"
    assert main(["import", str(urdf), "--tip", "tool0", "--dh", convention, "--out", str(out)]) == 0
    dynamics_against_pinocchio(out, urdf, "tool0")


@pytest.mark.slow
@pytest.mark.parametrize("convention", CONVENTIONS)
def test_panda_dh_dynamics_match_pinocchio(tmp_path, convention):
    urdf = panda_arm(tmp_path)
    out = tmp_path / "panda.yaml"
    assert main(["import", str(urdf), "--tip", "panda_link8", "--dh", convention, "--out", str(out)]) == 0
    dynamics_against_pinocchio(out, urdf, "panda_link8", states=20)
