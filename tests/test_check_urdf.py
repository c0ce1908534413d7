"""``check ROBOT.yaml --against-urdf FILE.urdf``: a user's robot file against
Pinocchio's model of the URDF (generator/verify/urdf_oracle.py).

The UR5 of example-robot-data is imported into tmp_path by the CLI, as a
user would, and the verb is run in-process (the derivations come from the
cache after the first). The edited robot files and URDFs are made here by
plain text edits.
"""

from __future__ import annotations

import json
import math
import re
import sys
from pathlib import Path

import pytest

from generator.cli import main
from generator.verify import urdf_oracle

from .test_urdf_import import ERD_UR5, example_robot_data

ROOT = Path(__file__).resolve().parents[1]
ROWS = {(q, m) for q, _ in urdf_oracle.QUANTITIES for m in urdf_oracle.METHODS}
#: a finger on tool0 (a moving joint the description does not have), and a link below it
FINGER = ('<link name="finger"><inertial><origin xyz="0 0 0.02" rpy="0 0 0"/><mass value="0.4"/>'
          '<inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>'
          '<joint name="finger_joint" type="prismatic"><parent link="tool0"/><child link="finger"/>'
          '<origin xyz="0 0.01 0.05" rpy="0 0 0"/><axis xyz="0 1 0"/>'
          '<limit lower="0" upper="0.04" effort="20" velocity="0.2"/></joint>'
          '<link name="finger_pad"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.2"/>'
          '<inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial></link>'
          '<joint name="finger_pad_joint" type="fixed"><parent link="finger"/><child link="finger_pad"/>'
          '<origin xyz="0 0 0.03" rpy="0 0 0"/></joint>')


@pytest.fixture(scope="module")
def ur5(tmp_path_factory) -> tuple[Path, Path]:
    folder = tmp_path_factory.mktemp("ur5")
    urdf = example_robot_data(ERD_UR5)
    robot = folder / "ur5.yaml"
    assert main(["import", str(urdf), "--tip", "tool0", "--name", "ur5", "--out", str(robot)]) == 0
    return urdf, robot


def run(capsys, *args: str) -> tuple[int, str, str]:
    capsys.readouterr()
    status = main(["check", *args])
    out, err = capsys.readouterr()
    return status, out, err


def check_json(capsys, robot: Path, urdf: Path, *extra: str) -> tuple[int, dict]:
    status, out, err = run(capsys, str(robot), "--against-urdf", str(urdf), "--tip", "tool0", "--json", *extra)
    assert err == "", err
    return status, json.loads(out)


def one_line_error(capsys, *args: str) -> str:
    status, out, err = run(capsys, *args)
    assert status == 2, (out, err)
    assert out == "" and "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("error: ")
    return lines[0]


def edited(robot: Path, folder: Path, name: str, old: str, new: str, count: int = 1) -> Path:
    text = robot.read_text()
    assert text.count(old) == count, (old, text.count(old))
    out = folder / name
    out.write_text(text.replace(old, new))
    return out


# --------------------------------------------------------------------------
# the imported UR5 is Pinocchio's model of its URDF


def test_imported_ur5_passes(ur5, capsys):
    urdf, robot = ur5
    status, report = check_json(capsys, robot, urdf)   # the default: 200 states, tolerance 1e-10
    assert status == 0 and report["passed"]
    assert (report["states"], report["seed"], report["tolerance"], report["tip"]) == (200, 0, 1e-10, "tool0")
    assert {(r["quantity"], r["method"]) for r in report["rows"]} == ROWS and len(report["rows"]) == 12
    assert all(r["passed"] and 0 <= r["error"] < 1e-10 and 0 <= r["state"] < 200 for r in report["rows"])
    assert report["cut"] == [] and report["armature"] == [0.0] * 6 and report["gravity"] == [0.0, 0.0, -9.81]
    # the URDF's 1.57079632679 and 3.14159265359, which the import writes as pi/2 and pi
    assert report["near_right_angles"]["count"] > 0
    assert 4e-12 < report["near_right_angles"]["largest_offset"] < 5e-12


def test_text_report(ur5, capsys):
    urdf, robot = ur5
    status, out, err = run(capsys, str(robot), "--against-urdf", str(urdf), "--tip", "tool0", "--states", "20")
    assert status == 0 and err == ""
    lines = out.splitlines()
    assert lines[0].startswith(f"ur5 against Pinocchio {urdf_oracle.PINOCCHIO_REQUIREMENT.split('==')[1]}'s model")
    assert "(tip tool0, 20 states, seed 0)" in lines[0]
    rows = [line.split() for line in lines if line.split()[:2] and tuple(line.split()[:2]) in ROWS]
    assert len(rows) == 12 and all(r[4] == "ok" and float(r[2]) < 1e-10 for r in rows)
    assert lines[-1].startswith("PASS: every error < 1e-10")


def test_exact_urdf_agrees_to_rounding(ur5, tmp_path, capsys):
    # with the truncated multiples of pi/2 written at full precision (what the
    # import snapped them to), every difference is rounding
    urdf, robot = ur5
    exact = tmp_path / "ur5_exact.urdf"
    text = urdf.read_text()
    exact.write_text(text.replace('rpy="0 0 -3.14159265359"', f'rpy="0 0 {-math.pi!r}"')
                     .replace("1.57079632679", repr(math.pi / 2)))
    status, report = check_json(capsys, robot, exact, "--states", "20")
    assert status == 0 and report["near_right_angles"]["count"] == 0
    assert max(r["error"] for r in report["rows"]) < 1e-13, report["rows"]


def test_a_finger_beyond_the_tip_is_cut(ur5, tmp_path, capsys):
    urdf, robot = ur5
    gripper = tmp_path / "ur5_finger.urdf"
    text = urdf.read_text()
    assert text.count("</robot>") == 1
    gripper.write_text(text.replace("</robot>", FINGER + "</robot>"))
    status, report = check_json(capsys, robot, gripper, "--states", "20")
    assert status == 0 and report["cut"] == ["finger_joint"]
    assert max(r["error"] for r in report["rows"]) < 1e-10


# --------------------------------------------------------------------------
# drives and friction: Pinocchio's armature, friction taken out


@pytest.fixture(scope="module")
def ur5_with_drive(ur5, tmp_path_factory) -> Path:
    _, robot = ur5
    return edited(robot, tmp_path_factory.mktemp("drive"), "ur5_drive.yaml", "  - name: wrist_1_joint\n",
                  "    friction: {viscous: 0.3, coulomb: 0.5}\n"
                  "    drive: {rotor_inertia: 3.0e-5, gear_ratio: 100, rotor_damping: 2.0e-5}\n"
                  "  - name: wrist_1_joint\n")


def test_drive_is_pinocchio_armature_and_friction_is_taken_out(ur5, ur5_with_drive, capsys):
    urdf, _ = ur5
    status, report = check_json(capsys, ur5_with_drive, urdf, "--states", "20")
    assert status == 0, report["rows"]
    assert report["armature"] == pytest.approx([0.0, 0.0, 100**2 * 3.0e-5, 0.0, 0.0, 0.0], rel=1e-15)
    assert max(r["error"] for r in report["rows"]) < 1e-10


# --------------------------------------------------------------------------
# a planted difference fails with exit 1


def test_changed_link_mass_fails(ur5, tmp_path, capsys):
    urdf, robot = ur5
    heavier = edited(robot, tmp_path, "ur5_heavier.yaml", "upper_arm_m: {value: 8.393,", "upper_arm_m: {value: 8.5,")
    status, out, err = run(capsys, str(heavier), "--against-urdf", str(urdf), "--tip", "tool0", "--states", "20")
    assert status == 1 and err == "" and "Traceback" not in out
    lines = out.splitlines()
    failed = {tuple(line.split()[:2]) for line in lines if "FAIL" in line.split()[4:5]}
    assert {("M", m) for m in urdf_oracle.METHODS} | {("tau", m) for m in urdf_oracle.METHODS} <= failed
    assert ("pose", "newton-euler") not in failed and ("jacobian", "lagrange") not in failed
    assert lines[-1].startswith("FAIL: the model differs from Pinocchio's by more than 1e-10: ")
    assert re.search(r"\bM \(newton-euler\) \S+ at state \d+", lines[-1])
    assert re.search(r"\btau \(lagrange\) \S+ at state \d+", lines[-1])


# --------------------------------------------------------------------------
# bad input: one line, exit 2


def test_urdf_missing(ur5, tmp_path, capsys):
    _, robot = ur5
    line = one_line_error(capsys, str(robot), "--against-urdf", str(tmp_path / "nowhere.urdf"))
    assert line == f"error: {tmp_path / 'nowhere.urdf'}: cannot read file: No such file or directory"


def test_joint_name_not_in_the_urdf(ur5, tmp_path, capsys):
    urdf, robot = ur5
    renamed = edited(robot, tmp_path, "renamed.yaml", "name: wrist_2_joint\n", "name: wrist_two\n")
    line = one_line_error(capsys, str(renamed), "--against-urdf", str(urdf), "--tip", "tool0")
    assert line.startswith(f"error: {urdf}: joint wrist_two: not in the URDF (its moving joints: elbow_joint, ")


def test_joints_in_another_order(ur5, tmp_path, capsys):
    urdf, robot = ur5
    text = robot.read_text()
    swapped = tmp_path / "swapped.yaml"
    swapped.write_text(text.replace("name: wrist_1_joint\n", "name: TMP\n")
                       .replace("name: wrist_2_joint\n", "name: wrist_1_joint\n")
                       .replace("name: TMP\n", "name: wrist_2_joint\n"))
    line = one_line_error(capsys, str(swapped), "--against-urdf", str(urdf), "--tip", "tool0")
    assert line == (f"error: {urdf}: joint wrist_2_joint: in another order: it follows joint 'wrist_1_joint' "
                    "in the URDF, 'elbow_joint' in the description")


def test_ambiguous_tip(ur5, capsys):
    urdf, robot = ur5
    line = one_line_error(capsys, str(robot), "--against-urdf", str(urdf))
    assert line == (f"error: {urdf}: link wrist_3_link: 2 leaf links below joint 'wrist_3_joint' "
                    "(ee_link, tool0): choose one with --tip")


def test_tip_not_below_the_last_joint(ur5, capsys):
    urdf, robot = ur5
    line = one_line_error(capsys, str(robot), "--against-urdf", str(urdf), "--tip", "forearm_link")
    assert line.startswith(f"error: {urdf}: link forearm_link: --tip: not fixed below 'wrist_3_link'")


@pytest.mark.parametrize("args, fragment", [
    (("--states", "0"), "--states must be between 1 and 100000, got 0"),
    (("--states", "100001"), "--states must be between 1 and 100000, got 100001"),
    (("--tolerance", "-1"), "--tolerance must be a positive number"),
])
def test_bad_options(ur5, capsys, args, fragment):
    urdf, robot = ur5
    assert one_line_error(capsys, str(robot), "--against-urdf", str(urdf), *args) == f"error: {fragment}"


def test_oracle_options_need_against_urdf(ur5, capsys):
    _, robot = ur5
    assert one_line_error(capsys, str(robot), "--tip", "tool0") == "error: --tip needs --against-urdf FILE.urdf"


def test_without_pinocchio(ur5, capsys, monkeypatch):
    urdf, robot = ur5
    monkeypatch.setitem(sys.modules, "pinocchio", None)   # import pinocchio raises ImportError
    line = one_line_error(capsys, str(robot), "--against-urdf", str(urdf), "--tip", "tool0")
    assert line == f"error: check --against-urdf needs Pinocchio: pip install {urdf_oracle.PINOCCHIO_REQUIREMENT}"
    assert f'"{urdf_oracle.PINOCCHIO_REQUIREMENT}"' in (ROOT / "pyproject.toml").read_text()
