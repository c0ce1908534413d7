"""The ``import`` verb: URDF -> robot file of the origin joint form.

The URDFs are written here. Expected values are computed here from the URDF
numbers by hand-written formulas (scipy's extrinsic xyz Euler angles for
URDF's rpy, the parallel-axis theorem written out), not by the importer's
own helpers.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.spatial.transform import Rotation

from generator.cli import main
from generator.describe.urdf import import_urdf, snap_angle

ROOT = Path(__file__).resolve().parents[1]
#: its module fixtures are built once: its tests stay on one pytest-xdist worker
pytestmark = pytest.mark.xdist_group("test_urdf_import")

# --------------------------------------------------------------------------
# the test arm: world -fixed-> base_link -continuous j1-> link1 (+ camera, fixed)
# -revolute j2-> link2 -fixed-> link2b -prismatic j3-> link3 -fixed-> tool

LINK1 = dict(m=2.0, xyz=(0.0, 0.01, 0.15), rpy=(0.0, 0.0, 0.0), I=(0.02, 0.02, 0.005, 0.0, 0.0, 0.0))
CAMERA = dict(m=0.1, xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0), I=(1e-4, 1e-4, 1e-4, 0.0, 0.0, 0.0))
CAMERA_JOINT = dict(xyz=(0.05, 0.0, 0.2), rpy=(0.0, 0.4, 0.0))
LINK2 = dict(m=1.5, xyz=(0.1, 0.0, 0.0), rpy=(0.0, 0.0, 0.2), I=(0.001, 0.01, 0.01, 0.0001, 0.0, 0.0))
LINK2B = dict(m=0.5, xyz=(0.05, 0.0, 0.0), rpy=(0.3, 0.0, 0.0), I=(0.001, 0.002, 0.002, 0.0, 0.0, 0.0))
FIXED2 = dict(xyz=(0.2, 0.0, 0.0), rpy=(0.0, 0.0, 0.5))
LINK3 = dict(m=0.8, xyz=(0.0, 0.0, 0.1), rpy=(0.0, 0.0, 0.0), I=(0.003, 0.003, 0.0005, 0.0, 0.0, 0.0))
TOOL = dict(m=0.2, xyz=(0.0, 0.0, 0.01), rpy=(0.0, 0.0, 0.0), I=(1e-4, 1e-4, 5e-5, 0.0, 0.0, 0.0))
TOOL_JOINT = dict(xyz=(0.0, 0.0, 0.05), rpy=(3.14159, 0.0, 0.0))
BASE_JOINT = dict(xyz=(0.1, 0.0, 0.2), rpy=(0.0, 0.0, 1.57079632679))
J2 = dict(xyz=(0.0, 0.05, 0.3), rpy=(1.5707963, 0.3, 0.0))
J3 = dict(xyz=(0.1, 0.0, 0.0), rpy=(0.0, -1.5707963267948966, 0.0))
# the same with the truncated multiples of pi/2 at full precision (as snapped)
BASE_EXACT = dict(BASE_JOINT, rpy=(0.0, 0.0, math.pi / 2))
J2_EXACT = dict(J2, rpy=(math.pi / 2, 0.3, 0.0))
TOOL_EXACT = dict(TOOL_JOINT, rpy=(math.pi, 0.0, 0.0))


def _v(values) -> str:
    return " ".join(repr(float(v)) for v in values)


def _link(name: str, spec: dict | None) -> str:
    if spec is None:
        return f'<link name="{name}"/>'
    ixx, iyy, izz, ixy, ixz, iyz = spec["I"]
    return (f'<link name="{name}"><inertial><origin xyz="{_v(spec["xyz"])}" rpy="{_v(spec["rpy"])}"/>'
            f'<mass value="{spec["m"]!r}"/><inertia ixx="{ixx!r}" iyy="{iyy!r}" izz="{izz!r}" '
            f'ixy="{ixy!r}" ixz="{ixz!r}" iyz="{iyz!r}"/></inertial></link>')


def _joint(name: str, kind: str, parent: str, child: str, origin: dict, extra: str = "") -> str:
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{_v(origin["xyz"])}" rpy="{_v(origin["rpy"])}"/>{extra}</joint>')


def arm_urdf(camera: bool = True, exact: bool = False) -> str:
    """The test arm; ``exact``: the truncated multiples of pi/2 at full precision
    (the model the importer writes after snapping)."""
    base, j2, tool = (BASE_EXACT, J2_EXACT, TOOL_EXACT) if exact else (BASE_JOINT, J2, TOOL_JOINT)
    parts = [
        _link("world", None), _link("base_link", None), _link("link1", LINK1), _link("link2", LINK2),
        _link("link2b", LINK2B), _link("link3", LINK3), _link("tool", TOOL),
        _joint("world_to_base", "fixed", "world", "base_link", base),
        _joint("j1", "continuous", "base_link", "link1", dict(xyz=(0, 0, 0.3), rpy=(0, 0, 0)),
               '<axis xyz="0 0 1"/><limit effort="10" velocity="2"/><dynamics damping="0.1" friction="0.2"/>'),
        _joint("j2", "revolute", "link1", "link2", j2,
               '<axis xyz="0 1 0"/><limit lower="-2" upper="2.5" effort="20" velocity="3"/>'),
        _joint("j2_fixed", "fixed", "link2", "link2b", FIXED2),
        _joint("j3", "prismatic", "link2b", "link3", J3,
               '<axis xyz="0 0 -1"/><limit lower="0" upper="0.3" effort="50" velocity="0.5"/>'),
        _joint("tool_joint", "fixed", "link3", "tool", tool),
    ]
    if camera:
        parts += [_link("camera", CAMERA), _joint("camera_joint", "fixed", "link1", "camera", CAMERA_JOINT)]
    return '<?xml version="1.0"?>\n<robot name="Test-Arm">\n' + "\n".join(parts) + "\n</robot>\n"


# --------------------------------------------------------------------------
# hand computations


def transform(spec: dict) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = Rotation.from_euler("xyz", spec["rpy"]).as_matrix()  # extrinsic x, y, z = URDF rpy
    t[:3, 3] = spec["xyz"]
    return t


def tensor(spec: dict) -> np.ndarray:
    ixx, iyy, izz, ixy, ixz, iyz = spec["I"]
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def lumped(parts: list[tuple[dict, np.ndarray]]) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass, COM and inertia about the COM (link axes) of links ``spec`` at
    ``frame`` in the link frame: the parallel-axis theorem term by term."""
    mass = sum(spec["m"] for spec, _ in parts)
    coms = [(frame @ transform(spec))[:3, 3] for spec, frame in parts]
    com = sum(spec["m"] * c for (spec, _), c in zip(parts, coms)) / mass
    inertia = np.zeros((3, 3))
    for (spec, frame), c in zip(parts, coms):
        rotation = (frame @ transform(spec))[:3, :3]
        d = c - com
        inertia += rotation @ tensor(spec) @ rotation.T + spec["m"] * (d @ d * np.eye(3) - np.outer(d, d))
    return mass, com, inertia


def value(entry, params: dict) -> float:
    """A written entry as a number: parameter names and pi expressions resolved."""
    if isinstance(entry, (int, float)):
        return float(entry)
    if entry in params:
        return float(params[entry]["value"])
    return float(eval(entry, {"__builtins__": {}}, {"pi": math.pi}))  # noqa: S307 - our own output


def written_transform(origin: dict, params: dict) -> np.ndarray:
    return transform({"xyz": [value(v, params) for v in origin["xyz"]],
                      "rpy": [value(v, params) for v in origin["rpy"]]})


def written_inertial(inertial: dict, params: dict) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass, COM and inertia about the COM in link axes, from a written entry."""
    frame = written_transform(inertial["origin"], params)
    i = {k: value(v, params) for k, v in inertial["inertia"].items()}
    local = np.array([[i["xx"], i["xy"], i["xz"]], [i["xy"], i["yy"], i["yz"]], [i["xz"], i["yz"], i["zz"]]])
    rotation = frame[:3, :3]
    return value(inertial["mass"], params), frame[:3, 3], rotation @ local @ rotation.T


@pytest.fixture(scope="module")
def arm(tmp_path_factory):
    folder = tmp_path_factory.mktemp("urdf")
    urdf = folder / "arm.urdf"
    urdf.write_text(arm_urdf())
    out = folder / "arm.yaml"
    assert main([ "import", str(urdf), "--tip", "tool", "--out", str(out)]) == 0
    return urdf, out, yaml.safe_load(out.read_text())


# --------------------------------------------------------------------------
# the written file


def test_header_references_and_name(arm):
    urdf, out, data = arm
    import hashlib

    text = out.read_text()
    assert text.splitlines()[0] == f"# written by: python -m generator import {urdf} --tip tool --out {out}"
    assert data["name"] == "test_arm"
    assert data["title"] == "Test-Arm (imported from arm.urdf)"
    assert data["references"] == [f"imported from arm.urdf, sha256 {hashlib.sha256(urdf.read_bytes()).hexdigest()}"]
    assert [j["name"] for j in data["joints"]] == ["j1", "j2", "j3"]
    assert [j["type"] for j in data["joints"]] == ["revolute", "revolute", "prismatic"]


def test_base_and_tool_from_fixed_frames_with_snapped_angles(arm):
    _, _, data = arm
    params = data["parameters"]
    assert data["base"]["rpy"] == [0, 0, "pi/2"]
    assert [value(v, params) for v in data["base"]["xyz"]] == [0.1, 0.0, 0.2]
    assert data["base"]["xyz"][1] == 0
    assert data["tool"]["rpy"] == ["pi", 0, 0]
    assert data["tool"]["xyz"] == [0, 0, "tool_z"] and params["tool_z"]["value"] == 0.05


def test_joint_origins_axes_and_composed_fixed_frame(arm):
    _, _, data = arm
    params = data["parameters"]
    j1, j2, j3 = data["joints"]
    assert j1["origin"] == {"xyz": [0, 0, "j1_z"], "rpy": [0, 0, 0]}
    assert params["j1_z"] == {"value": 0.3, "unit": "m", "doc": "joint j1 origin z"}
    assert j2["origin"]["rpy"] == ["pi/2", 0.3, 0]   # 1.5707963 snapped, 0.3 kept
    assert j2["origin"]["xyz"] == [0, "j2_y", "j2_z"]
    # j3: the fixed frame link2 -> link2b composed with j3's own origin
    expected = transform(FIXED2) @ transform(J3)
    np.testing.assert_allclose(written_transform(j3["origin"], params), expected, rtol=0, atol=1e-15)
    assert [j["axis"] for j in data["joints"]] == [[0, 0, 1], [0, 1, 0], [0, 0, -1]]


def test_limits_continuous_and_friction(arm):
    _, _, data = arm
    j1, j2, j3 = data["joints"]
    assert j1["limits"] == {"velocity": 2, "effort": 10}   # continuous: no position limits
    assert j2["limits"] == {"position": [-2, 2.5], "velocity": 3, "effort": 20}
    assert j3["limits"] == {"position": [0, 0.3], "velocity": 0.5, "effort": 50}
    assert j1["friction"] == {"viscous": 0.1, "coulomb": 0.2}
    assert "friction" not in j2 and "friction" not in j3


@pytest.mark.parametrize("index, parts", [
    (0, [(LINK1, np.eye(4)), (CAMERA, transform(CAMERA_JOINT))]),      # side branch lumped
    (1, [(LINK2, np.eye(4)), (LINK2B, transform(FIXED2))]),            # chain fixed link lumped
    (2, [(LINK3, np.eye(4)), (TOOL, transform(TOOL_EXACT))]),          # tool link lumped, snapped frame
])
def test_lumped_inertials_by_parallel_axis_theorem(arm, index, parts):
    _, _, data = arm
    params = data["parameters"]
    mass, com, inertia = written_inertial(data["joints"][index]["inertial"], params)
    want_mass, want_com, want_inertia = lumped(parts)
    assert mass == pytest.approx(want_mass, rel=1e-15)
    np.testing.assert_allclose(com, want_com, rtol=0, atol=1e-15)
    np.testing.assert_allclose(inertia, want_inertia, rtol=0, atol=1e-15)
    assert data["joints"][index]["inertial"]["mass"] == f"link{index + 1}_m"


def test_lumped_rounding_noise_is_written_as_zero(arm):
    # link3 + tool: the tool is rotated by pi about x; with float cos(pi/2)
    # the COM's y and the yz product would be ~1e-19 instead of 0
    _, _, data = arm
    link3, link2 = data["joints"][2]["inertial"], data["joints"][1]["inertial"]
    assert link3["origin"]["xyz"][:2] == [0, 0]
    assert link3["inertia"]["xy"] == link3["inertia"]["xz"] == link3["inertia"]["yz"] == 0
    # link2 + link2b: link2b's y-z isotropic inertia turned about x: xz, yz cancel to 0
    assert link2["inertia"]["xz"] == link2["inertia"]["yz"] == 0
    assert link2["inertia"]["xy"] != 0


def test_single_inertial_written_as_given(tmp_path):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(arm_urdf(camera=False).replace(_link("tool", TOOL), _link("tool", None)))
    imported = import_urdf(urdf)   # one leaf now: the tip is found
    link3 = imported.data["joints"][2]["inertial"]
    assert link3["origin"] == {"xyz": [0, 0, 0.1], "rpy": [0, 0, 0]}
    assert link3["inertia"] == {"xx": 0.003, "yy": 0.003, "zz": 0.0005, "xy": 0, "xz": 0, "yz": 0}
    assert imported.data["parameters"]["link3_m"]["value"] == 0.8


def test_parameters_are_named_for_lengths_and_masses(arm):
    _, _, data = arm
    from generator.describe.names import parameter_name_problem

    names = set(data["parameters"])
    assert {"base_x", "base_z", "j1_z", "j2_y", "j2_z", "j3_x", "j3_y", "tool_z",
            "link1_m", "link2_m", "link3_m"} == names
    assert all(parameter_name_problem(n, data["name"]) is None for n in names)


def test_snapped_angles_are_listed_and_output_is_deterministic(tmp_path):
    (tmp_path / "arm.urdf").write_text(arm_urdf())
    runs = []
    for seed in ("0", "1"):
        result = subprocess.run([sys.executable, "-m", "generator", "import", "arm.urdf", "--tip", "tool",
                                 "--out", "arm.yaml"], cwd=tmp_path, capture_output=True, text=True,
                                timeout=120, env=dict(os.environ, PYTHONPATH=str(ROOT), PYTHONHASHSEED=seed))
        assert result.returncode == 0, result.stderr
        runs.append((result.stdout, (tmp_path / "arm.yaml").read_bytes()))
        (tmp_path / "arm.yaml").unlink()
    assert runs[0] == runs[1]
    stdout = runs[0][0]
    assert "snapped joint world_to_base rpy yaw 1.57079632679 to pi/2" in stdout
    assert "snapped joint j2 rpy roll 1.5707963 to pi/2" in stdout
    assert "snapped joint tool_joint rpy roll 3.14159 to pi" in stdout
    assert stdout.count("snapped") == 3
    assert "j3" not in stdout   # -1.5707963267948966 is the double nearest -pi/2: nothing to list


def test_snap_rule():
    assert snap_angle(0.0) == (0, False)
    assert snap_angle(1e-17) == (0, True)
    assert snap_angle(1e-11) == (1e-11, False)
    assert snap_angle(-3.14159265) == ("-pi", True)
    assert snap_angle(3.14159) == ("pi", True)        # 8.4e-7 relative
    assert snap_angle(math.pi / 2) == ("pi/2", False)
    assert snap_angle(1.5708) == (1.5708, False)      # 2.3e-6 relative: kept
    assert snap_angle(4.71238898) == ("3*pi/2", True)
    assert snap_angle(0.3) == (0.3, False)


def test_refuses_to_overwrite_without_force(tmp_path, capsys):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(arm_urdf())
    out = tmp_path / "arm.yaml"
    out.write_text("keep me\n")
    assert main(["import", str(urdf), "--tip", "tool", "--out", str(out)]) == 2
    assert "exists; give --force" in capsys.readouterr().err
    assert out.read_text() == "keep me\n"
    assert main(["import", str(urdf), "--tip", "tool", "--out", str(out), "--force"]) == 0
    assert out.read_text().startswith("# written by:")


def test_several_leaves_ask_for_tip(tmp_path, capsys):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(arm_urdf())
    assert main(["import", str(urdf), "--out", str(tmp_path / "x.yaml")]) == 2
    err = capsys.readouterr().err
    assert "2 leaf links below the base (camera, tool): choose one with --tip" in err
    assert not (tmp_path / "x.yaml").exists()


def test_moving_side_branch_is_dropped_and_base_option(tmp_path):
    finger = (_link("finger", TOOL) + _joint("finger-joint", "prismatic", "link3", "finger",
                                             dict(xyz=(0, 0, 0), rpy=(0, 0, 0)),
                                             '<axis xyz="1 0 0"/><limit lower="0" upper="0.1" effort="1" velocity="1"/>'))
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(arm_urdf(camera=False).replace("</robot>", finger + "</robot>"))
    imported = import_urdf(urdf, tip="tool")
    assert "dropped (moving joints off the chain world -> tool, and what hangs on them): finger-joint" in imported.notes
    # the finger's mass is not lumped: link3 is link3 + tool
    mass, _, _ = written_inertial(imported.data["joints"][2]["inertial"], imported.data["parameters"])
    assert mass == pytest.approx(LINK3["m"] + TOOL["m"], rel=1e-15)
    imported = import_urdf(urdf, base="link1", tip="finger", name="finger_arm")
    assert [j["name"] for j in imported.data["joints"]] == ["j2", "j3", "finger_joint"]
    assert "renamed joint 'finger-joint' to 'finger_joint' (joint names are C identifiers)" in imported.notes
    assert "base" not in imported.data and "tool" not in imported.data
    assert imported.data["joints"][0]["origin"]["rpy"] == ["pi/2", 0.3, 0]
    # the tool link hangs off link3 through a fixed joint: lumped
    mass, _, _ = written_inertial(imported.data["joints"][1]["inertial"], imported.data["parameters"])
    assert mass == pytest.approx(LINK3["m"] + TOOL["m"], rel=1e-15)


def test_bad_base_or_tip(tmp_path):
    from generator.errors import DescriptionError

    urdf = tmp_path / "arm.urdf"
    urdf.write_text(arm_urdf())
    with pytest.raises(DescriptionError, match="link nowhere: --tip: no such link"):
        import_urdf(urdf, tip="nowhere")
    with pytest.raises(DescriptionError, match="link camera: --tip: not below the base link 'link2'"):
        import_urdf(urdf, base="link2", tip="camera")
    with pytest.raises(DescriptionError, match="no moving joint between 'link3' and 'tool'"):
        import_urdf(urdf, base="link3", tip="tool")


# --------------------------------------------------------------------------
# malformed URDFs: one line naming the file and the joint or link, exit 2

GOOD = arm_urdf(camera=False)
_J2_ORIGIN = f'<origin xyz="{_v(J2["xyz"])}" rpy="{_v(J2["rpy"])}"/>'
MALFORMED = {
    "not_well_formed": (GOOD.replace("</robot>", ""), ["XML is not well formed"]),
    "missing_parent": (GOOD.replace('<parent link="link1"/>', '<parent link="link9"/>'),
                       ["joint j2", "parent link 'link9' is not defined"]),
    "cycle": (GOOD.replace("</robot>", _joint("back", "fixed", "tool", "world",
                                              dict(xyz=(0, 0, 0), rpy=(0, 0, 0))) + "</robot>"),
              ["joint ", "cycle"]),
    "two_parents": (GOOD.replace("</robot>", _joint("again", "fixed", "link1", "link3",
                                                    dict(xyz=(0, 0, 0), rpy=(0, 0, 0))) + "</robot>"),
                    ["joint again", "already the child of joint 'j3'", "not a tree"]),
    "unsupported_type": (GOOD.replace('name="j2" type="revolute"', 'name="j2" type="ball"'),
                         ["joint j2", "unsupported joint type 'ball'"]),
    "floating": (GOOD.replace('name="j2" type="revolute"', 'name="j2" type="floating"'),
                 ["joint j2", "floating joints are not supported"]),
    "planar": (GOOD.replace('name="j2" type="revolute"', 'name="j2" type="planar"'),
               ["joint j2", "planar joints are not supported"]),
    "mimic": (GOOD.replace('<axis xyz="0 1 0"/>', '<axis xyz="0 1 0"/><mimic joint="j1"/>'),
              ["joint j2", "mimic joints are not supported"]),
    "zero_axis": (GOOD.replace('<axis xyz="0 1 0"/>', '<axis xyz="0 0 0"/>'),
                  ["joint j2", "axis has zero length"]),
    "non_numeric_origin": (GOOD.replace(_J2_ORIGIN, '<origin xyz="0 0.05 l1" rpy="0 0 0"/>'),
                           ["joint j2", "origin xyz: expected 3 numbers, got '0 0.05 l1'"]),
    "negative_mass": (GOOD.replace('<mass value="1.5"/>', '<mass value="-1.5"/>'),
                      ["link link2", "mass must not be negative"]),
    "non_psd_inertia": (GOOD.replace('ixx="0.001" iyy="0.01" izz="0.01"', 'ixx="-0.001" iyy="0.01" izz="0.01"'),
                        ["link link2", "not positive semi-definite"]),
    "empty": ("", ["file is empty"]),
    "missing_file": (None, ["cannot read file"]),
}


@pytest.fixture(scope="module")
def malformed_runs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("malformed")
    env = dict(os.environ, PYTHONPATH=str(ROOT))

    def run(name: str) -> tuple[Path, subprocess.CompletedProcess]:
        text, _ = MALFORMED[name]
        urdf = folder / f"{name}.urdf"
        if text is not None:
            urdf.write_text(text)
        return urdf, subprocess.run([sys.executable, "-m", "generator", "import", str(urdf),
                                     "--out", str(folder / f"{name}.yaml")],
                                    cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)

    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(zip(MALFORMED, pool.map(run, MALFORMED)))


def test_the_good_file_imports(tmp_path):
    # the malformed cases below are each one edit away from this file
    (tmp_path / "good.urdf").write_text(GOOD)
    assert main(["import", str(tmp_path / "good.urdf"), "--out", str(tmp_path / "good.yaml")]) == 0
    for name, (text, _) in MALFORMED.items():
        assert text is None or text != GOOD, name


@pytest.mark.parametrize("name", list(MALFORMED))
def test_malformed_urdf_is_one_line_exit_2(malformed_runs, name):
    urdf, result = malformed_runs[name]
    assert result.returncode == 2, (result.stdout, result.stderr)
    assert "Traceback" not in result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith(f"error: {urdf}: "), lines[0]
    for fragment in MALFORMED[name][1]:
        assert fragment in lines[0], lines[0]
    assert not urdf.with_suffix(".yaml").exists()


# --------------------------------------------------------------------------
# against Pinocchio's URDF parser: joint placements, spatial inertias, tip pose

ERD_UR5 = "cmeel.prefix/share/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"


def example_robot_data(relative: str) -> Path:
    """A file of the example-robot-data package (a test dependency)."""
    import importlib.metadata

    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        pytest.fail("example-robot-data is a test dependency: pip install example-robot-data==6.0.0")
    path = Path(dist.locate_file(relative))
    assert path.is_file(), path
    return path


def motion(joint: dict, q: float) -> np.ndarray:
    """The joint's own motion at q, about or along its axis (test-side)."""
    t = np.eye(4)
    axis = np.asarray(joint["axis"], dtype=float)
    if joint["type"] == "prismatic":
        t[:3, 3] = axis * q
    else:
        t[:3, :3] = Rotation.from_rotvec(axis * q).as_matrix()
    return t


def written_tip_pose(data: dict, q: np.ndarray) -> np.ndarray:
    params = data.get("parameters", {})
    pose = written_transform(data["base"], params) if "base" in data else np.eye(4)
    for joint, angle in zip(data["joints"], q):
        pose = pose @ written_transform(joint["origin"], params) @ motion(joint, angle)
    return pose @ (written_transform(data["tool"], params) if "tool" in data else np.eye(4))


def pinocchio_q(model, q: np.ndarray) -> np.ndarray:
    """Pinocchio's configuration of joint angles q: (cos, sin) for continuous joints."""
    import pinocchio as pin

    out = pin.neutral(model)
    for joint, angle in zip(list(model.joints)[1:], q):
        if joint.nq == 2:
            out[joint.idx_q:joint.idx_q + 2] = (math.cos(angle), math.sin(angle))
        else:
            out[joint.idx_q] = angle
    return out


def compare_with_pinocchio(data: dict, urdf: Path, tip: str, tol: float) -> dict[str, float]:
    """Largest differences between the written file and Pinocchio's model of
    ``urdf``: per-body mass, COM and inertia in the joint frames, and the tip
    pose at 50 seeded states."""
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(urdf))
    pdata = model.createData()
    params = data.get("parameters", {})
    assert model.nv == len(data["joints"])
    worst = {"inertia": 0.0, "pose": 0.0}
    for index, joint in enumerate(data["joints"], start=1):
        mass, com, inertia = written_inertial(joint["inertial"], params)
        body = model.inertias[index]
        worst["inertia"] = max(worst["inertia"], abs(body.mass - mass), float(np.abs(body.lever - com).max()),
                               float(np.abs(body.inertia - inertia).max()))
    frame = model.getFrameId(tip)
    rng = np.random.default_rng(11)
    for _ in range(50):
        q = rng.uniform(-math.pi, math.pi, model.nv)
        pin.framesForwardKinematics(model, pdata, pinocchio_q(model, q))
        worst["pose"] = max(worst["pose"], float(np.abs(pdata.oMf[frame].homogeneous
                                                         - written_tip_pose(data, q)).max()))
    assert max(worst.values()) < tol, worst
    return worst


def test_arm_matches_pinocchio_structure(tmp_path):
    (tmp_path / "arm.urdf").write_text(arm_urdf())
    (tmp_path / "exact.urdf").write_text(arm_urdf(exact=True))
    data = import_urdf(tmp_path / "arm.urdf", tip="tool").data
    compare_with_pinocchio(data, tmp_path / "exact.urdf", "tool", tol=1e-14)


def test_ur5_from_example_robot_data_matches_pinocchio_structure():
    urdf = example_robot_data(ERD_UR5)
    imported = import_urdf(urdf, tip="tool0")
    assert imported.data["references"][0].startswith(
        "imported from example-robot-data/robots/ur_description/urdf/ur5_robot.urdf, sha256 ")
    assert len(imported.data["joints"]) == 6
    # the URDF's 1.57079632679 is 4.9e-12 short of pi/2: snapped, the tip moves by about that
    compare_with_pinocchio(imported.data, urdf, "tool0", tol=1e-10)


def test_ur5_snapped_is_the_model_of_the_exact_urdf(tmp_path):
    urdf = example_robot_data(ERD_UR5)
    exact = tmp_path / "ur5_exact.urdf"
    text = urdf.read_text()
    assert text.count("1.57079632679") == 4 and text.count("3.14159265359") == 3   # 2 limits, 1 rpy
    exact.write_text(text.replace('rpy="0 0 -3.14159265359"', f'rpy="0 0 {-math.pi!r}"')
                     .replace("1.57079632679", repr(math.pi / 2)))
    worst = compare_with_pinocchio(import_urdf(urdf, tip="tool0").data, exact, "tool0", tol=1e-14)
    assert worst["pose"] < 1e-15


# --------------------------------------------------------------------------
# the written file through the loader and the derivation, against Pinocchio:
# M (CRBA), tau (RNEA), g and the tip pose at 50 seeded states

DYNAMICS_TOL = 1e-10


def _origin_form_loaded() -> bool:
    from generator.describe import loader

    return "origin" in getattr(loader, "_JOINT_KEYS", ())


#: until the origin joint form's loader lands in this branch (from main)
needs_origin_form = pytest.mark.skipif(not _origin_form_loaded(),
                                       reason="the loader of the origin joint form is not in this branch yet")


def dynamics_against_pinocchio(robot: Path, urdf: Path, tip: str, states: int = 50) -> dict[str, float]:
    """Largest relative differences (scaled by max(1, |Pinocchio's value|))
    between the derived model of ``robot`` and Pinocchio's model of ``urdf``."""
    import pinocchio as pin

    from generator.derive.model import NumericModel, derive_model
    from generator.describe import load_description

    desc = load_description(robot)
    numeric = NumericModel(derive_model(desc))
    model = pin.buildModelFromUrdf(str(urdf))
    pdata = model.createData()
    frame = model.getFrameId(tip)
    n = desc.dof
    assert model.nv == n
    worst = {"M": 0.0, "tau": 0.0, "g": 0.0, "pose": 0.0}

    def record(key: str, ours: np.ndarray, theirs: np.ndarray) -> None:
        theirs = np.asarray(theirs, dtype=float)
        scale = max(1.0, float(np.abs(theirs).max()))
        worst[key] = max(worst[key], float(np.abs(np.asarray(ours).reshape(theirs.shape) - theirs).max()) / scale)

    rng = np.random.default_rng(12)
    for _ in range(states):
        q, dq, ddq = rng.uniform(-math.pi, math.pi, n), rng.uniform(-2, 2, n), rng.uniform(-3, 3, n)
        qp = pinocchio_q(model, q)
        mass = pin.crba(model, pdata, qp)
        record("M", numeric.evaluate("mass_matrix", q=q), np.triu(mass) + np.triu(mass, 1).T)
        tau = numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq) - numeric.evaluate("friction", dq=dq)
        record("tau", tau, pin.rnea(model, pdata, qp, dq, ddq))
        record("g", numeric.evaluate("gravity", q=q), pin.computeGeneralizedGravity(model, pdata, qp))
        pin.forwardKinematics(model, pdata, qp)
        pin.updateFramePlacements(model, pdata)
        record("pose", numeric.evaluate("tool_pose", q=q), pdata.oMf[frame].homogeneous)
    assert max(worst.values()) < DYNAMICS_TOL, worst
    return worst


@pytest.mark.slow
@needs_origin_form
def test_arm_dynamics_match_pinocchio(tmp_path):
    (tmp_path / "arm.urdf").write_text(arm_urdf())
    (tmp_path / "exact.urdf").write_text(arm_urdf(exact=True))
    assert main(["import", str(tmp_path / "arm.urdf"), "--tip", "tool", "--out", str(tmp_path / "arm.yaml")]) == 0
    dynamics_against_pinocchio(tmp_path / "arm.yaml", tmp_path / "exact.urdf", "tool")


@pytest.mark.slow
@needs_origin_form
def test_ur5_dynamics_match_pinocchio(tmp_path):
    urdf = example_robot_data(ERD_UR5)
    assert main(["import", str(urdf), "--tip", "tool0", "--out", str(tmp_path / "ur5.yaml")]) == 0
    dynamics_against_pinocchio(tmp_path / "ur5.yaml", urdf, "tool0")
