"""Computed-torque blocks in joint and task space (thesis I-68 to I-70,
I-80 to I-86): the torque and the closed loop through the forward dynamics
against NumericModel (or, for puma560, the model's C kernels, which
tests/test_codegen.py checks against NumericModel and Pinocchio), the
thesis gains, the block's own model parameters, saturation, and the damped
behaviour near a singularity.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from .blockhelpers import SYMBOLIC, OK, SATURATED, DAMPED, assert_close, joint_box, task_rows, clip
from .cblocks import CompiledBlocks, arr, dvec


def random_states(b: CompiledBlocks, rng, count, w_min=None, margin=0.05):
    """(q, dq) inside the joint limits; with ``w_min`` only where the manipulability exceeds it."""
    lower, upper = joint_box(b, margin)
    states = []
    while len(states) < count:
        q = rng.uniform(lower, upper)
        if w_min is not None and b.manipulability(q) < w_min:
            continue
        states.append((q, rng.uniform(-1.5, 1.5, b.nq)))
    return states


# ------------------------------------------------- computed torque, joints


def ctc_params(b, kp, kd, p=None, u_max=None):
    prm = b.new("ctc_params")
    b.fn("ctc_defaults")(prm)
    prm.kp[:], prm.kd[:] = list(kp), list(kd)
    prm.u_max[:] = list(np.zeros(b.nq) if u_max is None else u_max)
    if p is not None:
        prm.p[:] = list(p)
    return prm


def ctc_joint(b, prm, qd, dqd, ddqd, q, dq):
    tau = dvec(None, b.nq)
    status = b.fn("ctc_joint_step")(prm, dvec(qd), dvec(dqd), dvec(ddqd), dvec(q), dvec(dq), tau)
    return status, arr(tau)


@pytest.mark.parametrize("robot", SYMBOLIC)
def test_ctc_joint_torque_and_closed_loop_against_numeric_model(blocks, reference, robot):
    """I-80/I-81: tau = ID(q, dq, u_q); with the exact model the closed loop accelerates at u_q."""
    b = blocks(robot)
    _, numeric = reference(robot)
    rng = np.random.default_rng(150)
    kp, kd = rng.uniform(100, 3000, b.nq), rng.uniform(10, 120, b.nq)
    prm = ctc_params(b, kp, kd)
    for q, dq in random_states(b, rng, 15):
        qd, dqd, ddqd = q + rng.uniform(-0.1, 0.1, b.nq), rng.uniform(-1, 1, b.nq), rng.uniform(-3, 3, b.nq)
        status, tau = ctc_joint(b, prm, qd, dqd, ddqd, q, dq)
        assert status == OK
        uq = ddqd + kd * (dqd - dq) + kp * (qd - q)
        assert_close(tau, numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=uq).ravel(), 1e-11, "tau")
        assert_close(numeric.evaluate("forward_dynamics", q=q, dq=dq, tau=tau).ravel(), uq, 1e-9, "ddq == u_q")


def test_ctc_joint_closed_loop_puma560(blocks):
    b = blocks("puma560")
    rng = np.random.default_rng(151)
    prm = ctc_params(b, [2500.0] * 6, [100.0] * 6)
    for q, dq in random_states(b, rng, 10):
        qd, dqd, ddqd = q + rng.uniform(-0.1, 0.1, 6), rng.uniform(-1, 1, 6), rng.uniform(-3, 3, 6)
        status, tau = ctc_joint(b, prm, qd, dqd, ddqd, q, dq)
        uq = ddqd + 100.0 * (dqd - dq) + 2500.0 * (qd - q)
        assert status == OK
        assert_close(b.forward_dynamics(q, dq, tau), uq, 1e-9, "ddq == u_q")


def test_ctc_defaults_are_the_thesis_gains(blocks, gains):
    """IV.6: zeta = 1, omega_c = 50 rad/s give Kp = 2500, Kd = 100 (I-82)."""
    b = blocks("enp3dof")
    prm = b.new("ctc_params")
    b.fn("ctc_defaults")(prm)
    assert list(prm.kp) == [2500.0] * 3 and list(prm.kd) == [100.0] * 3
    assert (b.const("default_ctc_kp"), b.const("default_ctc_kd")) == (2500.0, 100.0)
    assert [(g.kp, g.kd) for g in gains("enp3dof", "ctc")] == [(2500.0, 100.0)] * 3
    assert_close(arr(prm.p), b.default_p, 0, "model parameters")
    assert_close(arr(prm.u_max), b.const("default_u_max", 3), 0, "limits")
    task = b.new("ctc_task_params")
    b.fn("ctc_task_defaults")(task)
    assert list(task.kp) == [2500.0] * 3 and list(task.kd) == [100.0] * 3
    assert task.w0 > 0 and task.lambda_max > 0 and task.kd_null == 100.0


def test_ctc_joint_uses_its_own_model_parameters(blocks, reference):
    b = blocks("enp3dof")
    _, numeric = reference("enp3dof")
    rng = np.random.default_rng(152)
    p_ctrl = b.default_p.copy()
    p_ctrl[b.macros["P_M3"]] *= 1.5  # the controller believes in a heavier link 3
    p_ctrl[b.macros["P_M2"]] *= 0.8
    prm = ctc_params(b, [2500.0] * 3, [100.0] * 3, p=p_ctrl)
    for q, dq in random_states(b, rng, 5):
        qd, dqd, ddqd = q + 0.05, rng.uniform(-1, 1, 3), rng.uniform(-3, 3, 3)
        _, tau = ctc_joint(b, prm, qd, dqd, ddqd, q, dq)
        uq = ddqd + 100.0 * (dqd - dq) + 2500.0 * (qd - q)
        assert_close(tau, numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=uq, p=p_ctrl).ravel(), 1e-11, "tau")
        plant = numeric.evaluate("forward_dynamics", q=q, dq=dq, tau=tau).ravel()
        assert np.max(np.abs(plant - uq)) > 1e-3  # model error shows in the plant's acceleration


def test_ctc_joint_saturation(blocks, reference):
    b = blocks("enp3dof")
    _, numeric = reference("enp3dof")
    prm = b.new("ctc_params")
    b.fn("ctc_defaults")(prm)
    u_max = arr(prm.u_max)
    q, dq = np.array([0.3, -0.6, 1.0]), np.array([0.1, 0.2, -0.1])
    qd = q + np.array([0.2, 0.0, -0.0001])
    status, tau = ctc_joint(b, prm, qd, np.zeros(3), np.zeros(3), q, dq)
    raw = numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=2500.0 * (qd - q) - 100.0 * dq).ravel()
    assert status == SATURATED
    assert_close(tau, [clip(raw[i], u_max[i]) for i in range(3)], 1e-11, "clipped tau")
    assert abs(tau[0]) == u_max[0] and abs(raw[2]) < u_max[2]


# ---------------------------------------------------- computed torque, task


def ctc_task(b, prm, rd, drd, ddrd, q, dq):
    tau = dvec(None, b.nq)
    status = b.fn("ctc_task_step")(prm, dvec(rd), dvec(drd), dvec(ddrd), dvec(q), dvec(dq), tau)
    return status, arr(tau)


def task_params(b, kp=None, kd=None, u_max=None, kd_null=None):
    prm = b.new("ctc_task_params")
    b.fn("ctc_task_defaults")(prm)
    if kp is not None:
        prm.kp[:], prm.kd[:] = list(kp), list(kd)
    prm.u_max[:] = list(np.zeros(b.nq) if u_max is None else u_max)
    if kd_null is not None:
        prm.kd_null = kd_null
    return prm


def test_ctc_task_achieves_the_task_acceleration_enp3dof(blocks, reference):
    """I-83..I-86: J_p ddq + (dJ dq)_p = u_r = ddrd + Kd (drd - J dq) + Kp (rd - r), ddq = FD(tau)."""
    b = blocks("enp3dof")
    _, numeric = reference("enp3dof")
    rng = np.random.default_rng(160)
    kp, kd = rng.uniform(500, 3000, 3), rng.uniform(20, 120, 3)
    prm = task_params(b, kp, kd)
    for q, dq in random_states(b, rng, 20, w_min=4 * prm.w0):
        r = numeric.evaluate("position", q=q).ravel()
        jac = numeric.evaluate("jacobian", q=q)[:3]
        jdot = numeric.evaluate("jacobian_dot_dq", q=q, dq=dq).ravel()[:3]
        rd, drd, ddrd = r + rng.uniform(-0.05, 0.05, 3), rng.uniform(-0.5, 0.5, 3), rng.uniform(-2, 2, 3)
        status, tau = ctc_task(b, prm, rd, drd, ddrd, q, dq)
        assert status == OK
        ur = ddrd + kd * (drd - jac @ dq) + kp * (rd - r)
        ddq = numeric.evaluate("forward_dynamics", q=q, dq=dq, tau=tau).ravel()
        assert_close(jac @ ddq + jdot, ur, 1e-8, "task acceleration")


def test_ctc_task_near_a_singularity_is_damped_and_finite(blocks, reference):
    b = blocks("enp3dof")
    _, numeric = reference("enp3dof")
    prm = task_params(b)
    w0, lam = prm.w0, prm.lambda_max
    rng = np.random.default_rng(161)
    for q3 in (0.0, 1e-9, 1e-5, 1e-3, -2e-3):
        q = np.array([0.4, -0.7, q3])
        dq = rng.uniform(-0.5, 0.5, 3)
        r = numeric.evaluate("position", q=q).ravel()
        rd, drd, ddrd = r + np.array([0.01, -0.02, 0.01]), rng.uniform(-0.2, 0.2, 3), rng.uniform(-1, 1, 3)
        status, tau = ctc_task(b, prm, rd, drd, ddrd, q, dq)
        assert status == DAMPED, q3
        assert np.all(np.isfinite(tau))
        # the damped least-squares inverse of the header: lambda^2 = lambda_max^2 (1 - (w/w0)^2)
        jac = numeric.evaluate("jacobian", q=q)[:3]
        w = math.sqrt(max(np.linalg.det(jac @ jac.T), 0.0))
        assert w < w0
        lambda2 = lam**2 * (1 - (w / w0) ** 2)
        jdot = numeric.evaluate("jacobian_dot_dq", q=q, dq=dq).ravel()[:3]
        ur = ddrd + 100.0 * (drd - jac @ dq) + 2500.0 * (rd - r)
        ddq = jac.T @ np.linalg.solve(jac @ jac.T + lambda2 * np.eye(3), ur - jdot)
        assert_close(tau, numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq).ravel(), 1e-8, f"q3={q3}")
    # above w0 the inverse is exact again
    q = np.array([0.4, -0.7, 0.5])
    assert numeric.evaluate("manipulability", q=q)[0, 0] > w0
    assert ctc_task(b, prm, numeric.evaluate("position", q=q).ravel(), [0, 0, 0], [0, 0, 0], q, [0, 0, 0])[0] == OK


def test_ctc_task_status_priorities(blocks):
    """SATURATED at a regular state; DAMPED has priority over SATURATED near a singularity."""
    b = blocks("enp3dof")
    prm = b.new("ctc_task_params")
    b.fn("ctc_task_defaults")(prm)  # hardware limits on
    u_max = arr(prm.u_max)
    q = np.array([0.4, -0.7, 0.8])
    status, tau = ctc_task(b, prm, b.position(q) + 0.1, [0, 0, 0], [0, 0, 0], q, [0, 0, 0])
    assert status == SATURATED and np.all(np.abs(tau) <= u_max) and np.any(np.abs(tau) == u_max)
    q = np.array([0.4, -0.7, 1e-4])
    status, tau = ctc_task(b, prm, b.position(q) + 0.1, [0, 0, 0], [0, 0, 0], q, [0, 0, 0])
    assert status == DAMPED and np.all(np.abs(tau) <= u_max)


@pytest.mark.parametrize("robot", ["planar2r", "scara", "puma560"])
def test_ctc_task_achieves_the_task_acceleration_on_other_robots(blocks, robot):
    """With the model's C kernels as plant: J_p FD(tau) + (dJ dq)_p = u_r; for the redundant arms the
    rest of ddq is the null-space damping (I - J+ J)(-kd_null dq)."""
    b = blocks(robot)
    rows = task_rows(b)
    rng = np.random.default_rng(162)
    kp, kd = rng.uniform(500, 3000, b.ntp), rng.uniform(20, 120, b.ntp)
    for kd_null in (0.0, 100.0, 7.0):
        prm = task_params(b, kp, kd, kd_null=kd_null)
        for q, dq in random_states(b, rng, 8, w_min=4 * prm.w0):
            r = b.position(q)
            jac = b.jacobian(q)[rows]
            jdot = b.jacobian_dot_dq(q, dq)[rows]
            rd, drd, ddrd = r + rng.uniform(-0.05, 0.05, 3), rng.uniform(-0.5, 0.5, 3), rng.uniform(-2, 2, 3)
            status, tau = ctc_task(b, prm, rd, drd, ddrd, q, dq)
            assert status == OK
            ur = ddrd[rows] + kd * (drd[rows] - jac @ dq) + kp * (rd[rows] - r[rows])
            ddq = b.forward_dynamics(q, dq, tau)
            assert_close(jac @ ddq + jdot, ur, 1e-8, f"{robot} task acceleration")
            pinv = np.linalg.pinv(jac)
            null = -kd_null * (np.eye(b.nq) - pinv @ jac) @ dq
            assert_close(ddq, pinv @ (ur - jdot) + null, 1e-7, f"{robot} minimum norm + null-space damping")
            if b.ntp == 2:  # planar: the z entries are not used
                rd2, drd2, ddrd2 = rd.copy(), drd.copy(), ddrd.copy()
                rd2[2], drd2[2], ddrd2[2] = 5.0, -3.0, 7.0
                assert_close(ctc_task(b, prm, rd2, drd2, ddrd2, q, dq)[1], tau, 0, "z ignored")
