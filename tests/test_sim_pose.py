"""Orientation servoing end to end (issue 12, section 10): the ctc_pose
controller in scenarios, through its S-function in the harness.

On the UR5, a straight line of the tool under task-space computed torque:
ctc_task controls the three position rows and lets the tool turn; ctc_pose
also holds the tool's start orientation. The orientation is measured from
the logged joint angles with the Pinocchio oracle (tests/pinocchio_oracle.py,
independent of the generator) and scipy's rotation vector; the log's own
rot_err column must agree with it. Also: the SCARA's rz with a goal
orientation half a turn away, the task-space tracking bound, and the
errors a scenario gets for a robot without orientation rows."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from generator.errors import GeneratorError
from generator.simulate.runner import read_log, run_scenario
from generator.simulate.scenario import load_scenario

from . import pinocchio_oracle as oracle

ROOT = Path(__file__).resolve().parents[1]
UR5_Q0 = [0.3, -1.2, 1.5, -1.0, -1.3, 0.4]


def write(tmp_path: Path, name: str, robot: str, body: str) -> Path:
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"name: {name}\nrobot: {ROOT / 'robots' / robot if '/' not in robot else robot}.yaml\n" + body)
    return path


def ur5_line(tmp_path: Path, kind: str, extra: str = "") -> Path:
    start = oracle.tool_pose(oracle.load_robot(ROOT / "robots" / "ur5.yaml"), UR5_Q0)[:3, 3]
    goal = start + np.array([-0.17, 0.12, 0.15])
    return write(tmp_path, f"ur5_line_{kind}", "ur5", f"""trajectory: {{kind: line, start: {start.tolist()}, goal: {goal.tolist()}, duration: 1.0, delta: 0.2}}
controller: {{kind: {kind}, omega: 40, sample_time: 1.0e-3{extra}}}
initial: {{q: {UR5_Q0}}}
solver: {{method: ode4, step: 5.0e-4}}
duration: 1.5
log_every: 4
""")


def orientation_errors(robot: str, log: dict, desired: np.ndarray) -> np.ndarray:
    """Angle of Rd R^T at every log row, R from the oracle's FK of the logged q."""
    model = oracle.load_robot(ROOT / "robots" / f"{robot}.yaml")
    n = sum(1 for k in log if k.startswith("q") and k[1:].isdigit())
    angles = []
    for row in range(len(log["t"])):
        q = [log[f"q{j}"][row] for j in range(1, n + 1)]
        rotation = oracle.tool_pose(model, q)[:3, :3]
        angles.append(np.linalg.norm(Rotation.from_matrix(desired @ rotation.T).as_rotvec()))
    return np.array(angles)


def test_ctc_pose_holds_the_orientation_that_ctc_task_lets_go(tmp_path):
    model = oracle.load_robot(ROOT / "robots" / "ur5.yaml")
    held = oracle.tool_pose(model, UR5_Q0)[:3, :3]
    results = {}
    for kind in ("ctc_task", "ctc_pose"):
        result = run_scenario(load_scenario(ur5_line(tmp_path, kind)), tmp_path / kind, plots=False)
        assert result.returncode == 0, result.message
        log = read_log(result.log)
        results[kind] = (result.summary, log, orientation_errors("ur5", log, held))
    task_summary, _, task_angles = results["ctc_task"]
    pose_summary, pose_log, pose_angles = results["ctc_pose"]
    # both track the line (their own error: the tool's, not the joints')
    assert task_summary["max_task_error"] < 1e-4 and pose_summary["max_task_error"] < 1e-4
    # position-only control lets the tool turn by tenths of a radian; the pose controller holds it
    assert task_angles.max() > 0.05
    assert pose_angles.max() < 1e-5
    assert "max_orientation_error" not in task_summary
    # the log's rot_err against the oracle's angle from the logged q (printed to 12 digits)
    assert pose_summary["max_orientation_error"] == pytest.approx(pose_angles.max(), rel=1e-6, abs=1e-10)
    assert np.allclose(pose_log["rot_err"], pose_angles, rtol=1e-6, atol=1e-10)


def frictionless_scara(tmp_path: Path) -> str:
    """robots/scara.yaml without Coulomb friction. With it, the computed
    torque's compensation Fc sign(dq) of the sampled velocity kicks the
    joints from rest (one rounding-level torque is enough) and tool joint 4,
    whose inertia is small against its 0.05 N m, creeps by centiradians:
    a property of sign-based friction compensation, not of the pose servo."""
    text = re.sub(r"coulomb: (\[[^]]*\]|[0-9.]+)", "coulomb: 0.0", (ROOT / "robots" / "scara.yaml").read_text())
    assert text.count("coulomb: 0.0") == 4
    (tmp_path / "scara.yaml").write_text(text)
    return str(tmp_path / "scara")


def test_scara_turns_rz_half_a_turn(tmp_path):
    """The SCARA's rz row with a goal orientation pi - 1e-3 away (yaw): the
    error decays without chatter, the position holds."""
    q0 = [0.3, 0.8, 0.05, 0.4]
    model = oracle.load_robot(ROOT / "robots" / "scara.yaml")
    pose = oracle.tool_pose(model, q0)
    desired = Rotation.from_euler("z", math.pi - 1e-3).as_matrix() @ pose[:3, :3]
    roll, pitch, yaw = map(float, Rotation.from_matrix(desired).as_euler("xyz"))  # fixed axes: Rz Ry Rx (rpy)
    start = pose[:3, 3].tolist()
    path = write(tmp_path, "scara_turn", frictionless_scara(tmp_path), f"""trajectory: {{kind: line, start: {start}, goal: {start}, duration: 1.0, delta: 0.2}}
controller: {{kind: ctc_pose, omega: 20, sample_time: 1.0e-3, orientation: [{roll!r}, {pitch!r}, {yaw!r}]}}
initial: {{q: {q0}}}
solver: {{method: ode4, step: 5.0e-4}}
duration: 1.5
max_tracking_error: 4.0
log_every: 4
""")
    result = run_scenario(load_scenario(path), tmp_path / "scara", plots=False)
    assert result.returncode == 0, result.message
    log = read_log(result.log)
    angles = orientation_errors("scara", log, desired)
    assert angles[0] == pytest.approx(math.pi - 1e-3, abs=1e-9)
    settled = int(np.argmax(angles < 1e-9))
    assert 0 < settled and np.all(np.diff(angles[2:settled + 1]) < 0.0)  # monotone down to 1e-9: no chatter
    assert np.all(angles[settled:] < 1e-9) and log["t"][settled] < 1.4  # (1 + w t) exp(-w t), w = 20
    assert result.summary["max_task_error"] < 1e-3


def test_task_space_tracking_bound_is_the_tools(tmp_path):
    """For ctc_task and ctc_pose max_tracking_error bounds |rd - r| (m) and the
    orientation (rad): the joints follow another IK branch than the line's
    qd here (1.6 rad apart), which is not a loss of tracking."""
    result = run_scenario(load_scenario(ur5_line(tmp_path, "ctc_pose")), tmp_path / "ok", plots=False)
    assert result.returncode == 0
    log = read_log(result.log)
    assert max(np.abs(log[f"qd{j}"] - log[f"q{j}"]).max() for j in range(1, 7)) > 1.0
    path = ur5_line(tmp_path, "ctc_pose").read_text() + "max_tracking_error: 1.0e-6\n"
    tight = tmp_path / "tight.yaml"
    tight.write_text(path.replace("name: ur5_line_ctc_pose", "name: tight"))
    result = run_scenario(load_scenario(tight), tmp_path / "tight", plots=False)
    assert result.returncode == 5
    assert "the tool lost" in result.summary["message"] and "max_tracking_error 1e-06" in result.summary["message"]


def test_ctc_pose_scenario_errors(tmp_path):
    body = """trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 0.4, delta: 0.1}
controller: {kind: ctc_pose, omega: 50, sample_time: 1.0e-3}
duration: 0.3
"""
    with pytest.raises(GeneratorError, match="controller.kind: ctc_pose servoes the tool orientation"):
        load_scenario(write(tmp_path, "no_rows", "enp3dof", body))
    with pytest.raises(GeneratorError, match="controller.orientation: only the ctc_pose controller"):
        load_scenario(write(tmp_path, "wrong", "enp3dof", body.replace("ctc_pose", "ctc_task").replace(
            "sample_time: 1.0e-3", "sample_time: 1.0e-3, orientation: [0, 0, 1]")))
    with pytest.raises(GeneratorError, match="controller.orientation"):
        load_scenario(ur5_line(tmp_path, "ctc_pose", ", orientation: [0, .nan, 1]"))
