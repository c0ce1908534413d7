"""``ik --all`` with numeric IK (PUMA 560, position only): distinct
solutions inside the joint limits, each reaching the target by Pinocchio's
forward kinematics of the DH rows written out here; a target beyond the
arm's reach is ``unreachable`` with the exit status of the closed form's."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from generator.cli import main
from generator.derive.ik import DISTINCT_TOLERANCE, distinct_solutions, reach
from generator.describe.loader import load_description

ROOT = Path(__file__).resolve().parents[1]
PUMA = str(ROOT / "robots" / "puma560.yaml")
ENP = str(ROOT / "robots" / "enp3dof.yaml")

# robots/puma560.yaml, modified DH (a_{i-1}, alpha_{i-1}, d_i), theta_i = q_i; no tool offset
PUMA_ROWS = [(0.0, 0.0, 0.0), (0.0, -math.pi / 2, 0.2435), (0.4318, 0.0, -0.0934),
             (-0.0203, math.pi / 2, 0.4331), (0.0, -math.pi / 2, 0.0), (0.0, math.pi / 2, 0.0)]
PUMA_LIMITS = [(-2.7925, 2.7925), (-3.9270, 0.7854), (-0.7854, 3.9270), (-1.9199, 2.9671),
               (-1.7453, 1.7453), (-4.6426, 4.6426)]


def _pinocchio_puma() -> tuple[pin.Model, pin.Data]:
    """Each row Rx(alpha) Tx(a) Rz(q) Tz(d): a revolute-z joint placed at
    Rx(alpha) Tx(a), and Tz(d) folded into the next placement."""
    model = pin.Model()
    parent, carry = 0, np.zeros(3)
    for index, (a, alpha, d) in enumerate(PUMA_ROWS):
        rotation = pin.utils.rotate("x", alpha)
        placement = pin.SE3(rotation, carry + np.array([a, 0.0, 0.0]))
        parent = model.addJoint(parent, pin.JointModelRZ(), placement, f"j{index + 1}")
        carry = np.array([0.0, 0.0, d])  # the next placement (or the tool) starts after Tz(d)
    model.addFrame(pin.Frame("tool", parent, 0, pin.SE3(np.eye(3), carry), pin.FrameType.OP_FRAME))
    return model, model.createData()


def _pin_position(model: pin.Model, data: pin.Data, q) -> np.ndarray:
    pin.framesForwardKinematics(model, data, np.asarray(q, float))
    return data.oMf[model.getFrameId("tool")].translation.copy()


def _gap(a, b) -> float:
    return max(abs(math.remainder(x - y, 2 * math.pi)) for x, y in zip(a, b))


def _run(capsys, *args: str) -> tuple[int, dict]:
    code = main(list(args))
    out = capsys.readouterr().out
    return code, json.loads(out)


@pytest.fixture(scope="module")
def puma_all():
    capture = pytest.MonkeyPatch()
    import io
    import sys

    buffer = io.StringIO()
    capture.setattr(sys, "stdout", buffer)
    try:
        code = main(["ik", PUMA, "--xyz", "-0.4,-0.1,0.3", "--all", "--json"])
    finally:
        capture.undo()
    return code, json.loads(buffer.getvalue())


def test_the_oracle_is_the_puma_of_the_robot_file(capsys):
    """Pinocchio's FK from the rows above equals eval's position (a check of the oracle itself)."""
    model, data = _pinocchio_puma()
    q = [0.3, -0.7, 1.1, -0.4, 0.9, 0.2]
    code, out = _run(capsys, "eval", PUMA, "position", "--q", ",".join(map(str, q)), "--json")
    assert code == 0
    assert np.allclose(np.ravel(out["value"]), _pin_position(model, data, q), atol=1e-12)


def test_all_numeric_solutions_are_distinct_within_limits_and_reach_the_target(puma_all):
    code, out = puma_all
    assert code == 0 and out["status"] == "ok"
    solutions = [s["q"] for s in out["solutions"]]
    assert len(solutions) >= 3
    model, data = _pinocchio_puma()
    target = np.array([-0.4, -0.1, 0.3])
    for q in solutions:
        assert all(lo - 1e-9 <= v <= hi + 1e-9 for v, (lo, hi) in zip(q, PUMA_LIMITS)), q
        # wrapped: in (-pi, pi] unless the limits keep it outside
        assert all(-math.pi < v <= math.pi or not lo <= math.remainder(v, 2 * math.pi) <= hi
                   for v, (lo, hi) in zip(q, PUMA_LIMITS)), q
        assert np.linalg.norm(_pin_position(model, data, q) - target) < 1e-9
    for i, a in enumerate(solutions):
        for b in solutions[i + 1:]:
            assert _gap(a, b) > DISTINCT_TOLERANCE, (a, b)


def test_duplicates_up_to_two_pi_are_merged():
    desc = load_description(PUMA)
    q = [0.5, -1.0, 1.0, 0.2, 0.3, 0.4]
    shifted = [v + 2 * math.pi * k for v, k in zip(q, (1, 0, -1, 1, 0, -1))]
    close = [v + 1e-9 for v in q]
    other = [0.5, -1.0, 1.0, 0.2, 0.3, 0.4 + 1e-3]
    outside = [0.5, -1.0, 1.0, 0.2, 1.6 + 2 * math.pi, 0.4]  # q5 = 1.6 + 2 pi: wrapped to 1.6, inside
    kept = distinct_solutions(desc, [shifted, close, other, outside, q])
    assert len(kept) == 3
    assert np.allclose(kept[0], q) and np.allclose(kept[1], other) and math.isclose(kept[2][4], 1.6)
    # a joint that cannot be wrapped into its limits drops the solution
    assert distinct_solutions(desc, [[0.5, -1.0, 1.0, 0.2, 2.0, 0.4]]) == []


def test_reach_bounds_every_tool_position():
    """The ball of `reach` holds Pinocchio's tool position at seeded states; its radius is
    the sum of the rows' sqrt(a^2 + d^2)."""
    desc = load_description(PUMA)
    centre, radius = reach(desc, desc.parameter_vector())
    assert np.allclose(centre, 0.0)
    assert math.isclose(radius, sum(math.hypot(a, d) for a, _, d in PUMA_ROWS), rel_tol=1e-12)
    model, data = _pinocchio_puma()
    rng = np.random.default_rng(3)
    farthest = max(np.linalg.norm(_pin_position(model, data, q))
                   for q in rng.uniform(-math.pi, math.pi, size=(2000, 6)))
    assert farthest <= radius and farthest > 0.75 * radius


@pytest.mark.parametrize("extra", [["--all"], []])
def test_a_target_beyond_the_reach_is_unreachable_like_the_closed_form(capsys, extra):
    code, out = _run(capsys, "ik", PUMA, "--xyz", "3,0,0", "--json", *extra)
    closed_code, closed = _run(capsys, "ik", ENP, "--xyz", "3,0,0", "--json", *extra)
    assert closed["status"] == "unreachable" and closed_code == 1
    assert (code, out["status"]) == (closed_code, closed["status"])
    assert out["solutions"] == [{"branch": "numeric", "status": "unreachable", "q": None}]
    assert out["method"] == "numeric (damped least squares)"
