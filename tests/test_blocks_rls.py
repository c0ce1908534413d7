"""The recursive least-squares estimator of the generated C (<robot>_rls_*),
against an RLS written here with numpy on Pinocchio's numbers.

The regressor of a point mass is Pinocchio's: phi_j = RNEA of the oracle
model with 1 kg appended at point j of the last link, minus the RNEA of the
model without it; the nominal torque is the oracle's RNEA plus the robot
file's friction. The conditioning (one first-order low-pass on q, dq and tau,
the regression at the last sample's midpoint against the torque held over it)
and the vector RLS with bounded-trace forgetting are written here from the
formulas of the header, not from the C.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from . import pinocchio_oracle as oracle
from .blockhelpers import BAD_INPUT, BAD_TIMING, OK
from .cblocks import arr, dvec
from .ckernels import ROOT

ROBOT = "enp3dof"
PATH = ROOT / "robots" / f"{ROBOT}.yaml"
NOT_EXCITED = 20
TS = 1e-3


def point_mass_column(c: np.ndarray) -> np.ndarray:
    """The last link's standard parameters (m, mc, inertia about the joint frame's origin in the
    order xx, xy, xz, yy, yz, zz) of 1 kg at c, written here: c^T c I - c c^T."""
    inertia = float(c @ c) * np.eye(3) - np.outer(c, c)
    return np.array([1.0, *c, inertia[0, 0], inertia[0, 1], inertia[0, 2], inertia[1, 1], inertia[1, 2],
                     inertia[2, 2]])


class Oracle:
    """Pinocchio's torque of the nominal arm and of unit masses at given points of the last link."""

    def __init__(self, points: list[np.ndarray]):
        self.model = oracle.build_pinocchio_model(PATH)
        self.data = self.model.createData()
        self.loaded = []
        for c in points:
            model = oracle.build_pinocchio_model(PATH)
            model.appendBodyToJoint(model.njoints - 1, pin.Inertia(1.0, c, np.zeros((3, 3))), pin.SE3.Identity())
            self.loaded.append((model, model.createData()))

    def nominal(self, q, dq, ddq) -> np.ndarray:
        viscous = oracle.joint_viscous(PATH)
        return pin.rnea(self.model, self.data, q, dq, ddq).copy() + viscous * dq

    def phi(self, q, dq, ddq) -> np.ndarray:
        bare = pin.rnea(self.model, self.data, q, dq, ddq).copy()
        return np.column_stack([pin.rnea(m, d, q, dq, ddq) - bare for m, d in self.loaded])


def rls_params(b, count: int, basis: np.ndarray, lam: float, filter_a: float, p0: float = 4.0,
               trace_max: float | None = None):
    prm = b.new("rls_params")
    b.fn("rls_defaults")(prm)
    setattr(prm, "lambda", lam)
    prm.p0 = p0
    prm.trace_max = count * p0 if trace_max is None else trace_max
    prm.count = count
    flat = np.zeros(10 * b.macros["MAX_ADAPT"])
    flat[:10 * count] = basis.T.reshape(-1)
    prm.basis[:] = list(flat)
    prm.filter_a = filter_a
    prm.ts = TS
    return prm


def step(b, prm, st, q, dq, tau):
    theta = dvec(None, b.macros["MAX_ADAPT"])
    status = b.fn("rls_step")(prm, st, dvec(q), dvec(dq), dvec(tau), theta)
    return status, arr(theta)


class NumpyRls:
    """The estimator of the header, written here."""

    def __init__(self, oracle_: Oracle, count: int, lam: float, filter_a: float, p0: float, trace_max: float):
        self.o, self.lam, self.trace_max = oracle_, lam, trace_max
        self.alpha = 1.0 - math.exp(-filter_a * TS) if filter_a > 0 else 1.0
        self.theta, self.P = np.zeros(count), p0 * np.eye(count)
        self.samples, self.qf = 0, None

    def step(self, q, dq, tau) -> tuple[np.ndarray, bool]:
        if self.samples == 0:
            self.qf, self.dqf, self.samples = q.copy(), dq.copy(), 1
            return self.theta, False
        a = self.alpha
        qf, dqf = self.qf + a * (q - self.qf), self.dqf + a * (dq - self.dqf)
        tauf = tau.copy() if self.samples == 1 else self.tauf + a * (tau - self.tauf)
        qm, dqm, ddqm = (qf + self.qf) / 2, (dqf + self.dqf) / 2, (dqf - self.dqf) / TS
        phi = self.o.phi(qm, dqm, ddqm)
        y = tauf - self.o.nominal(qm, dqm, ddqm)
        gain = self.P @ phi.T @ np.linalg.inv(self.lam * np.eye(len(q)) + phi @ self.P @ phi.T)
        self.theta = self.theta + gain @ (y - phi @ self.theta)
        pn = self.P - gain @ phi @ self.P
        pn = (pn + pn.T) / 2
        forget = max(self.lam, np.trace(pn) / self.trace_max)
        self.P = pn / forget
        self.qf, self.dqf, self.tauf, self.samples = qf, dqf, tauf, 2
        return self.theta, forget > self.lam


@pytest.fixture(scope="module")
def tool_point():
    placement = oracle.tool_placement(PATH)
    assert np.allclose(placement.rotation, np.eye(3))
    return placement.translation.copy()


def test_default_basis_is_the_tool_point_mass(blocks, tool_point):
    """The defaults: lambda 0.995, one column, a unit mass at the tool (in the joint frame, which for
    this modified-DH arm is Pinocchio's joint frame), P0 = the adaptive bound squared."""
    b = blocks(ROBOT)
    prm = b.new("rls_params")
    b.fn("rls_defaults")(prm)
    assert getattr(prm, "lambda") == 0.995 and prm.count == 1 and prm.ts == TS
    np.testing.assert_allclose(arr(prm.basis)[:10], point_mass_column(tool_point), rtol=0, atol=1e-15)
    assert prm.p0 == pytest.approx((10 * 0.425) ** 2, rel=1e-12) and prm.trace_max == prm.p0


def test_rls_step_is_the_vector_rls_on_pinocchios_regressor(blocks, tool_point):
    """Two point masses (the tool and an offset point), filtered noisy signals: every estimate and
    status of the C equals the RLS written here, whose phi and y are Pinocchio's, to 1e-10."""
    b = blocks(ROBOT)
    points = [tool_point, tool_point + np.array([-0.03, 0.05, 0.02])]
    basis = np.column_stack([point_mass_column(c) for c in points])
    lam, filter_a, p0 = 0.97, 40.0, 4.0
    prm = rls_params(b, 2, basis, lam, filter_a, p0)
    st = b.new("rls_state")
    b.fn("rls_reset")(prm, st, dvec(np.zeros(10)))
    ref = NumpyRls(Oracle(points), 2, lam, filter_a, p0, 2 * p0)
    rng = np.random.default_rng(1301)
    truth = np.array([0.3, 0.2])
    for k in range(80):
        t = k * TS
        q = np.array([0.3 + 0.4 * math.sin(3 * t), 0.8 + 0.3 * math.sin(5 * t), -0.5 + 0.6 * math.cos(4 * t)])
        dq = np.array([1.2 * math.cos(3 * t), 1.5 * math.cos(5 * t), -2.4 * math.sin(4 * t)])
        ddq = np.array([-3.6 * math.sin(3 * t), -7.5 * math.sin(5 * t), -9.6 * math.cos(4 * t)])
        tau = ref.o.nominal(q, dq, ddq) + ref.o.phi(q, dq, ddq) @ truth + rng.normal(0, 0.05, 3)
        status, theta = step(b, prm, st, q, dq, tau)
        expected, held = ref.step(q, dq, tau)
        assert status == (NOT_EXCITED if held else OK), k
        np.testing.assert_allclose(theta[:2], expected, rtol=1e-10, atol=1e-10, err_msg=f"sample {k}")
        assert np.all(theta[2:] == 0.0)
    P = arr(st.P)[:4].reshape((2, 2), order="F")
    np.testing.assert_allclose(P, ref.P, rtol=1e-9, atol=1e-13)
    assert np.all(np.linalg.eigvalsh(P) > 0) and P[0, 1] == P[1, 0]


def test_a_step_in_the_payload_is_tracked_with_time_constant_ts_over_one_minus_lambda(blocks, tool_point):
    """The arm held still (phi = the gravity torque per kg, constant), exact torques, no filter: once P
    settles (phi P phi^T -> 1 - lambda), the error after a payload step decays by lambda per sample,
    a time constant of ts / (1 - lambda)."""
    b = blocks(ROBOT)
    o = Oracle([tool_point])
    lam = 0.99
    prm = rls_params(b, 1, point_mass_column(tool_point)[:, None], lam, 0.0, p0=18.0)
    st = b.new("rls_state")
    b.fn("rls_reset")(prm, st, dvec(np.zeros(10)))
    q, dq = np.array([0.2, 0.7, -0.4]), np.zeros(3)
    unloaded = o.nominal(q, dq, dq)
    loaded = unloaded + o.phi(q, dq, dq)[:, 0] * 0.5
    for _ in range(3000):
        status, theta = step(b, prm, st, q, dq, unloaded)
        assert status == OK
    assert abs(theta[0]) < 1e-9
    errors = []
    for _ in range(300):
        errors.append(step(b, prm, st, q, dq, loaded)[1][0] - 0.5)
    errors = np.array(errors)
    # P at its steady state, K phi = 1 - lambda: the error falls by lambda each sample
    np.testing.assert_allclose(errors[1:] / errors[:-1], lam, rtol=1e-6)
    tau_samples = round(1.0 / (1.0 - lam))  # 100 samples = 0.1 s at 1 ms
    assert errors[tau_samples - 1] / -0.5 == pytest.approx(lam ** tau_samples, rel=1e-6)
    assert lam ** tau_samples == pytest.approx(math.exp(-1), rel=0.01)


def test_covariance_is_bounded_without_excitation(blocks, tool_point):
    """No gravity and the arm at rest: phi = 0, nothing to learn. P grows by 1/lambda per sample until
    trace(P) meets trace_max, then the step says NOT_EXCITED and P stays there; the estimate holds."""
    b = blocks(ROBOT)
    prm = rls_params(b, 1, point_mass_column(tool_point)[:, None], 0.9, 0.0, p0=1.0, trace_max=2.0)
    prm.p[b.macros["P_G0"]] = 0.0
    st = b.new("rls_state")
    b.fn("rls_reset")(prm, st, dvec([0.3] + [0.0] * 9))
    q, zero = np.array([0.2, 0.7, -0.4]), np.zeros(3)
    statuses, traces = [], []
    for _ in range(12):
        status, theta = step(b, prm, st, q, zero, zero)
        statuses.append(status)
        traces.append(st.P[0])
        assert theta[0] == 0.3
    grow = math.ceil(math.log(2.0) / -math.log(0.9))  # samples until 1 / 0.9^k passes 2
    assert statuses[:grow] == [OK] * grow  # the first only starts the filters
    assert statuses[grow:] == [NOT_EXCITED] * (12 - grow)
    np.testing.assert_allclose(traces[1:grow], 0.9 ** -np.arange(1, grow), rtol=1e-14)
    assert traces[-1] == pytest.approx(2.0, rel=1e-14)


def test_bad_inputs_and_settings(blocks, tool_point):
    b = blocks(ROBOT)
    prm = rls_params(b, 1, point_mass_column(tool_point)[:, None], 0.99, 30.0)
    st = b.new("rls_state")
    b.fn("rls_reset")(prm, st, dvec([0.1] + [0.0] * 9))
    q, dq, tau = np.array([0.2, 0.7, -0.4]), np.zeros(3), np.array([0.0, 5.0, 1.0])
    assert step(b, prm, st, q, dq, tau)[0] == OK
    before = bytes(st)
    for name, value, code in (("lambda", 0.0, BAD_INPUT), ("lambda", 1.5, BAD_INPUT), ("lambda", math.nan, BAD_INPUT),
                              ("p0", 0.0, BAD_INPUT), ("trace_max", -1.0, BAD_INPUT), ("filter_a", -1.0, BAD_INPUT),
                              ("filter_a", math.inf, BAD_INPUT), ("count", 0, BAD_INPUT),
                              ("count", b.macros["MAX_ADAPT"] + 1, BAD_INPUT), ("ts", 0.0, BAD_TIMING),
                              ("ts", math.nan, BAD_TIMING)):
        saved = getattr(prm, name)
        setattr(prm, name, value)
        status, theta = step(b, prm, st, q, dq, tau)
        setattr(prm, name, saved)
        assert status == code, (name, value, status)
        assert bytes(st) == before and theta[0] == 0.1, name
    for bad in ((np.array([math.nan, 0.7, -0.4]), dq, tau), (q, np.array([0, math.inf, 0]), tau),
                (q, dq, np.array([0, 0, math.nan]))):
        assert step(b, prm, st, *bad)[0] == BAD_INPUT and bytes(st) == before
    prm.p[0] = math.nan
    assert step(b, prm, st, q, dq, tau)[0] == BAD_INPUT and bytes(st) == before
    prm.p[0] = b.default_p[0]
    setattr(prm, "lambda", 1.0)  # no forgetting is allowed
    assert step(b, prm, st, q, dq, tau)[0] == OK
