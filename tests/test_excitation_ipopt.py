"""Exciting trajectories by CasADi and IPOPT (issue 13) on the thesis arm:
the objective and its exact gradient against NumPy and central differences
written here, the optimum against random feasible series, inside the limits
on a grid 50 times finer than the stack's, the tool above a floor by
Pinocchio's forward kinematics of the oracle model, the seed, and the
command's bad input."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from generator.derive.dynamics.regressor import derive_regressor
from generator.derive.model import NumericModel, derive_model
from generator.derive.numeric import lambdify_matrix
from generator.describe import load_description
from generator.identify import excitation as ex
from generator.identify import excitation_casadi as ec
from generator.identify.base import Symbols, base_parameters

from .pinocchio_oracle import build_pinocchio_model, tool_placement

ROOT = Path(__file__).resolve().parents[1]
ROBOT = ROOT / "robots" / "enp3dof.yaml"

pytestmark = pytest.mark.xdist_group("excitation_ipopt")


@pytest.fixture(scope="module")
def arm():
    model = derive_model(load_description(ROBOT))
    reg = derive_regressor(model.desc, model.kin)
    symbols = Symbols(model.q, model.dq, model.ddq, model.p)
    y_of = lambdify_matrix([model.q, model.dq, model.ddq, model.p], reg.matrix)
    p = NumericModel(model).default_p()
    base = base_parameters(reg, y_of, p, symbols)
    joints = model.desc.joints
    limits = ex.limits_of([max(j.limits.lower, -np.pi) for j in joints], [min(j.limits.upper, np.pi) for j in joints],
                          [1.5] * 3, [8.0] * 3)
    fns = ec.casadi_regressor(reg.matrix, base, symbols, model.kin.position)
    return base, y_of, p, limits, fns


def _pinocchio_heights(tr: ex.FourierTrajectory, count: int) -> np.ndarray:
    """The tool's z over one period at ``count`` times, by Pinocchio."""
    model = build_pinocchio_model(ROBOT)
    frame = model.addFrame(pin.Frame("tool", model.njoints - 1, tool_placement(ROBOT), pin.FrameType.OP_FRAME))
    data = model.createData()
    q, _, _ = tr.evaluate(np.arange(count) * tr.period / count)
    heights = []
    for row in q:
        pin.framesForwardKinematics(model, data, row)
        heights.append(data.oMf[frame].translation[2])
    return np.array(heights)


def _numpy_objective(base, y_of, p, x, n, harmonics, period, samples, order):
    """(log tr(A^k) + log tr(A^-k)) / k from the eigenvalues of A = W^T W."""
    tr = ex._unpack(x, n, harmonics, period)
    q, dq, ddq = tr.evaluate(np.arange(samples) * period / samples)
    w = np.vstack([base.columns(y_of(q[k], dq[k], ddq[k], p)) for k in range(samples)])
    eig = np.linalg.eigvalsh(w.T @ w)
    scale = eig.max()  # in units of the largest: no overflow at high orders
    return (np.log(np.sum((eig / scale) ** order)) + np.log(np.sum((scale / eig) ** order))) / order, w


def test_objective_and_its_gradient_against_numpy_and_central_differences(arm):
    """The CasADi objective equals the eigenvalue form at a random series
    (1e-10), lies within its bound of 2 log cond, and its exact gradient
    equals central differences of the NumPy one (relative 1e-6)."""
    base, y_of, p, limits, fns = arm
    harmonics, period, samples = 2, 5.0, 24
    objective = ec.objective_function(fns, p, 3, harmonics, period, samples, ec.ORDER)
    gradient = objective.factory("grad", ["x"], ["grad:f:x"])
    x = ex._pack(ex.random_feasible(limits, harmonics, period, np.random.default_rng(3), samples))
    expected, w = _numpy_objective(base, y_of, p, x, 3, harmonics, period, samples, ec.ORDER)
    assert float(objective(x)) == pytest.approx(expected, rel=1e-10)
    log_cond = 2.0 * np.log(np.linalg.cond(w))
    assert log_cond <= expected <= log_cond + 2.0 * np.log(base.count) / ec.ORDER + 1e-9
    h = 1e-5
    central = np.array([(_numpy_objective(base, y_of, p, x + h * e, 3, harmonics, period, samples, ec.ORDER)[0]
                         - _numpy_objective(base, y_of, p, x - h * e, 3, harmonics, period, samples, ec.ORDER)[0])
                        / (2 * h) for e in np.eye(len(x))])
    exact = np.asarray(gradient(x)).ravel()
    assert np.max(np.abs(exact - central)) <= 1e-6 * np.max(np.abs(central)), (exact, central)


@pytest.fixture(scope="module")
def optimum(arm):
    base, y_of, p, limits, fns = arm
    return ec.optimise_excitation_ipopt(base, y_of, p, limits, fns, harmonics=4, period=10.0, samples=60, seed=0,
                                        iterations=40, rest_start=True)


def test_ipopt_excitation_beats_random_ones_within_the_limits(arm, optimum):
    """4 harmonics, T = 10 s, 60 samples, 40 iterations: cond of the stack is
    below a third of the median of 10 random feasible series (seeded); every
    bound holds at 3000 times per period and the series starts at rest."""
    base, y_of, p, limits, _ = arm
    rng = np.random.default_rng(5)
    random = [ex.stacked_condition(base, y_of, p, ex.random_feasible(limits, 4, 10.0, rng, 60, True), 60)
              for _ in range(10)]
    assert optimum.condition < float(np.median(random)) / 3.0, (optimum.condition, random)
    assert np.min(ex.constraint_margins(optimum.trajectory, limits, 3000)) >= 0.0
    assert np.max(np.abs(ex.rest_residuals(optimum.trajectory))) < 1e-12
    assert optimum.condition == pytest.approx(ex.stacked_condition(base, y_of, p, optimum.trajectory, 60), rel=1e-12)


def test_floor_holds_on_a_fine_grid_by_pinocchio(arm, optimum):
    """A floor the unconstrained optimum and the random start dip below: the
    optimised series keeps the tool above it at 3000 times per period
    (Pinocchio's forward kinematics), within the limits, and still beats the
    random median."""
    base, y_of, p, limits, fns = arm
    floor = 0.3
    start = ex.random_feasible(limits, 4, 10.0, np.random.default_rng(0), 60, True)
    assert np.min(_pinocchio_heights(start, 3000)) < floor
    assert np.min(_pinocchio_heights(optimum.trajectory, 3000)) < floor
    best = ec.optimise_excitation_ipopt(base, y_of, p, limits, fns, harmonics=4, period=10.0, samples=60, seed=0,
                                        iterations=40, rest_start=True, floor=floor)
    heights = _pinocchio_heights(best.trajectory, 3000)
    assert np.min(heights) >= floor, np.min(heights)
    assert np.min(ex.constraint_margins(best.trajectory, limits, 3000)) >= 0.0
    rng = np.random.default_rng(5)
    random = [ex.stacked_condition(base, y_of, p, ec.random_above_floor(fns, p, limits, 4, 10.0, rng, 60, True,
                                                                        floor), 60) for _ in range(3)]
    assert best.condition < float(np.median(random)) / 2.0, (best.condition, random)


def test_ipopt_excitation_is_reproducible_with_its_seed(arm):
    base, y_of, p, limits, fns = arm
    runs = [ec.optimise_excitation_ipopt(base, y_of, p, limits, fns, harmonics=2, period=5.0, samples=30, seed=9,
                                         iterations=5, rest_start=True) for _ in range(2)]
    assert runs[0].condition == runs[1].condition
    assert np.array_equal(runs[0].trajectory.a, runs[1].trajectory.a)
    assert np.array_equal(runs[0].trajectory.b, runs[1].trajectory.b)


def test_a_floor_out_of_reach_is_an_error(arm):
    base, y_of, p, limits, fns = arm
    with pytest.raises(ValueError, match="keeps the tool above the floor z >= 3 m"):
        ec.optimise_excitation_ipopt(base, y_of, p, limits, fns, harmonics=2, period=5.0, samples=30,
                                     iterations=5, rest_start=True, floor=3.0)


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "generator", "excitation", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=300)


@pytest.mark.parametrize(("robot", "args", "fragment"), [
    ("enp3dof", ["--floor", "0.2", "--solver", "slsqp"], "--floor: needs --solver ipopt"),
    ("planar2r", ["--floor", "0.2"], "task space (x, y) has no tool height z"),
    ("enp3dof", ["--solver", "newton"], "invalid choice: 'newton'"),
])
def test_excitation_command_bad_floor_and_solver(robot, args, fragment):
    done = _cli(str(ROOT / "robots" / f"{robot}.yaml"), "--velocity", "1", "--acceleration", "3", "--harmonics", "2",
                "--samples", "20", "--iterations", "3", *args)
    assert done.returncode == 2, done.stderr
    assert fragment in done.stderr and len(done.stderr.strip().splitlines()) == 1, done.stderr
