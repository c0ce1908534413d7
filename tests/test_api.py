"""The Python API (``from generator import Robot``) over the compiled C.

Checked three ways: every method against the command line's ``eval`` (the
same numbers through another path: text options, state files, JSON) to
1e-12, single calls against batch calls exactly, and the dynamics and
kinematics against Pinocchio models built by the test oracle from the
robot files at 1e-10. ``simulate`` against the ``sim`` command's CSV.
"""

from __future__ import annotations

import contextlib
import io
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from generator import Robot, RobotError
from generator.cli import main

from .pinocchio_oracle import build_pinocchio_model, joint_coulomb, joint_viscous, tool_pose

ROOT = Path(__file__).resolve().parents[1]
ENP = ROOT / "robots" / "enp3dof.yaml"
PUMA = ROOT / "robots" / "puma560.yaml"
PID = ROOT / "scenarios" / "thesis" / "pid_long_free_fast.yaml"


@pytest.fixture(scope="module")
def enp() -> Robot:
    return Robot.load(ENP)


@pytest.fixture(scope="module")
def puma() -> Robot:
    return Robot.load(PUMA)


def _states(robot: Robot, count: int, seed: int) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    n = robot.dof
    return {"q": rng.uniform(-np.pi, np.pi, (count, n)), "dq": rng.uniform(-2, 2, (count, n)),
            "ddq": rng.uniform(-3, 3, (count, n)), "tau": rng.uniform(-5, 5, (count, n))}


def _arguments(robot: Robot, name: str, states: dict[str, np.ndarray]) -> list[np.ndarray]:
    from generator.derive.quantities import QUANTITY_BY_NAME

    return [states[k] for k in QUANTITY_BY_NAME[name].inputs if k != "p"]


def _cli_json(*argv: str) -> object:
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(list(argv)) == 0
    return json.loads(out.getvalue())


@pytest.mark.parametrize("path", [ENP, PUMA], ids=["enp3dof", "puma560"])
def test_every_method_equals_the_command_line_eval(path, tmp_path):
    robot = Robot.load(path)
    states = _states(robot, 6, seed=3)
    states["tau"] *= 10  # the PUMA's gravity torques are larger
    assert len(robot.quantities) >= 20
    for name in robot.quantities:
        batch = getattr(robot, name)(*_arguments(robot, name, states))
        from generator.derive.quantities import QUANTITY_BY_NAME

        inputs = [k for k in QUANTITY_BY_NAME[name].inputs if k != "p"]
        header = [f"{k}{i + 1}" for k in inputs for i in range(robot.dof)]
        table = tmp_path / f"{name}.csv"
        rows = np.hstack([states[k] for k in inputs]) if inputs else np.zeros((6, 0))
        table.write_text(",".join(header) + "\n" + "\n".join(",".join(repr(float(v)) for v in r) for r in rows) + "\n")
        if not inputs:  # drive_constants: no state, one call
            reference = np.asarray(_cli_json("eval", str(path), name, "--json")["value"])
            assert np.allclose(np.asarray(batch), reference, rtol=1e-12, atol=1e-12), name
            continue
        got = _cli_json("eval", str(path), name, "--states", str(table), "--json")
        values = got["values"] if isinstance(got, dict) else got
        for k in range(6):
            reference = np.asarray(values[k], dtype=float)
            mine = np.asarray(batch[k])
            assert mine.size == reference.size, name
            scale = max(1.0, float(np.max(np.abs(reference))))
            assert np.max(np.abs(mine.reshape(reference.shape) - reference)) <= 1e-12 * scale, (name, k)
    # one state given as the options a user types, negative values and all
    q = "-0.5,0.2,0.1"
    reference = np.asarray(_cli_json("eval", str(ENP), "mass_matrix", "--q", q, "--json")["value"]) \
        if path == ENP else None
    if reference is not None:
        assert np.allclose(robot.mass_matrix([-0.5, 0.2, 0.1]), reference, rtol=1e-12, atol=1e-13)


def test_batch_calls_equal_single_calls_exactly(puma):
    states = _states(puma, 25, seed=4)
    for name in puma.quantities:
        arguments = _arguments(puma, name, states)
        if not arguments:
            continue
        batch = getattr(puma, name)(*arguments)
        assert batch.shape[0] == 25, name
        for k in (0, 11, 24):
            single = getattr(puma, name)(*(a[k] for a in arguments))
            assert np.array_equal(single, batch[k]), name


def test_shapes_follow_the_quantity(enp):
    q = [0.1, -0.4, 0.8]
    assert enp.mass_matrix(q).shape == (3, 3)
    assert enp.position(q).shape == (3,)
    assert enp.jacobian(q).shape == (6, 3)
    assert isinstance(enp.manipulability(q), np.floating)
    assert enp.mass_matrix(np.tile(q, (4, 1))).shape == (4, 3, 3)
    assert enp.position(np.tile(q, (4, 1))).shape == (4, 3)
    assert enp.manipulability(np.tile(q, (4, 1))).shape == (4,)
    # a single dq is shared by every q of the batch
    shared = enp.inverse_dynamics(np.tile(q, (4, 1)), [0.1, 0.2, 0.3], np.zeros((4, 3)))
    assert np.array_equal(shared[2], enp.inverse_dynamics(q, [0.1, 0.2, 0.3], [0, 0, 0]))


def _rigid_tau(tau: np.ndarray, dq: np.ndarray, viscous: np.ndarray, coulomb) -> np.ndarray:
    """tau less the robot file's friction (viscous, then Coulomb by the sign of dq)."""
    plus = np.array([c[0] for c in coulomb])
    minus = np.array([c[1] for c in coulomb])
    return tau - viscous * dq - np.where(dq > 0, plus, np.where(dq < 0, -minus, 0.0))


@pytest.mark.parametrize("path", [ENP, PUMA], ids=["enp3dof", "puma560"])
def test_dynamics_batches_equal_pinocchio(path):
    robot = Robot.load(path)
    model = build_pinocchio_model(path)
    data = model.createData()
    viscous, coulomb = joint_viscous(path), joint_coulomb(path)
    states = _states(robot, 1000, seed=5)
    q, dq, ddq, tau = states["q"], states["dq"], states["ddq"], states["tau"] * 10
    fd = robot.forward_dynamics(q, dq, tau)
    m = robot.mass_matrix(q)
    tau_id = robot.inverse_dynamics(q, dq, ddq)
    worst = 0.0
    for k in range(1000):
        ref_fd = pin.aba(model, data, q[k], dq[k], _rigid_tau(tau[k], dq[k], viscous, coulomb))
        ref_m = pin.crba(model, data, q[k])
        ref_m = np.triu(ref_m) + np.triu(ref_m, 1).T
        ref_id = pin.rnea(model, data, q[k], dq[k], ddq[k]) + (tau_id[k] - _rigid_tau(tau_id[k], dq[k], viscous,
                                                                                       coulomb))
        for got, ref in ((fd[k], ref_fd), (m[k], ref_m), (tau_id[k], ref_id)):
            worst = max(worst, float(np.max(np.abs(got - ref))) / max(1.0, float(np.max(np.abs(ref)))))
    assert worst <= 1e-10, worst


def test_tool_pose_equals_pinocchio(puma):
    q = _states(puma, 50, seed=6)["q"]
    poses = puma.tool_pose(q)
    for k in range(50):
        assert np.allclose(poses[k], tool_pose(PUMA, q[k]), rtol=0, atol=1e-12)


def test_parameters_as_a_mapping_or_a_vector(enp):
    q, dq, ddq = [0.3, -0.2, 0.9], [0.4, -0.1, 0.2], [1.0, -2.0, 0.5]
    vector = enp.parameters().copy()
    vector[enp.parameter_names.index("m3")] = 0.7
    by_name = enp.inverse_dynamics(q, dq, ddq, p={"m3": 0.7})
    assert np.array_equal(by_name, enp.inverse_dynamics(q, dq, ddq, p=vector))
    assert not np.allclose(by_name, enp.inverse_dynamics(q, dq, ddq))
    model = build_pinocchio_model(ENP, {"m3": 0.7})
    viscous = joint_viscous(ENP, {"m3": 0.7})
    reference = pin.rnea(model, model.createData(), np.array(q), np.array(dq), np.array(ddq)) + viscous * dq
    assert np.allclose(by_name, reference, rtol=1e-12, atol=1e-12)
    # one parameter vector per state
    table = np.tile(enp.parameters(), (3, 1))
    table[1, enp.parameter_names.index("m3")] = 0.7
    rows = enp.inverse_dynamics(np.tile(q, (3, 1)), dq, ddq, p=table)
    assert np.array_equal(rows[1], by_name) and np.array_equal(rows[0], enp.inverse_dynamics(q, dq, ddq))


@pytest.mark.parametrize("call, message", [
    (lambda r: r.mass_matrix([0.1, 0.2]), r"mass_matrix: q must have shape \(3,\) or \(N, 3\), got \(2,\)"),
    (lambda r: r.mass_matrix(np.zeros((2, 2, 3))), r"got \(2, 2, 3\)"),
    (lambda r: r.forward_dynamics([0.1, np.nan, 0.3], [0, 0, 0], [0, 0, 0]), r"q\[1\] is nan, not finite"),
    (lambda r: r.forward_dynamics(np.zeros((4, 3)), [[0, 0, np.inf]] * 4, np.zeros((4, 3))),
     r"dq\[2\] is inf, not finite at state 0"),
    (lambda r: r.forward_dynamics(np.zeros((5, 3)), np.zeros((4, 3)), [0, 0, 0]), r"dq has 4 states, another input 5"),
    (lambda r: r.mass_matrix([0, 0, 0], p={"mass3": 1.0}), r"enp3dof has no parameter 'mass3'"),
    (lambda r: r.mass_matrix([0, 0, 0], p=[1.0, 2.0]), r"p: expected 22 values"),
    (lambda r: r.mass_matrix([0, 0, 0], p={"m3": float("nan")}), r"p: m3 is nan, not finite"),
    (lambda r: r.inverse_dynamics([0, 0, 0], [0, 0, 0]), r"takes q, dq, ddq \(3 arrays\), got 2"),
    (lambda r: r.forward_dynamics(np.zeros((3, 3)), np.zeros((3, 3)), np.zeros((3, 3)),
                                  p=np.tile(r.parameters({"m1": -50.0, "m2": -50.0, "m3": -50.0,
                                                          "Jm": -1.0}), (3, 1))),
     r"forward_dynamics: not positive at state 0"),
    (lambda r: r.ik([1.0, 2.0]), r"target: expected 3 values"),
    (lambda r: r.mass_matrix(["a", "b", "c"]), r"mass_matrix: q is not an array of numbers"),
    (lambda r: r.mass_matrix([0, 0, 0], p={"m3": "heavy"}), r"p: m3 is 'heavy', not a number"),
    (lambda r: r.forward_dynamics([0, 0, 0], [0, 0, 0], [0, 0, 0], p={"m1": -50.0, "m2": -50.0, "m3": -50.0,
                                                                      "Jm": -1.0}),
     r"forward_dynamics: not positive$"),
])
def test_bad_calls_raise_one_line_errors(enp, call, message):
    with pytest.raises(RobotError, match=message) as caught:
        call(enp)
    assert "\n" not in str(caught.value)


def test_inverse_kinematics_reaches_the_target(enp, puma):
    target = np.array([0.2, 0.4, 0.7])
    for branch in range(4):
        result = enp.ik(target, branch=branch)
        assert result.status == "ok" and result.method == "closed_form"
        assert np.allclose(tool_pose(ENP, result.q)[:3, 3], target, atol=1e-10)
    assert enp.ik([3.0, 0.0, 0.0], branch=0).status == "unreachable"
    assert enp.ik([3.0, 0.0, 0.0], branch=0).q is None
    goal = tool_pose(PUMA, [0.3, -0.5, 0.4, 0.2, 0.6, -0.1])
    numeric = puma.ik(goal[:3, 3], q0=[0.2, -0.4, 0.3, 0.0, 0.5, 0.0])
    assert numeric.ok and numeric.residual <= 1e-10
    assert np.allclose(tool_pose(PUMA, numeric.q)[:3, 3], goal[:3, 3], atol=1e-10)
    pose = puma.ik_pose(goal, q0=[0.2, -0.4, 0.3, 0.1, 0.5, 0.0])
    assert pose.ok and np.allclose(tool_pose(PUMA, pose.q), goal, atol=1e-9)


def test_simulate_returns_the_harness_log_as_arrays(enp, tmp_path):
    log = enp.simulate(PID)
    assert log.summary["completed"] is True
    out = tmp_path / "sim"
    assert main(["sim", str(PID), "--out", str(out), "--no-plots"]) == 0
    text = (out / "log.csv").read_text().splitlines()
    header = text[0].split(",")
    table = np.array([[float(v) for v in line.split(",")] for line in text[1:]])
    assert list(log.columns) == header
    assert log.q.shape == (table.shape[0], 3)
    for k, name in enumerate(header):  # the CSV holds 9 or 12 significant digits
        assert np.allclose(log[name], table[:, k], rtol=1e-8, atol=1e-12), name
    summary = json.loads((out / "summary.json").read_text())
    for key in ("completed", "steps", "simulated_s", "gains", "controller"):
        assert log.summary[key] == summary[key], key
    for mine, theirs in zip(log.summary["joints"], summary["joints"]):  # from unrounded doubles, and the CSV
        for key, value in theirs.items():
            assert mine[key] == pytest.approx(value, rel=1e-8, abs=1e-10), key  # differences of 12-digit numbers


def test_simulate_refuses_another_robots_scenario(puma):
    with pytest.raises(RobotError, match="the scenario is for robot 'enp3dof', not 'puma560'"):
        puma.simulate(PID)


def test_importing_generator_does_not_load_sympy():
    code = "import sys, generator; assert 'sympy' not in sys.modules; from generator import Robot; print(Robot)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stderr


def test_a_batch_split_over_threads_equals_one_loop():
    one, two = Robot.load(PUMA, threads=1), Robot.load(PUMA, threads=2)
    states = _states(one, 5001, seed=8)  # an odd count: the slices differ in size
    q, dq, tau = states["q"], states["dq"], states["tau"] * 10
    assert np.array_equal(one.forward_dynamics(q, dq, tau), two.forward_dynamics(q, dq, tau))
    assert np.array_equal(one.jacobian(q), two.jacobian(q))
    bad = q.copy()
    masses = {"m2": -80.0, "m3": -80.0}
    table = np.tile(one.parameters(), (5001, 1))
    table[4000] = one.parameters(masses)  # one state in the second slice fails
    with pytest.raises(RobotError, match="at state 4000"):
        two.forward_dynamics(bad, dq, tau, p=table)
