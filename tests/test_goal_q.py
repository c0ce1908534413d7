"""Joint-space goals: ``trajectory: {kind: free, start: [...], goal_q: [...]}``.

A free trajectory given ``goal_q`` (rad or m per joint) moves from the
start's IK solution to exactly those joint positions (no IK at the goal):
the run ends at goal_q, and its tool at the native ``position(goal_q)``.
Bad goals are one-line errors naming the file and the key, exit status 2.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from generator.errors import DescriptionError
from generator.native.binding import NativeModel
from generator.native.models import find_kernel_source
from generator.simulate.config import harness_config
from generator.simulate.runner import read_log
from generator.simulate.scenario import load_scenario

pytestmark = pytest.mark.xdist_group("goal_q")  # one sim run (module fixture) per file

ROOT = Path(__file__).resolve().parents[1]
ROBOT = ROOT / "robots" / "enp3dof.yaml"
GOAL_Q = (0.5, -0.8, 1.2)
TRAJECTORY = "{kind: free, start: [0.2, 0.4, 0.7], goal_q: [0.5, -0.8, 1.2], duration: 0.3}"


def scenario_text(trajectory: str = TRAJECTORY) -> str:
    return (f"name: goal_q_free\nrobot: {ROBOT}\ntrajectory: {trajectory}\n"
            "controller: {kind: ctc, omega: 50}\nsolver: {method: ode1, step: 1.0e-4}\nduration: 0.5\n")


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("goal_q")
    path = folder / "goal_q.yaml"
    path.write_text(scenario_text())
    out = folder / "out"
    result = subprocess.run([sys.executable, "-m", "generator", "sim", str(path), "--out", str(out), "--no-plots"],
                            capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stderr
    return out


def test_the_run_reaches_goal_q(run):
    log = read_log(run / "log.csv")
    qd = np.array([log[f"qd{i}"][-1] for i in (1, 2, 3)])
    q = np.array([log[f"q{i}"][-1] for i in (1, 2, 3)])
    np.testing.assert_allclose(qd, GOAL_Q, rtol=0, atol=1e-12)  # the reference ends exactly there
    np.testing.assert_allclose(q, GOAL_Q, rtol=0, atol=1e-5)  # 0.2 s after the motion, computed torque
    source = find_kernel_source(ROBOT)
    assert source is not None
    native = NativeModel(source)
    tool = native.evaluate("position", {"q": np.array(GOAL_Q), "p": native.default_parameters}).ravel()
    np.testing.assert_allclose([log[f"r{a}"][-1] for a in "xyz"], tool, rtol=0, atol=1e-5)


def test_goal_q_runs_on_the_via_block(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(scenario_text())
    scenario = load_scenario(path)
    t = scenario.trajectory
    assert t.kind == "free" and t.goal_q == GOAL_Q and t.block == "via"
    assert t.via.times == (0.0, 0.3) and t.via.points == (t.q_start, GOAL_Q)
    lines = harness_config(scenario)
    assert "trajectory via" in lines and "via_count 2" in lines


@pytest.mark.parametrize("trajectory, key, fragment", [
    ("{kind: free, start: [0.2, 0.4, 0.7], goal_q: [0.5, -0.8], duration: 0.3}",
     "trajectory.goal_q", "3 entries"),
    ("{kind: free, start: [0.2, 0.4, 0.7], goal_q: [0.5, -0.8, 4.0], duration: 0.3}",
     "trajectory.goal_q", "outside its position limits"),
    ("{kind: free, start: [0.2, 0.4, 0.7], goal_q: [0.5, .nan, 1.2], duration: 0.3}",
     "trajectory.goal_q[1]", "finite"),
    ("{kind: free, start: [0.2, 0.4, 0.7], goal_q: [0.5, -0.8, 1.2], goal: [0.2, 0.4, 0.7], duration: 0.3}",
     "trajectory.goal_q", "not both"),
    ("{kind: free, start: [0.2, 0.4, 0.7], goal_q: [0.5, -0.8, 1.2], duration: 0.3, delta: 0.05}",
     "trajectory.delta", "leave delta out"),
    ("{kind: line, start: [0.2, 0.4, 0.7], goal_q: [0.5, -0.8, 1.2], duration: 0.3, delta: 0.05}",
     "trajectory.goal_q", "only a free trajectory"),
])
def test_bad_goal_q_names_file_and_key(tmp_path, trajectory, key, fragment):
    path = tmp_path / "bad.yaml"
    path.write_text(scenario_text(trajectory))
    with pytest.raises(DescriptionError) as info:
        load_scenario(path)
    message = str(info.value)
    assert "\n" not in message and str(path) in message
    assert f"{key}:" in message and fragment in message, message


def test_bad_goal_q_exits_2_with_one_line(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(scenario_text("{kind: free, start: [0.2, 0.4, 0.7], goal_q: [0, 0, 9], duration: 0.3}"))
    result = subprocess.run([sys.executable, "-m", "generator", "sim", str(path), "--out", str(tmp_path / "out")],
                            capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "trajectory.goal_q" in lines[0] and str(path) in lines[0]
    assert not (tmp_path / "out").exists()
