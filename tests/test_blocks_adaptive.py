"""The adaptive computed torque (Slotine and Li 1987) and the excitation
trajectory blocks of the generated C, against Pinocchio and the Fourier
series written here.

The adaptive torque is M(q) a + C(q, dq) v + g(q) + friction(dq) + K_D s of
the model with the estimated payload: with the payload's mass fixed (no
adaptation), it equals Pinocchio's CRBA, Coriolis matrix (Christoffel) and
generalised gravity of the oracle model with a point mass appended at the
tool, plus the friction of the robot file. The update law and the
projection are checked on their own numbers.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from . import pinocchio_oracle as oracle
from .blockhelpers import BAD_INPUT, BAD_TIMING, OK, assert_close, joint_box
from .cblocks import CompiledBlocks, arr, dvec
from .ckernels import ROOT

ROBOTS = ("enp3dof", "planar2r", "scara", "puma560")
PROJECTED = 19


def adaptive_params(b: CompiledBlocks, lam, kd, gamma=0.0, upper=10.0):
    prm = b.new("adaptive_params")
    b.fn("adaptive_defaults")(prm)
    getattr(prm, "lambda")[:] = list(lam)
    prm.kd[:] = list(kd)
    prm.u_max[:] = [0.0] * b.nq
    prm.gamma[0] = gamma
    prm.theta_max[0] = upper
    prm.ts = 1e-3
    return prm


def step(b, prm, st, qd, dqd, ddqd, q, dq):
    tau = dvec(None, b.nq)
    status = b.fn("adaptive_step")(prm, st, dvec(qd), dvec(dqd), dvec(ddqd), dvec(q), dvec(dq), tau)
    return status, arr(tau)


def friction(robot: str, dq: np.ndarray) -> np.ndarray:
    """The robot file's joint friction: viscous (joint and rotor) and Coulomb, written here."""
    path = ROOT / "robots" / f"{robot}.yaml"
    levels = oracle.joint_coulomb(path)
    coulomb = np.array([(cp if v > 0 else (-cm if v < 0 else 0.0)) for v, (cp, cm) in zip(dq, levels)])
    return oracle.joint_viscous(path) * dq + coulomb


@pytest.mark.parametrize("robot", ROBOTS)
def test_adaptive_torque_is_the_slotine_li_law_of_the_loaded_model(blocks, robot):
    """tau with the estimate fixed at m kg (gamma 0) equals Pinocchio's
    M a + C v + g of the model carrying m at the tool, plus friction and
    K_D s: the polarised Slotine-Li regressor of the C is exact."""
    b = blocks(robot)
    path = ROOT / "robots" / f"{robot}.yaml"
    loaded = oracle.build_pinocchio_model(path)
    mass = 0.7
    loaded.appendBodyToJoint(loaded.njoints - 1, pin.Inertia(mass, np.zeros(3), np.zeros((3, 3))),
                             oracle.tool_placement(path))
    data = loaded.createData()
    rng = np.random.default_rng(1300)
    lam, kd = rng.uniform(5.0, 60.0, b.nq), rng.uniform(0.5, 20.0, b.nq)
    prm = adaptive_params(b, lam, kd)
    lower, upper = joint_box(b, 0.05)
    for _ in range(12):
        st = b.new("adaptive_state")
        b.fn("adaptive_reset")(prm, st, dvec([mass] + [0.0] * 9))
        q, dq = rng.uniform(lower, upper), rng.uniform(-1.5, 1.5, b.nq)
        qd, dqd, ddqd = q + rng.uniform(-0.05, 0.05, b.nq), rng.uniform(-1, 1, b.nq), rng.uniform(-3, 3, b.nq)
        status, tau = step(b, prm, st, qd, dqd, ddqd, q, dq)
        assert status == OK
        v = dqd + lam * (qd - q)
        a = ddqd + lam * (dqd - dq)
        s = v - dq
        mass_matrix = pin.crba(loaded, data, q)
        mass_matrix = np.triu(mass_matrix) + np.triu(mass_matrix, 1).T
        coriolis = pin.computeCoriolisMatrix(loaded, data, q, dq)
        gravity = pin.computeGeneralizedGravity(loaded, data, q)
        expected = mass_matrix @ a + coriolis @ v + gravity + friction(robot, dq) + kd * s
        assert_close(tau, expected, 1e-10, f"{robot} adaptive torque")
        assert st.theta[0] == mass  # gamma 0: no change


def test_update_law_and_projection(blocks):
    """theta <- theta + ts gamma phi^T s with phi = Y_n(q, dq, v, a) basis,
    measured here as the torque per kg (two fixed estimates); the bounds
    hold it and the status says so."""
    b = blocks("enp3dof")
    rng = np.random.default_rng(7)
    lam, kd = np.full(3, 20.0), np.array([5.0, 4.0, 1.0])
    q, dq = np.array([0.3, 0.9, -0.6]), np.array([0.4, -0.3, 0.8])
    qd, dqd, ddqd = q + rng.uniform(-0.02, 0.02, 3), rng.uniform(-1, 1, 3), rng.uniform(-2, 2, 3)
    fixed = adaptive_params(b, lam, kd)
    taus = []
    for m in (0.0, 1.0):
        st = b.new("adaptive_state")
        b.fn("adaptive_reset")(fixed, st, dvec([m] + [0.0] * 9))
        taus.append(step(b, fixed, st, qd, dqd, ddqd, q, dq)[1])
    phi = taus[1] - taus[0]
    s = dqd + lam * (qd - q) - dq
    gamma = 3.0
    prm = adaptive_params(b, lam, kd, gamma=gamma, upper=10.0)
    st = b.new("adaptive_state")
    b.fn("adaptive_reset")(prm, st, dvec([0.5] + [0.0] * 9))
    status, tau = step(b, prm, st, qd, dqd, ddqd, q, dq)
    expected = 0.5 + 1e-3 * gamma * float(phi @ s)
    assert status == OK and st.theta[0] == pytest.approx(expected, rel=1e-12, abs=1e-15)
    assert_close(tau, taus[0] + 0.5 * phi, 1e-12, "the torque uses the estimate before the update")
    # the bounds: the update pushes the estimate onto the bound it moves towards, which holds it
    rising = float(phi @ s) > 0.0
    if rising:
        prm.theta_max[0] = 0.5
    else:
        prm.theta_min[0] = 0.5
    st = b.new("adaptive_state")
    b.fn("adaptive_reset")(prm, st, dvec([0.5] + [0.0] * 9))
    status, _ = step(b, prm, st, qd, dqd, ddqd, q, dq)
    assert status == PROJECTED and st.theta[0] == 0.5
    prm.theta_min[0], prm.theta_max[0] = 0.0, 10.0
    # reset clips the initial estimate into the bounds
    b.fn("adaptive_reset")(prm, st, dvec([50.0] + [0.0] * 9))
    assert st.theta[0] == 10.0


def test_bad_inputs_and_settings(blocks):
    b = blocks("enp3dof")
    prm = adaptive_params(b, np.full(3, 20.0), np.ones(3), gamma=1.0)
    st = b.new("adaptive_state")
    b.fn("adaptive_reset")(prm, st, dvec([0.2] + [0.0] * 9))
    ok = (np.zeros(3), np.zeros(3), np.zeros(3), np.array([0.1, 0.5, 0.2]), np.zeros(3))
    bad_q = (np.zeros(3), np.zeros(3), np.zeros(3), np.array([math.nan, 0.5, 0.2]), np.zeros(3))
    status, tau = step(b, prm, st, *bad_q)
    assert status == BAD_INPUT and np.all(tau == 0.0) and st.theta[0] == 0.2
    prm.count = 0
    assert step(b, prm, st, *ok)[0] == BAD_INPUT
    prm.count = 1
    prm.theta_min[0], prm.theta_max[0] = 1.0, 0.5
    assert step(b, prm, st, *ok)[0] == BAD_INPUT
    prm.theta_min[0], prm.theta_max[0] = 0.0, 5.0
    prm.ts = 0.0
    assert step(b, prm, st, *ok)[0] == BAD_TIMING
    prm.ts = 1e-3
    assert step(b, prm, st, *ok)[0] == OK


def test_fourier_block_is_the_series(blocks):
    """<robot>_fourier_traj_eval against the series evaluated here, over
    three periods from a start time t0; bad inputs give their status."""
    b = blocks("enp3dof")
    rng = np.random.default_rng(3)
    harmonics, period, t0 = 4, 2.5, 0.7
    width = b.macros["MAX_HARMONICS"]
    a, bb = rng.normal(size=(3, harmonics)), rng.normal(size=(3, harmonics))
    q0 = rng.normal(size=3)
    table_a, table_b = np.zeros((3, width)), np.zeros((3, width))
    table_a[:, :harmonics], table_b[:, :harmonics] = a, bb
    tr = b.new("fourier_traj")
    assert b.fn("fourier_traj_start")(tr, t0, period, harmonics, dvec(q0), dvec(table_a), dvec(table_b)) == OK
    w = 2 * math.pi / period
    for t in np.linspace(t0, t0 + 3 * period, 97):
        qd, dqd, ddqd = dvec(None, 3), dvec(None, 3), dvec(None, 3)
        b.fn("fourier_traj_eval")(tr, t, qd, dqd, ddqd)
        tau = t - t0
        wl = w * np.arange(1, harmonics + 1)
        q_ref = q0 + (a / wl * np.sin(wl * tau) - bb / wl * np.cos(wl * tau)).sum(axis=1)
        dq_ref = (a * np.cos(wl * tau) + bb * np.sin(wl * tau)).sum(axis=1)
        ddq_ref = (wl * (bb * np.cos(wl * tau) - a * np.sin(wl * tau))).sum(axis=1)
        assert_close(arr(qd), q_ref, 1e-12, "q")
        assert_close(arr(dqd), dq_ref, 1e-12, "dq")
        assert_close(arr(ddqd), ddq_ref, 1e-11, "ddq")
    assert b.fn("fourier_traj_start")(tr, t0, 0.0, harmonics, dvec(q0), dvec(table_a), dvec(table_b)) == BAD_TIMING
    assert b.fn("fourier_traj_start")(tr, t0, period, width + 1, dvec(q0), dvec(table_a), dvec(table_b)) == BAD_INPUT
    table_a[1, 0] = math.inf
    assert b.fn("fourier_traj_start")(tr, t0, period, harmonics, dvec(q0), dvec(table_a), dvec(table_b)) == BAD_INPUT
