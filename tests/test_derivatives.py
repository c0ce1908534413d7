"""The analytical derivative kernels of the generated C against Pinocchio
and against finite differences of our own C.

* ``inverse_dynamics_derivatives`` = [d tau / d q, d tau / d dq] against
  ``pinocchio.computeRNEADerivatives`` with the robot file's viscous
  friction added on the oracle side (Pinocchio has no friction; the rotor
  inertia Gr^2 Ma is its ``armature``), 1000 seeded states, 1e-9 of the
  magnitude;
* ``forward_dynamics_derivatives`` = [d ddq / d q, d ddq / d dq, M^-1]
  against ``pinocchio.computeABADerivatives`` at tau minus our friction;
* ``jacobian_derivatives`` against Pinocchio's Jacobian time variation at
  the unit velocities e_k (d J / dt at dq = e_k is d J / d q_k), and
  ``jacobian_dot_dq`` against that time variation at dq, times dq;
* the friction parts (viscous and Coulomb, which Pinocchio lacks) against
  central differences of our own C inverse and forward dynamics;
* the CasADi export's derivatives against the C.

The oracle's model is tests/pinocchio_oracle.py (built from the robot
file's raw rows, no generator code). The Panda (benchmarks/robots) has no
generated folder: its kernels are built once into the test session's cache.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from generator.describe import load_description
from generator.native.models import kernel_source

from .ckernels import CompiledModel
from .pinocchio_oracle import build_pinocchio_model, joint_viscous, tool_placement

ROOT = Path(__file__).resolve().parents[1]
PATHS = {"enp3dof": ROOT / "robots" / "enp3dof.yaml", "puma560": ROOT / "robots" / "puma560.yaml",
         "panda": ROOT / "benchmarks" / "robots" / "panda.yaml"}
STATES = 1000
TOL = 1e-9


def _one_worker(name: str, *marks: pytest.MarkDecorator):
    return pytest.param(name, marks=[pytest.mark.xdist_group(f"derivatives-{name}"), *marks], id=name)


# the Panda has no committed C: its kernels are derived, checked and built in the test session (2 min)
ROBOT_PARAMS = [_one_worker("enp3dof"), _one_worker("puma560"), _one_worker("panda", pytest.mark.slow)]


class Arm:
    """One robot: its compiled C kernels and its Pinocchio oracle."""

    def __init__(self, name: str, build: Path) -> None:
        path = PATHS[name]
        self.desc = load_description(path)
        self.n = self.desc.dof
        folder = kernel_source(self.desc).folder
        self.c = CompiledModel(name, build, self.n, self.desc.parameter_vector(), folder=folder)
        self.model = build_pinocchio_model(path)
        self.tool = self.model.addFrame(pin.Frame("tool", self.model.njoints - 1, tool_placement(path),
                                                  pin.FrameType.OP_FRAME))
        self.data = self.model.createData()
        self.viscous = joint_viscous(path)

    def states(self, seed: int, count: int = STATES):
        rng = np.random.default_rng(seed)
        lower = np.array([max(j.limits.lower, -np.pi) for j in self.desc.joints])
        upper = np.array([min(j.limits.upper, np.pi) for j in self.desc.joints])
        for _ in range(count):
            yield (rng.uniform(lower, upper), rng.uniform(-2, 2, self.n), rng.uniform(-3, 3, self.n),
                   rng.uniform(-5, 5, self.n))


@pytest.fixture(scope="module")
def arms(tmp_path_factory):
    built: dict[str, Arm] = {}

    def get(name: str) -> Arm:
        if name not in built:
            built[name] = Arm(name, tmp_path_factory.mktemp(f"deriv_{name}"))
        return built[name]

    return get


def _relative_error(got: np.ndarray, ref: np.ndarray) -> float:
    return float(np.max(np.abs(got - ref))) / max(1.0, float(np.max(np.abs(ref))))


@pytest.mark.parametrize("name", ROBOT_PARAMS)
def test_inverse_dynamics_derivatives_equal_pinocchio(arms, name):
    arm = arms(name)
    worst = 0.0
    for q, dq, ddq, _ in arm.states(seed=1):
        got = arm.c.evaluate("inverse_dynamics_derivatives", q=q, dq=dq, ddq=ddq)
        d_q, d_v, _ = pin.computeRNEADerivatives(arm.model, arm.data, q, dq, ddq)
        ref = np.hstack([d_q, d_v + np.diag(arm.viscous)])
        worst = max(worst, _relative_error(got, ref))
    assert worst <= TOL, f"{name}: {worst:.2e}"


@pytest.mark.parametrize("name", ROBOT_PARAMS)
def test_forward_dynamics_derivatives_equal_pinocchio(arms, name):
    arm = arms(name)
    worst = 0.0
    for q, dq, _, tau in arm.states(seed=2):
        got = arm.c.evaluate("forward_dynamics_derivatives", q=q, dq=dq, tau=tau)
        ddq = arm.c.evaluate("forward_dynamics", q=q, dq=dq, tau=tau).ravel()
        rigid_tau = pin.rnea(arm.model, arm.data, q, dq, ddq)  # tau less our friction
        d_q, d_v, inverse = pin.computeABADerivatives(arm.model, arm.data, q, dq, rigid_tau)
        inverse = np.triu(inverse) + np.triu(inverse, 1).T
        ref = np.hstack([d_q, d_v - inverse @ np.diag(arm.viscous), inverse])
        worst = max(worst, _relative_error(got, ref))
    assert worst <= TOL, f"{name}: {worst:.2e}"


@pytest.mark.parametrize("name", ROBOT_PARAMS)
def test_jacobian_derivatives_equal_pinocchio_time_variation(arms, name):
    arm = arms(name)
    worst = 0.0
    for q, _, _, _ in arm.states(seed=3, count=200):
        got = arm.c.evaluate("jacobian_derivatives", q=q)
        blocks = []
        for unit in np.eye(arm.n):
            pin.computeJointJacobiansTimeVariation(arm.model, arm.data, q, unit)
            pin.updateFramePlacements(arm.model, arm.data)
            blocks.append(pin.getFrameJacobianTimeVariation(arm.model, arm.data, arm.tool,
                                                            pin.LOCAL_WORLD_ALIGNED))
        worst = max(worst, _relative_error(got, np.hstack(blocks)))
    assert worst <= TOL, f"{name}: {worst:.2e}"


@pytest.mark.parametrize("name", ROBOT_PARAMS)
def test_jacobian_dot_dq_equals_pinocchio_time_variation(arms, name):
    """J-dot dq (one forward-mode pass along dq, generator.derive.derivatives) is Pinocchio's
    Jacobian time variation at (q, dq) times dq, in the world-aligned frame at the tool."""
    arm = arms(name)
    worst = 0.0
    for q, dq, _, _ in arm.states(seed=5, count=200):
        got = arm.c.evaluate("jacobian_dot_dq", q=q, dq=dq)
        pin.computeJointJacobiansTimeVariation(arm.model, arm.data, q, dq)
        pin.updateFramePlacements(arm.model, arm.data)
        expected = pin.getFrameJacobianTimeVariation(arm.model, arm.data, arm.tool, pin.LOCAL_WORLD_ALIGNED) @ dq
        worst = max(worst, _relative_error(got[:, 0], expected))
    assert worst <= TOL, f"{name}: {worst:.2e}"


def _central(f, x: np.ndarray, h: float) -> np.ndarray:
    """Central differences of f at x, one column per entry of x."""
    return np.column_stack([(f(x + h * e) - f(x - h * e)) / (2 * h) for e in np.eye(x.size)])


@pytest.mark.parametrize("name", [_one_worker("puma560")])
def test_friction_parts_equal_central_differences_of_our_c(arms, name):
    """The puma560 has Coulomb friction and rotor damping (which Pinocchio
    lacks): d tau / d dq and d ddq / d dq against central differences of our
    own C inverse and forward dynamics; dq stays away from 0 by more than h,
    so the Coulomb sign does not switch inside a difference."""
    arm = arms(name)
    h = 1e-6
    for q, dq, ddq, tau in arm.states(seed=4, count=50):
        dq = np.where(np.abs(dq) < 0.1, 0.1 * np.sign(dq) + (dq == 0) * 0.1, dq)
        ours = arm.c.evaluate("inverse_dynamics_derivatives", q=q, dq=dq, ddq=ddq)
        tau_of = lambda v, x: arm.c.evaluate("inverse_dynamics", **{"q": q, "dq": dq, "ddq": ddq, v: x}).ravel()  # noqa: E731
        fd = np.hstack([_central(lambda x: tau_of("q", x), q, h), _central(lambda x: tau_of("dq", x), dq, h)])
        assert _relative_error(ours, fd) <= 1e-7
        ours = arm.c.evaluate("forward_dynamics_derivatives", q=q, dq=dq, tau=tau)
        ddq_of = lambda v, x: arm.c.evaluate("forward_dynamics", **{"q": q, "dq": dq, "tau": tau, v: x}).ravel()  # noqa: E731
        fd = np.hstack([_central(lambda x: ddq_of(v, x), {"q": q, "dq": dq, "tau": tau}[v], h)
                        for v in ("q", "dq", "tau")])
        assert _relative_error(ours, fd) <= 1e-7
    assert np.any(arm.viscous > 0)


@pytest.mark.slow  # the CasADi export needs both formulations derived (about 30 s a robot)
@pytest.mark.parametrize("name", [_one_worker("enp3dof"), _one_worker("puma560")])
def test_casadi_derivatives_equal_the_c(arms, name):
    from generator.derive.model import derive_model
    from generator.export.casadi import casadi_functions

    arm = arms(name)
    functions = casadi_functions(derive_model(arm.desc))
    p = arm.desc.parameter_vector()
    for q, dq, ddq, tau in arm.states(seed=5, count=20):
        values = {"q": q, "dq": dq, "ddq": ddq, "tau": tau, "p": p}
        for quantity in ("jacobian_derivatives", "inverse_dynamics_derivatives", "forward_dynamics_derivatives"):
            function = functions[quantity]
            got = np.array(function(*[values[i] for i in function.name_in()]), dtype=float)
            ref = arm.c.evaluate(quantity, q=q, dq=dq, ddq=ddq, tau=tau)
            assert _relative_error(got, ref) <= 1e-12, quantity


@pytest.mark.parametrize("name", [_one_worker("puma560")])
def test_forward_dynamics_derivatives_status(arms, name):
    """Non-finite input: BAD_INPUT (6) and a zero output, as forward_dynamics."""
    import ctypes

    arm = arms(name)
    n = arm.n
    vec = lambda v: (ctypes.c_double * len(v))(*v)  # noqa: E731
    out = (ctypes.c_double * (3 * n * n))(*([1.0] * (3 * n * n)))
    q = [0.1] * n
    q[1] = float("nan")
    status = arm.c.call("forward_dynamics_derivatives", vec(q), vec([0.0] * n), vec([0.0] * n),
                        vec(arm.c.default_p), out)
    assert status == 6 and not any(out)
