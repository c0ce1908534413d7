"""``sim --animate``: the arm drawn from the model's forward kinematics.

* the tool point the arm's line holds in the GIF's last frame (read back
  from the figure, reported in summary.json) equals the compiled kernel
  ``position`` at the last logged q, to 1e-9;
* the GIF has one frame per animated log row (at most 150) and stays small;
* the stick figure's points are the link frames' origins: checked against a
  Pinocchio model of the thesis arm built here from its DH rows (Table 3.1,
  modified DH), and their last point against the native ``position`` for
  the SCARA (4 joints, one prismatic).
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from PIL import Image

from generator.describe.loader import load_description
from generator.native.binding import NativeModel
from generator.native.models import find_kernel_source
from generator.simulate.animation import MAX_FRAMES, arm_points, frame_rows
from generator.simulate.runner import read_log

pytestmark = pytest.mark.xdist_group("animation")  # one sim run (module fixture) per file

ROOT = Path(__file__).resolve().parents[1]
ROBOTS = ROOT / "robots"
#: The largest GIF the short run may write (bytes).
MAX_GIF_BYTES = 3 * 10**6

# 0.06 s at 0.1 ms, a row every 10 steps: 61 rows, so 61 frames
SCENARIO = f"""
name: anim_short
robot: {ROBOTS / 'enp3dof.yaml'}
trajectory: {{kind: free, start: [0.2, 0.4, 0.7], goal: [-0.1, 0.3, 0.9], duration: 0.06, delta: 0.015}}
controller: {{kind: pid, omega: 50}}
solver: {{method: ode1, step: 1.0e-4}}
log_every: 10
duration: 0.06
"""


def _native(robot: str) -> NativeModel:
    source = find_kernel_source(ROBOTS / f"{robot}.yaml")
    assert source is not None, f"generated/{robot} is not current"
    return NativeModel(source)


@pytest.fixture(scope="module")
def animated(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("animation")
    scenario = folder / "short.yaml"
    scenario.write_text(SCENARIO)
    out = folder / "out"
    result = subprocess.run([sys.executable, "-m", "generator", "sim", str(scenario), "--out", str(out),
                             "--animate", "--no-plots"], capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stderr
    return out


def test_last_frame_tool_point_is_position_of_last_q(animated):
    log = read_log(animated / "log.csv")
    q_final = np.array([log[f"q{i}"][-1] for i in (1, 2, 3)])
    native = _native("enp3dof")
    expected = native.evaluate("position", {"q": q_final, "p": native.default_parameters}).ravel()
    drawn = np.array(json.loads((animated / "summary.json").read_text())["animation"]["last_tool_point"])
    np.testing.assert_allclose(drawn, expected, rtol=0, atol=1e-9)


def test_gif_frames_and_size(animated):
    summary = json.loads((animated / "summary.json").read_text())
    rows = read_log(animated / "log.csv")["t"].size
    assert rows == 61
    path = animated / "arm.gif"
    assert "arm.gif" in summary["figures"]
    with Image.open(path) as gif:
        assert gif.n_frames == rows == summary["animation"]["frames"]
    assert 0 < path.stat().st_size == summary["animation"]["bytes"] < MAX_GIF_BYTES


def test_frame_rows_subsample_long_logs():
    rows = frame_rows(35001)
    assert rows.size == MAX_FRAMES and rows[0] == 0 and rows[-1] == 35000
    assert np.all(np.diff(rows) > 0)
    np.testing.assert_array_equal(frame_rows(7), np.arange(7))


def _rx(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def test_link_origins_match_pinocchio_from_dh_rows():
    """The thesis arm from Table 3.1 (modified DH: Rx(alpha) Tx(a) Rz(q) Tz(d)),
    the lengths of Table 4.1, tool 3p_E = [l3, 0, 0]."""
    l0, l1, l2, l3, d2 = 0.168, 0.498, 0.295, 0.28, 0.1
    rows = [(0.0, 0.0, l0 + l1), (0.0, -math.pi / 2, d2), (l2, 0.0, 0.0)]  # (a, alpha, d)
    model = pin.Model()
    parent = 0
    for k, (a, alpha, d) in enumerate(rows):
        placement = pin.SE3(_rx(alpha), np.array([a, 0.0, 0.0]) + _rx(alpha) @ np.array([0.0, 0.0, d]))
        parent = model.addJoint(parent, pin.JointModelRZ(), placement, f"j{k + 1}")
    data = model.createData()
    desc = load_description(ROBOTS / "enp3dof.yaml")
    rng = np.random.default_rng(15)
    states = rng.uniform(-math.pi, math.pi, (8, 3))
    points = arm_points(desc, desc.parameter_vector(), states)
    assert points.shape == (8, 5, 3)
    for q, drawn in zip(states, points):
        pin.forwardKinematics(model, data, q)
        origins = [np.zeros(3)] + [data.oMi[i].translation for i in (1, 2, 3)]
        tool = data.oMi[3].act(np.array([l3, 0.0, 0.0]))
        np.testing.assert_allclose(drawn, np.array(origins + [tool]), rtol=0, atol=1e-12)


@pytest.mark.parametrize("robot", ["scara"])
def test_tool_point_is_native_position(robot):
    desc = load_description(ROBOTS / f"{robot}.yaml")
    native = _native(robot)
    rng = np.random.default_rng(4)
    lower = np.array([max(j.limits.lower, -3.0) for j in desc.joints])
    upper = np.array([min(j.limits.upper, 3.0) for j in desc.joints])
    states = rng.uniform(lower, upper, (6, desc.dof))
    points = arm_points(desc, native.default_parameters, states)
    assert points.shape == (6, desc.dof + 2, 3)
    for q, drawn in zip(states, points):
        expected = native.evaluate("position", {"q": q, "p": native.default_parameters}).ravel()
        np.testing.assert_allclose(drawn[-1], expected, rtol=0, atol=1e-12)
