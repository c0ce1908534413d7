"""Computed torque on the whole task pose (ctc_pose_step: I-83..I-86 with
orientation rows) on the robots whose task rows include orientation rows
(scara: rz; puma560 and ur5: all six).

Oracles written here: the servo equations in NumPy, the rotation error as
``scipy.spatial.transform.Rotation.from_matrix(Rd @ R.T).as_rotvec()``, and
the model's C kernels (J, dJ dq, ID, FD, tool pose; tests/test_codegen.py
checks them against NumericModel and Pinocchio). The closed loop integrates
the exact plant with RK4 at 1 ms, the controller evaluated at every stage
(a continuous-time control law), and measures the orientation error with
scipy, not with our helper.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from .blockhelpers import OK, DAMPED, BAD_INPUT, assert_close, joint_box
from .cblocks import arr, dvec

POSE_ROBOTS = ("scara", "puma560", "ur5")
POSE_ROWS = {"scara": [0, 1, 2, 5], "puma560": [0, 1, 2, 3, 4, 5], "ur5": [0, 1, 2, 3, 4, 5]}
Z = np.array([0.0, 0.0, 1.0])
H = 1e-3  # integration step, s


def pose_params(b, kp=None, kd=None, u_max=None):
    prm = b.new("ctc_pose_params")
    b.fn("ctc_pose_defaults")(prm)
    if kp is not None:
        prm.kp[:], prm.kd[:] = list(kp), list(kd)
    prm.u_max[:] = list(np.zeros(b.nq) if u_max is None else u_max)
    return prm


def ctc_pose(b, prm, rd, drd, ddrd, Rd, wd, dwd, q, dq):
    tau = dvec(None, b.nq)
    Rd = np.asarray(Rd, dtype=float)
    status = b.fn("ctc_pose_step")(prm, dvec(rd), dvec(drd), dvec(ddrd), dvec(Rd.reshape(-1, order="F")),
                                   dvec(wd), dvec(dwd), dvec(q), dvec(dq), tau)
    return status, arr(tau)


def pose_manipulability(b, q, rows):
    jac = b.jacobian(q)[rows]
    return math.sqrt(max(np.linalg.det(jac @ jac.T), 0.0))


def servo_ddq(b, rows, kp, kd, q, dq, rd, drd, ddrd, Rd, wd, dwd):
    """ddq of the servo equations, from NumPy and scipy (no damping: regular states)."""
    pose = b.tool_pose(q)
    r, R = pose[:3, 3], pose[:3, :3]
    jac = b.jacobian(q)
    jdot = b.jacobian_dot_dq(q, dq)
    e = np.concatenate([rd - r, Rotation.from_matrix(Rd @ R.T).as_rotvec()])
    target_rate = np.concatenate([drd, wd])
    target_acc = np.concatenate([ddrd, dwd])
    rate = jac @ dq
    u = target_acc[rows] + kd * (target_rate[rows] - rate[rows]) + kp * e[rows] - jdot[rows]
    return np.linalg.pinv(jac[rows]) @ u


def random_states(b, rng, count, rows, w_min):
    lower, upper = joint_box(b, 0.05)
    states = []
    while len(states) < count:
        q = rng.uniform(lower, upper)
        if pose_manipulability(b, q, rows) >= w_min:
            states.append((q, rng.uniform(-1.5, 1.5, b.nq)))
    return states


def test_pose_block_only_for_robots_with_orientation_rows(blocks):
    for robot in POSE_ROBOTS:
        b = blocks(robot)
        assert b.has("ctc_pose_step") and b.npose == len(POSE_ROWS[robot])
    for robot in ("enp3dof", "planar2r"):
        b = blocks(robot)
        assert not b.has("ctc_pose_step") and not b.has("ctc_pose_defaults") and b.npose is None


def test_pose_defaults_are_the_ctc_gains(blocks):
    b = blocks("puma560")
    prm = b.new("ctc_pose_params")
    b.fn("ctc_pose_defaults")(prm)
    assert list(prm.kp) == [2500.0] * 6 and list(prm.kd) == [100.0] * 6
    assert prm.w0 > 0 and prm.lambda_max > 0 and prm.kd_null == 100.0
    assert_close(arr(prm.p), b.default_p, 0, "model parameters")


@pytest.mark.parametrize("robot", POSE_ROBOTS)
def test_ctc_pose_torque_solves_the_servo_equations(blocks, robot):
    """tau = ID(q, dq, ddq), J_t ddq + (dJ dq)_t = u on every task row, at seeded regular states and
    orientation errors from small to just below pi."""
    b = blocks(robot)
    rows = POSE_ROWS[robot]
    rng = np.random.default_rng(170)
    kp, kd = rng.uniform(500, 3000, b.npose), rng.uniform(20, 120, b.npose)
    prm = pose_params(b, kp, kd)
    angles = [0.0, 1e-9, 0.3, 2.0, 3.1, math.pi - 1e-7]
    for n, (q, dq) in enumerate(random_states(b, rng, 12, rows, 4 * prm.w0)):
        pose = b.tool_pose(q)
        r, R = pose[:3, 3], pose[:3, :3]
        axis = Z if robot == "scara" else rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        Rd = Rotation.from_rotvec(angles[n % len(angles)] * axis).as_matrix() @ R
        if robot == "scara" and n % 3 == 2:  # the SCARA controls rz only: a tilted Rd uses its z component
            Rd = Rotation.from_rotvec(rng.uniform(-1, 1, 3)).as_matrix() @ R
        rd, drd, ddrd = r + rng.uniform(-0.05, 0.05, 3), rng.uniform(-0.5, 0.5, 3), rng.uniform(-2, 2, 3)
        wd, dwd = rng.uniform(-1, 1, 3), rng.uniform(-3, 3, 3)
        status, tau = ctc_pose(b, prm, rd, drd, ddrd, Rd, wd, dwd, q, dq)
        assert status == OK
        ddq = servo_ddq(b, rows, kp, kd, q, dq, rd, drd, ddrd, Rd, wd, dwd)
        assert_close(tau, b.inverse_dynamics(q, dq, ddq), 1e-9, f"{robot} tau, state {n}")


def test_ctc_pose_bad_input(blocks):
    b = blocks("ur5")
    prm = pose_params(b)
    q, dq = np.array([0.3, -1.0, 1.2, -0.5, 0.7, 0.2]), np.zeros(6)
    pose = b.tool_pose(q)
    good = (pose[:3, 3], np.zeros(3), np.zeros(3), pose[:3, :3], np.zeros(3), np.zeros(3), q, dq)
    assert ctc_pose(b, prm, *good)[0] == OK
    for index, value in ((3, np.diag([1.0, 1.0, -1.0])), (3, 1.01 * pose[:3, :3]), (3, np.full((3, 3), np.nan)),
                         (0, [np.inf, 0, 0]), (5, [0, np.nan, 0]), (6, np.full(6, np.nan))):
        args = list(good)
        args[index] = value
        status, tau = ctc_pose(b, prm, *args)
        assert status == BAD_INPUT and np.all(tau == 0.0), (index, value)


# ------------------------------------------------------------- closed loop


def simulate(b, prm, q, dq, target, seconds):
    """RK4 at H of the exact plant under ctc_pose; target(t) -> (rd, drd, ddrd, Rd, wd, dwd).
    Returns the times, the position and orientation errors (scipy) and the statuses."""
    def accel(t, q, dq):
        status, tau = ctc_pose(b, prm, *target(t), q, dq)
        statuses.add(status)
        return b.forward_dynamics(q, dq, tau)

    def errors(t, q):
        pose = b.tool_pose(q)
        rd, _, _, Rd, _, _ = target(t)
        return np.linalg.norm(rd - pose[:3, 3]), Rotation.from_matrix(Rd @ pose[:3, :3].T).magnitude()

    statuses: set[int] = set()
    times, pos, ori = [0.0], [], []
    e = errors(0.0, q)
    pos.append(e[0])
    ori.append(e[1])
    steps = int(round(seconds / H))
    for k in range(steps):
        t = k * H
        k1q, k1v = dq, accel(t, q, dq)
        k2q, k2v = dq + 0.5 * H * k1v, accel(t + 0.5 * H, q + 0.5 * H * k1q, dq + 0.5 * H * k1v)
        k3q, k3v = dq + 0.5 * H * k2v, accel(t + 0.5 * H, q + 0.5 * H * k2q, dq + 0.5 * H * k2v)
        k4q, k4v = dq + H * k3v, accel(t + H, q + H * k3q, dq + H * k3v)
        q = q + H / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)
        dq = dq + H / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        assert np.all(np.isfinite(q)) and np.all(np.isfinite(dq)), f"NaN at t = {t}"
        e = errors(t + H, q)
        times.append(t + H)
        pos.append(e[0])
        ori.append(e[1])
    return np.array(times), np.array(pos), np.array(ori), statuses


def fixed(rd, Rd):
    zero = np.zeros(3)
    return lambda t: (rd, zero, zero, Rd, zero, zero)


START = {"scara": np.array([0.4, 1.1, 0.05, 0.3]), "ur5": np.array([0.3, -1.2, 1.4, -1.5, 1.2, 0.4]),
         "puma560": np.array([0.2, -0.6, 0.4, 0.3, 0.8, -0.2])}
TILT = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])  # the ur5's rotation axis (base frame)


def settle(times, ori, pos, tol=1e-6):
    """The first time after which both errors stay below tol (inf if never)."""
    bad = np.nonzero((ori >= tol) | (pos >= tol))[0]
    return times[bad[-1] + 1] if bad.size and bad[-1] + 1 < times.size else (0.0 if not bad.size else math.inf)


@pytest.mark.parametrize("robot", ["scara", "ur5", "puma560"])
@pytest.mark.parametrize("degrees", [90.0, 170.0, 179.0, 179.9, 180.0])
def test_ctc_pose_closed_loop_from_large_orientation_errors(blocks, robot, degrees):
    """A fixed pose target, the arm at rest: both errors decay below 1e-6 monotonically (critically
    damped, zeta = 1), no NaN; 180 degrees is the exact pi (SCARA: rz; ur5: about a tilted axis)."""
    b = blocks(robot)
    prm = pose_params(b)
    q0 = START[robot]
    pose = b.tool_pose(q0)
    axis = Z if robot == "scara" else TILT
    Rd = Rotation.from_rotvec(math.radians(degrees) * axis).as_matrix() @ pose[:3, :3]
    rd = pose[:3, 3] + np.array([0.03, -0.02, 0.01])
    times, pos, ori, statuses = simulate(b, prm, q0, np.zeros(b.nq), fixed(rd, Rd), 0.6)
    assert abs(ori[0] - math.radians(degrees)) < 1e-9
    assert statuses <= {OK, DAMPED}, statuses
    assert ori[-1] < 1e-6 and pos[-1] < 1e-6, (ori[-1], pos[-1])
    # monotone after the first samples (an exact-pi start moves off pi in its first step), down to
    # the floor of the integration error
    active = ori > 1e-9
    assert np.all(np.diff(ori[1:])[active[1:-1]] < 0), "orientation error not decreasing"
    active = pos > 1e-9
    assert np.all(np.diff(pos[1:])[active[1:-1]] < 0), "position error not decreasing"
    print(f"{robot} {degrees} deg: below 1e-6 after {settle(times, ori, pos):.3f} s, final "
          f"{ori[-1]:.2e} rad, {pos[-1]:.2e} m, statuses {sorted(statuses)}")


@pytest.mark.parametrize("robot", ["scara", "ur5", "puma560"])
def test_ctc_pose_tracks_a_rotating_orientation(blocks, robot):
    """Rd(t) = Rz(a t) Rd0, wd = a z, dwd = 0, a fixed position: started on the trajectory (J dq0 =
    (0, wd)), the error stays below 1e-6 with the exact model."""
    b = blocks(robot)
    rows = POSE_ROWS[robot]
    prm = pose_params(b)
    a = 1.0
    q0 = START[robot]
    pose = b.tool_pose(q0)
    r0, R0 = pose[:3, 3], pose[:3, :3]
    zero = np.zeros(3)

    def target(t):
        return r0, zero, zero, Rotation.from_rotvec(a * t * Z).as_matrix() @ R0, a * Z, zero

    dq0 = np.linalg.pinv(b.jacobian(q0)[rows]) @ np.concatenate([zero, a * Z])[rows]
    times, pos, ori, statuses = simulate(b, prm, q0, dq0, target, 1.0)
    assert statuses == {OK}
    assert np.max(ori) < 1e-6 and np.max(pos) < 1e-6, (np.max(ori), np.max(pos))
    print(f"{robot} tracking: max orientation error {np.max(ori):.2e} rad, position {np.max(pos):.2e} m")


# ------------------------------------------------------------ S-function

_SFUN_DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include "ROBOT_harness.h"

static mxArray arrays[SL_MAX_PARAMS];
static SimStruct S;

static void param(int index, const double *values, size_t n)
{
    arrays[index].pr = values;
    arrays[index].n = n;
    S.params[index] = &arrays[index];
}

/* argv: the 8 input ports' values (3, 3, 3, 9, 3, 3, NQ, NQ numbers); prints u and status */
int main(int argc, char **argv)
{
    static double inputs[36 + 2 * H_NQ];
    static const double ts = 1e-3;
    ROBOT_ctc_pose_params d;
    const sl_methods *m = &h_ctc_pose_methods;
    int port, i, k = 0;
    if (argc != 1 + 24 + 2 * H_NQ) {
        return 2;
    }
    ROBOT_ctc_pose_defaults(&d);
    param(H_CTC_POSE_P_KP, d.kp, ROBOT_UPPER_NPOSE);
    param(H_CTC_POSE_P_KD, d.kd, ROBOT_UPPER_NPOSE);
    param(H_CTC_POSE_P_UMAX, d.u_max, H_NQ);
    param(H_CTC_POSE_P_P, d.p, H_NP);
    param(H_CTC_POSE_P_W0, &d.w0, 1);
    param(H_CTC_POSE_P_LAMBDA_MAX, &d.lambda_max, 1);
    param(H_CTC_POSE_P_KD_NULL, &d.kd_null, 1);
    param(H_CTC_POSE_P_TS, &ts, 1);
    S.num_params = H_CTC_POSE_NPARAMS;
    m->initialize_sizes(&S);
    m->initialize_sample_times(&S);
    if (S.error != NULL || S.num_in != 8) {
        printf("error %s\n", S.error ? S.error : "ports");
        return 0;
    }
    for (i = 0; i < argc - 1; ++i) {
        inputs[i] = atof(argv[i + 1]);
    }
    for (port = 0; port < S.num_in; ++port) {
        for (i = 0; i < S.in_width[port]; ++i) {
            S.in_ptrs[port][i] = inputs + k++;
        }
    }
    if (m->start != NULL) {
        m->start(&S);
    }
    m->outputs(&S, 0);
    for (i = 0; i < S.out_width[0]; ++i) {
        printf("%.17g ", S.out[0][i]);
    }
    printf("%.17g\n", S.out[1][0]);
    return 0;
}
"""


@pytest.mark.parametrize("robot", ["scara", "puma560"])
def test_ctc_pose_sfunction_ports_and_parameters(tmp_path, blocks, robot):
    """sfun_<robot>_ctc_pose with the default dialog parameters gives ctc_pose_step's torque and
    status, with the ports in the registry's order (Rd column-major); a non-rotation Rd gives 6."""
    import subprocess

    from .cblocks import GENERATED
    from .ckernels import OPTIMISE_FLAGS, ROOT, STRICT

    b = blocks(robot)
    folder = GENERATED / robot
    source = tmp_path / "driver.c"
    source.write_text(_SFUN_DRIVER.replace("ROBOT_UPPER", robot.upper()).replace("ROBOT", robot))
    binary = tmp_path / "driver"
    subprocess.run(["gcc", *STRICT, *OPTIMISE_FLAGS, "-DSL_LITE", f"-I{ROOT / 'sfunctions'}", f"-I{folder}",
                    str(source), str(folder / f"sfun_{robot}_ctc_pose.c"), str(folder / f"{robot}_blocks.c"),
                    str(folder / f"{robot}_model.c"), "-o", str(binary), "-lm"], check=True)
    prm = b.new("ctc_pose_params")
    b.fn("ctc_pose_defaults")(prm)
    rng = np.random.default_rng(171)
    q, dq = START[robot], rng.uniform(-1, 1, b.nq)
    pose = b.tool_pose(q)
    Rd = Rotation.from_rotvec([0.2, -0.4, 1.0] if robot != "scara" else [0, 0, 2.5]).as_matrix() @ pose[:3, :3]
    args = [pose[:3, 3] + 0.02, rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3), Rd, rng.uniform(-1, 1, 3),
            rng.uniform(-1, 1, 3), q, dq]
    for case in ("good", "bad"):
        if case == "bad":
            args[3] = 2.0 * Rd
        status, tau = ctc_pose(b, prm, *args)
        flat = [args[3].reshape(-1, order="F") if k == 3 else np.asarray(a) for k, a in enumerate(args)]
        text = " ".join(repr(float(v)) for a in flat for v in a)
        out = subprocess.run([str(binary), *text.split()], capture_output=True, text=True, check=True).stdout
        assert "error" not in out, out
        values = np.array(out.split(), dtype=float)
        assert values[-1] == status == (OK if case == "good" else BAD_INPUT)
        assert_close(values[:-1], tau, 1e-15, f"{robot} S-function torque ({case})")
