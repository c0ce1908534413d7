"""The dynamic regressor tau = Y(q, dq, ddq) pi (issue 13): against the
model's inverse dynamics, against Pinocchio's joint-torque regressor built
by the test's own oracle (tests/pinocchio_oracle.py, which imports nothing
from the generator), and symbolically against a hand derivation."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import sympy as sp

from generator.derive.dynamics.regressor import LINK_PARAMETERS, derive_regressor
from generator.derive.model import NumericModel, derive_model
from generator.derive.numeric import lambdify_matrix
from generator.describe import load_description

from . import pinocchio_oracle as oracle

ROOT = Path(__file__).resolve().parents[1]
ROBOTS = ("planar2r", "enp3dof", "scara", "puma560", "ur5")
#: Pinocchio's dynamic parameters [m, mc, Ixx, Ixy, Iyy, Ixz, Iyz, Izz] in our LINK_PARAMETERS order
PINOCCHIO_COLUMN = (0, 1, 2, 3, 4, 5, 7, 6, 8, 9)


@pytest.fixture(scope="module")
def regressors():
    cache = {}

    def get(robot: str):
        if robot not in cache:
            model = derive_model(load_description(ROOT / "robots" / f"{robot}.yaml"))
            reg = derive_regressor(model.desc, model.kin)
            cache[robot] = (model, reg, lambdify_matrix([model.q, model.dq, model.ddq, model.p], reg.matrix),
                            lambdify_matrix([model.p], reg.values))
        return cache[robot]

    return get


def states(n: int, count: int, seed: int):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield rng.uniform(-2.0, 2.0, n), rng.uniform(-2.0, 2.0, n), rng.uniform(-5.0, 5.0, n)


@pytest.mark.parametrize("robot", ROBOTS)
def test_regressor_times_parameters_is_the_inverse_dynamics(regressors, robot):
    """Y pi = tau of I-75 (drives and Coulomb friction included) to 1e-12,
    and the rigid part Y_rb pi_rb = Pinocchio's RNEA of the oracle model."""
    model, reg, y_of, pi_of = regressors(robot)
    numeric = NumericModel(model)
    p = numeric.default_p()
    pi = pi_of(p).ravel()
    pin_model = oracle.build_pinocchio_model(ROOT / "robots" / f"{robot}.yaml")
    pin_data = pin_model.createData()
    rigid = 10 * reg.links
    for q, dq, ddq in states(model.desc.dof, 25, 1300):
        y = y_of(q, dq, ddq, p)
        tau = numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq).ravel()
        assert np.abs(y @ pi - tau).max() <= 1e-12 * max(1.0, np.abs(tau).max())
        rnea = pin.rnea(pin_model, pin_data, q, dq, ddq) - pin_model.armature * ddq  # its RNEA adds the armature
        assert np.abs(y[:, :rigid] @ pi[:rigid] - rnea).max() <= 1e-10 * max(1.0, np.abs(rnea).max())


def _skew(v) -> np.ndarray:
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def _rz(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _z_onto(axis) -> np.ndarray:
    """Some rotation taking e_z onto the unit axis (Rodrigues; the test's own choice)."""
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    v, c = np.cross([0.0, 0.0, 1.0], axis), float(axis[2])
    if np.linalg.norm(v) < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    k = _skew(v)
    return np.eye(3) + k + k @ k / (1.0 + c)


def rigid_map(rotation: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """10 x 10: a link's parameters in frame O (our order) to those in frame P
    (Pinocchio's order), for O's pose (rotation, offset) in P:
    m c_P = A m c_O + m t, I_P = A I_O A^T - [A mc]x [t]x - [t]x [A mc]x - m [t]x^2."""
    t, a = np.asarray(offset, float), rotation
    out = np.zeros((10, 10))
    for k in range(10):
        pi = np.zeros(10)
        pi[k] = 1.0
        m, mc = pi[0], pi[1:4]
        inertia = np.array([[pi[4], pi[5], pi[6]], [pi[5], pi[7], pi[8]], [pi[6], pi[8], pi[9]]])
        amc, tx = a @ mc, _skew(t)
        moved = a @ inertia @ a.T - _skew(amc) @ tx - tx @ _skew(amc) - m * tx @ tx
        out[:, k] = [m, *(amc + m * t), moved[0, 0], moved[0, 1], moved[1, 1], moved[0, 2], moved[1, 2],
                     moved[2, 2]]
    return out


@pytest.mark.parametrize("robot", ROBOTS)
def test_rigid_regressor_is_pinocchios(regressors, robot):
    """The rigid columns against pinocchio.computeJointTorqueRegressor of the
    oracle model. Both sets of joint frames have z on the joint axis and the
    origin on it, but may differ by a screw along it (the standard DH
    oracle sits at the previous DH frame, the URDF one keeps the axis
    unaligned): per link, the map of a rigid re-expression by a rotation
    about the axis and a shift along it, both fitted, must carry our columns
    and our standard parameters onto Pinocchio's regressor and body
    inertias (about its joint origins) to 1e-10."""
    from scipy.optimize import least_squares

    model, reg, y_of, pi_of = regressors(robot)
    p = NumericModel(model).default_p()
    path = ROOT / "robots" / f"{robot}.yaml"
    pin_model = oracle.build_pinocchio_model(path)
    pin_data = pin_model.createData()
    n = model.desc.dof
    ours, theirs = [], []
    for q, dq, ddq in states(n, 25, 1301):
        ours.append(y_of(q, dq, ddq, p)[:, :10 * n])
        theirs.append(pin.computeJointTorqueRegressor(pin_model, pin_data, q, dq, ddq))
    ours, theirs = np.vstack(ours), np.vstack(theirs)
    scale = np.abs(theirs).max()
    pi = pi_of(p).ravel()
    data = oracle.load_robot(path)
    for k in range(n):
        block = slice(10 * k, 10 * k + 10)
        joint = data["joints"][k]
        axis = np.array(joint.get("axis", [0, 0, 1]), float)
        axis /= np.linalg.norm(axis)
        align = _z_onto(axis)

        def mapping(x):
            return rigid_map(align @ _rz(x[0]), x[1] * axis)

        expected = pin_model.inertias[k + 1].toDynamicParameters()  # the oracle's body about its joint origin

        def residual(x):
            columns = (theirs[:, block] @ mapping(x) - ours[:, block]).ravel() / scale
            return np.concatenate([columns, (mapping(x) @ pi[block] - expected) / max(1.0, np.abs(expected).max())])

        starts = [np.array([phi, 0.0]) for phi in np.linspace(-np.pi, np.pi, 13)]
        best = min((least_squares(residual, x0, xtol=1e-15, ftol=1e-15, gtol=1e-15) for x0 in starts),
                   key=lambda fit: fit.cost)
        assert np.abs(residual(best.x)).max() <= 1e-10, (k, best.x)
        if robot in ("enp3dof", "puma560", "planar2r"):  # modified DH, or no offsets: the same frames
            assert np.abs(np.sin(best.x[0])) < 1e-9 and abs(best.x[1]) < 1e-9


def test_planar_2r_regressor_is_the_hand_derivation():
    """Two links in the plane (standard DH, z out of the plane, gravity g0
    along -y): joint 2's torque by hand from its own link alone,

        tau_2 = zz2 (ddq1 + ddq2) + mx2 (l1 (s2 dq1^2 + c2 ddq1) + g c12)
                + my2 (l1 (c2 dq1^2 - s2 ddq1) - g s12)

    and symbolically, not numerically, Y pi - tau = 0."""
    model = derive_model(load_description(ROOT / "robots" / "planar2r.yaml"))
    reg = derive_regressor(model.desc, model.kin)
    q1, q2 = model.q
    d1, d2 = model.dq
    a1, a2 = model.ddq
    y = sp.Matrix(reg.matrix)
    names = {name: k for k, name in enumerate(reg.names)}
    l1 = model.desc.joints[0].dh.a
    g = -model.desc.gravity[1]
    hand = {"zz2": a1 + a2, "mx2": l1 * (sp.sin(q2) * d1**2 + sp.cos(q2) * a1) + g * sp.cos(q1 + q2),
            "my2": l1 * (sp.cos(q2) * d1**2 - sp.sin(q2) * a1) - g * sp.sin(q1 + q2)}
    for name in LINK_PARAMETERS:
        entry = y[1, names[f"{name}2"]]
        expected = hand.get(f"{name}2", 0)
        assert sp.simplify(sp.expand_trig(entry - expected)) == 0, (name, entry)
    # link 2's parameters do not act on tau_2 through link 1's columns
    assert all(y[1, names[f"{name}1"]] == 0 for name in LINK_PARAMETERS)
    tau = sp.Matrix(model.dynamics("newton-euler").inverse_dynamics)
    assert sp.simplify(sp.expand_trig(y * sp.Matrix(reg.values) - tau).applyfunc(sp.expand)) == sp.zeros(2, 1)


def test_every_joints_friction_columns_on_request():
    """friction="all": the thesis arm (no Coulomb friction in its file) gains a
    Coulomb column per joint, worth 0, after its viscous one; the columns
    are dq_j and sign(dq_j) of their joint only, and Y pi is unchanged."""
    model = derive_model(load_description(ROOT / "robots" / "enp3dof.yaml"))
    plain = derive_regressor(model.desc, model.kin)
    full = derive_regressor(model.desc, model.kin, friction="all")
    assert [n for n in full.names if n not in plain.names] == ["fc1", "fc2", "fc3"]
    assert full.names[30:] == ("ia1", "fv1", "fc1", "ia2", "fv2", "fc2", "ia3", "fv3", "fc3")
    y_of = lambdify_matrix([model.q, model.dq, model.ddq, model.p], full.matrix)
    p = NumericModel(model).default_p()
    pi = lambdify_matrix([model.p], full.values)(p).ravel()
    q, dq, ddq = np.array([0.3, -0.2, 0.5]), np.array([0.7, -1.1, 0.2]), np.array([1.0, 2.0, -3.0])
    y = y_of(q, dq, ddq, p)
    for j in range(3):
        np.testing.assert_array_equal(y[:, full.names.index(f"fc{j + 1}")], np.eye(3)[j] * np.sign(dq[j]))
        np.testing.assert_array_equal(y[:, full.names.index(f"fv{j + 1}")], np.eye(3)[j] * dq[j])
        assert pi[full.names.index(f"fc{j + 1}")] == 0.0
    tau = NumericModel(model).evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq).ravel()
    assert np.abs(y @ pi - tau).max() <= 1e-12 * np.abs(tau).max()
    with pytest.raises(ValueError, match="friction must be one of"):
        derive_regressor(model.desc, model.kin, friction="some")


@pytest.mark.parametrize("robot", ROBOTS)
def test_point_mass_basis_is_a_payload_at_the_tool(regressors, robot):
    """Y_n basis * m equals the torque change of a point mass m at the tool
    origin computed by Pinocchio: the oracle model with a body of mass m and
    no inertia appended at the tool placement."""
    from generator.derive.dynamics.regressor import point_mass_parameters

    model, reg, y_of, _ = regressors(robot)
    p = NumericModel(model).default_p()
    subs = dict(zip(model.p, p))
    basis = np.array([float(sp.sympify(v).subs(subs)) for v in point_mass_parameters(model.desc)])
    path = ROOT / "robots" / f"{robot}.yaml"
    plain = oracle.build_pinocchio_model(path)
    loaded = oracle.build_pinocchio_model(path)
    mass = 0.7
    loaded.appendBodyToJoint(loaded.njoints - 1, pin.Inertia(mass, np.zeros(3), np.zeros((3, 3))),
                             oracle.tool_placement(path))
    first = 10 * (reg.links - 1)
    for q, dq, ddq in states(model.desc.dof, 5, 77):
        change = pin.rnea(loaded, loaded.createData(), q, dq, ddq) - pin.rnea(plain, plain.createData(), q, dq, ddq)
        predicted = y_of(q, dq, ddq, p)[:, first:first + 10] @ basis * mass
        assert np.abs(predicted - change).max() <= 1e-10 * max(1.0, np.abs(change).max())
