"""``describe``: an aligned table for long joint names, long expressions
cut to the width (``--full`` whole), and singular configurations found
numerically where det J is not symbolic, checked against Pinocchio's
Jacobian (tests/pinocchio_oracle.py, no generator code) and known
singularities (planar 2R: q2 = 0, pi; UR5: wrist q5 = 0, pi and elbow
q3 = 0, pi; PUMA 560: wrist q5 = 0, pi and elbow straight at
q3 = atan2(d4, a3) (mod pi), derived by hand from its DH rows)."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from generator.cli import DESCRIBE_WIDTH, main
from generator.derive.model import NumericModel, derive_model
from generator.derive.singular import find_singularities
from generator.describe.loader import load_description
from tests import pinocchio_oracle as oracle

ROOT = Path(__file__).resolve().parents[1]
#: its module fixtures are built once: its tests stay on one pytest-xdist worker
pytestmark = pytest.mark.xdist_group("test_describe_cli")
PLANAR = ROOT / "robots" / "planar2r.yaml"
UR5 = str(ROOT / "robots" / "ur5.yaml")
PUMA = str(ROOT / "robots" / "puma560.yaml")
LONG = "a_joint_name_of_thirty_chars_x"


def _describe(capsys, *args: str) -> str:
    assert main(["describe", *args]) == 0
    return capsys.readouterr().out


@pytest.fixture(scope="module")
def described():
    """describe of UR5 and PUMA 560 (cut) and UR5 --full, run once."""
    capture = pytest.MonkeyPatch()
    import io
    import sys

    outs = {}
    for key, args in (("ur5", [UR5]), ("ur5_full", [UR5, "--full"]), ("puma", [PUMA])):
        buffer = io.StringIO()
        capture.setattr(sys, "stdout", buffer)
        try:
            assert main(["describe", *args]) == 0
        finally:
            capture.undo()
        outs[key] = buffer.getvalue()
    return outs


def test_long_joint_names_keep_the_table_aligned(tmp_path, capsys):
    text = PLANAR.read_text().replace("  - type: revolute\n    dh: {a: l1",
                                      f"  - name: {LONG}\n    type: revolute\n    dh: {{a: l1", 1)
    robot = tmp_path / "longname.yaml"
    robot.write_text(text)
    lines = _describe(capsys, str(robot)).splitlines()
    head = next(i for i, line in enumerate(lines) if line.lstrip().startswith("i joint"))
    table = lines[head:head + 3]
    assert LONG in table[1] and "joint2" in table[2]
    # every column starts where its heading does
    for word in ("type", "a_i", "alpha_i", "d_i", "theta_i"):
        end = table[0].index(word) + len(word)
        if word == "type":
            assert table[1][end - 4:end] == "revo" and table[2][end - 4:end] == "revo", table
        else:
            assert table[1][end - 1] != " " and table[2][end - 1] != " ", (word, table)
            assert table[1][end:end + 1] in ("", " ") and table[2][end:end + 1] in ("", " ")


def test_long_expressions_are_cut_and_full_prints_them_whole(described):
    cut, full = described["ur5"], described["ur5_full"]
    position = [line for line in cut.splitlines() if re.match(r"    r[xyz] = ", line)]
    assert len(position) == 3
    assert all(len(line) <= DESCRIBE_WIDTH for line in cut.splitlines() if " = " in line and "p[" not in line)
    assert all(line.endswith("...") for line in position[:2])
    assert "--full prints them whole" in cut
    whole = [line for line in full.splitlines() if re.match(r"    r[xyz] = ", line)]
    assert all(len(w) > DESCRIBE_WIDTH for w in whole[:2])
    for short, long in zip(position, whole):
        assert long.startswith(short[:-3])
    assert "--full prints them whole" not in full


def _reported(text: str) -> list[tuple[np.ndarray, tuple[int, ...]]]:
    found = []
    for line in text.splitlines():
        match = re.match(r"    q = \[([^\]]+)\]  w \S+, s_min/s_max \S+: (.+)$", line)
        if match:
            q = np.array([float(v) for v in match.group(1).split(",")])
            joints = () if match.group(2) == "several" else tuple(int(j[1:]) - 1 for j in match.group(2).split(", "))
            found.append((q, joints))
    return found


def _pinocchio_ratio(robot: str):
    """q -> sigma_min / sigma_max of Pinocchio's tool Jacobian (6 x n, world-aligned)."""
    model = oracle.build_pinocchio_model(robot)
    frame = model.addFrame(pin.Frame("tool", model.njoints - 1, 0, oracle.tool_placement(robot),
                                     pin.FrameType.OP_FRAME))
    data = model.createData()

    def ratio(q: np.ndarray) -> float:
        jac = pin.computeFrameJacobian(model, data, np.asarray(q, float), frame, pin.LOCAL_WORLD_ALIGNED)
        sigma = np.linalg.svd(jac, compute_uv=False)
        return float(sigma[-1] / sigma[0])

    return ratio


def _near(value: float, targets: list[float], tol: float) -> bool:
    return any(abs(math.remainder(value - t, 2 * math.pi)) < tol for t in targets)


@pytest.mark.parametrize(("key", "robot"), [("ur5", UR5), ("puma", PUMA)])
def test_reported_singularities_are_singular_for_pinocchio(described, key, robot):
    found = _reported(described[key])
    assert len(found) >= 3
    ratio = _pinocchio_ratio(robot)
    regular = ratio(np.full(len(found[0][0]), 0.3))
    assert regular > 1e-3
    for q, _ in found:
        # 4 decimals printed: sigma_min moves by at most about 1e-4 of sigma_max
        assert ratio(q) < 1e-3 * regular, (q, ratio(q))


def test_known_singularities_are_found(described):
    ur5 = _reported(described["ur5"])
    assert any(j == (4,) and _near(q[4], [0.0, math.pi], 1e-3) for q, j in ur5), ur5
    assert any(j == (2,) and _near(q[2], [0.0, math.pi], 1e-3) for q, j in ur5), ur5
    puma = _reported(described["puma"])
    elbow = math.atan2(0.4331, -0.0203)  # d4, a3 of robots/puma560.yaml
    assert any(j == (4,) and _near(q[4], [0.0, math.pi], 1e-3) for q, j in puma), puma
    assert any(j == (2,) and _near(q[2], [elbow, elbow - math.pi], 1e-3) for q, j in puma), puma


def test_planar2r_numeric_search_finds_q2_zero_and_pi():
    """The numeric search on a robot whose det J is known (l1 l2 sin q2)."""
    desc = load_description(PLANAR)
    model = derive_model(desc)
    numeric = NumericModel(model)
    p = numeric.default_p()
    found = find_singularities(lambda q: numeric.evaluate("jacobian", q=q, p=p)[[0, 1]],
                               [j.limits.lower for j in desc.joints], [j.limits.upper for j in desc.joints],
                               [True, True], samples=400, starts=12)
    assert found and all(s.joints == (1,) for s in found)
    assert all(abs(math.sin(s.q[1])) < 1e-6 for s in found)
    values = {round(abs(s.q[1]), 3) for s in found}
    assert values == {0.0, round(math.pi, 3)}
    # the same seed, the same answer
    again = find_singularities(lambda q: numeric.evaluate("jacobian", q=q, p=p)[[0, 1]],
                               [j.limits.lower for j in desc.joints], [j.limits.upper for j in desc.joints],
                               [True, True], samples=400, starts=12)
    assert again == found
