"""Physical consistency of inertial parameters (issue 13): the pseudo-inertia
of a uniform box computed by hand and by Pinocchio (``pinocchio.Inertia``,
``pinocchio.PseudoInertia``, built here from the box's mass, centre and
inertia), the consistency report on every shipped robot and on planted
inconsistent links, the log-Cholesky map against Pinocchio's
``LogCholeskyParameters``, and the consistent estimate on the thesis arm
with synthetic, seeded data."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from generator.derive.dynamics.chain import joint_frames
from generator.derive.dynamics.regressor import derive_regressor, standard_values
from generator.derive.model import NumericModel, derive_model
from generator.derive.numeric import lambdify_matrix
from generator.describe import load_description
from generator.identify import physical as ph
from generator.identify.base import random_states

ROOT = Path(__file__).resolve().parents[1]
ROBOTS = sorted(p.stem for p in (ROOT / "robots").glob("*.yaml"))
#: Pinocchio's dynamic parameters are [m, mc, Ixx, Ixy, Iyy, Ixz, Iyz, Izz]: ours from theirs
FROM_PINOCCHIO = [0, 1, 2, 3, 4, 5, 7, 6, 8, 9]


def box(mass: float, sides: tuple[float, float, float], centre: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(pi, J) of a uniform box with axis-aligned sides centred at ``centre``,
    by hand: second moment m/12 diag(a^2, b^2, c^2) about the centre, moved by
    m c c^T; inertia m/12 (b^2 + c^2, ...) moved by the parallel-axis theorem."""
    a, b, c = sides
    second = mass / 12.0 * np.diag([a * a, b * b, c * c]) + mass * np.outer(centre, centre)
    j = np.zeros((4, 4))
    j[:3, :3], j[:3, 3], j[3, :3], j[3, 3] = second, mass * centre, mass * centre, mass
    inertia = mass / 12.0 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b])
    inertia += mass * (centre @ centre * np.eye(3) - np.outer(centre, centre))
    pi = np.array([mass, *(mass * centre), inertia[0, 0], inertia[0, 1], inertia[0, 2], inertia[1, 1],
                   inertia[1, 2], inertia[2, 2]])
    return pi, j


def with_inertia_at_com(mass: float, centre: np.ndarray, inertia_c: np.ndarray) -> np.ndarray:
    """pi of a link from its mass, centre and inertia about the centre (hand parallel axis)."""
    inertia = inertia_c + mass * (centre @ centre * np.eye(3) - np.outer(centre, centre))
    return np.array([mass, *(mass * centre), inertia[0, 0], inertia[0, 1], inertia[0, 2], inertia[1, 1],
                     inertia[1, 2], inertia[2, 2]])


def test_pseudo_inertia_of_a_uniform_box_by_hand_and_by_pinocchio():
    centre = np.array([0.1, -0.25, 0.4])
    pi, j = box(3.5, (0.2, 0.5, 0.9), centre)
    assert np.allclose(ph.pseudo_inertia(pi), j, rtol=0, atol=1e-14)
    assert np.allclose(ph.link_parameters(j), pi, rtol=0, atol=1e-14)
    inertia_c = 3.5 / 12.0 * np.diag([0.5**2 + 0.9**2, 0.2**2 + 0.9**2, 0.2**2 + 0.5**2])
    theirs = pin.Inertia(3.5, centre, inertia_c).toDynamicParameters()
    assert np.allclose(theirs[FROM_PINOCCHIO], pi, rtol=0, atol=1e-14)
    assert np.allclose(pin.PseudoInertia.FromDynamicParameters(theirs).toMatrix(), ph.pseudo_inertia(pi),
                       rtol=0, atol=1e-14)
    assert ph.link_report(pi, 1).consistent


def _nominal_pi(robot: str) -> np.ndarray:
    desc = load_description(ROOT / "robots" / f"{robot}.yaml")
    values = standard_values(joint_frames(desc))
    subs = {p.symbol: p.default for p in desc.parameters}
    return np.array([float(v.subs(subs)) for v in values])


@pytest.mark.parametrize("robot", ROBOTS)
def test_nominal_parameters_are_physical(robot):
    """J_i is positive semidefinite for every shipped robot at its defaults
    (the thesis' rods diag(0, I, I) exactly on the boundary); the only
    violation is the massless first link of the Puma 560 (Armstrong et al.
    give it no mass: none is needed, its centre of mass is on the axis)."""
    reports = ph.consistency(_nominal_pi(robot))
    for r in reports:
        assert "pseudo-inertia" not in r.violations and "triangle" not in r.violations, r.describe()
        assert r.min_eigenvalue >= -1e-12
    expected = {(1, ("mass",))} if robot == "puma560" else set()
    assert {(r.link, r.violations) for r in reports if not r.consistent} == expected


def test_planted_inconsistent_links_are_named():
    pi = _nominal_pi("enp3dof")
    negative = pi.copy()
    negative[10] = -1.37  # link 2's mass
    reports = ph.consistency(negative)
    assert [r.link for r in reports if not r.consistent] == [2]
    assert "mass" in reports[1].violations and "pseudo-inertia" in reports[1].violations
    broken = pi.copy()  # link 3: principal moments 0.01 + 0.01 < 0.05 at the centre of mass
    broken[20:30] = with_inertia_at_com(0.425, np.array([0.14, 0.0, 0.0]), np.diag([0.01, 0.01, 0.05]))
    reports = ph.consistency(broken)
    assert [(r.link, r.violations) for r in reports if not r.consistent] == [(3, ("pseudo-inertia", "triangle"))]
    assert reports[2].triangle[0] == pytest.approx(0.01 + 0.01 - 0.05, abs=1e-12)
    within = pi.copy()  # a rounding-size breach is inside the relative tolerance
    within[20:30] = with_inertia_at_com(0.425, np.array([0.14, 0.0, 0.0]), np.diag([0.01, 0.02, 0.03 + 1e-13]))
    assert all(r.consistent for r in ph.consistency(within))


def test_log_cholesky_round_trip_and_positive_definite():
    rng = np.random.default_rng(0)
    for _ in range(200):
        theta = rng.normal(scale=1.0, size=10)
        j = ph.log_cholesky_pseudo_inertia(theta)
        assert np.linalg.eigvalsh(j)[0] > 0.0
        assert np.allclose(j, pin.LogCholeskyParameters(theta).toPseudoInertia().toMatrix(), rtol=1e-13,
                           atol=1e-13 * np.abs(j).max())
        pi = ph.link_parameters(j)
        assert ph.link_report(pi, 1).consistent
        assert np.abs(ph.log_cholesky_parameters(pi) - theta).max() <= 1e-12
    theta = rng.normal(size=10)
    step = 1e-6
    numeric = np.array([(ph.link_parameters(ph.log_cholesky_pseudo_inertia(theta + step * e))
                         - ph.link_parameters(ph.log_cholesky_pseudo_inertia(theta - step * e))) / (2 * step)
                        for e in np.eye(10)]).T
    assert np.allclose(ph.log_cholesky_jacobian(theta), numeric, rtol=0, atol=1e-7)
    with pytest.raises(ValueError, match="not positive definite"):
        ph.log_cholesky_parameters(_nominal_pi("enp3dof")[20:30])  # a rod: J singular


@pytest.fixture(scope="module")
def thesis_arm():
    model = derive_model(load_description(ROOT / "robots" / "enp3dof.yaml"))
    reg = derive_regressor(model.desc, model.kin)
    y_of = lambdify_matrix([model.q, model.dq, model.ddq, model.p], reg.matrix)
    numeric = NumericModel(model)
    p = numeric.default_p()
    truth = np.asarray(lambdify_matrix([model.p], reg.values)(p), float).ravel()

    def data(count: int, seed: int, noise: float) -> tuple[np.ndarray, np.ndarray]:
        states = random_states(3, count, seed)
        w = np.vstack([y_of(q, dq, ddq, p) for q, dq, ddq in zip(*states)])
        tau = np.concatenate([numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq).ravel()
                              for q, dq, ddq in zip(*states)])
        return w, tau + noise * np.random.default_rng(seed + 1).standard_normal(tau.size)

    prior = truth * (1.0 + 0.2 * np.random.default_rng(1).uniform(-1.0, 1.0, truth.size))  # CAD-like, 20 %
    return reg, truth, prior, data


def _ols_cost(w, tau, prior):
    ols = ph.anchored_least_squares(w, tau, prior)
    return ols, float(np.sum((w @ ols - tau) ** 2))


def test_consistent_estimate_fits_as_well_as_least_squares(thesis_arm):
    """200 states, 0.05 N m noise: the consistent fit's residual within 3 % of
    the unconstrained one, every link consistent, the drive terms >= 0, and
    the identifiable torque model close to the truth at fresh states."""
    reg, truth, prior, data = thesis_arm
    w, tau = data(200, 3, 0.05)
    _, ols_cost = _ols_cost(w, tau, prior)
    est = ph.consistent_estimate(w, tau, reg.names, reg.links, prior, max_evaluations=200)
    assert est.cost <= 1.03 * ols_cost, (est.cost, ols_cost)
    assert all(r.consistent for r in est.links), [r.describe() for r in est.links]
    assert np.all(est.pi[30:] >= 0.0)
    w_new, tau_new = data(50, 9, 0.0)
    assert np.abs(w_new @ est.pi - tau_new).max() <= 0.05 * np.abs(tau_new).max()


def test_consistent_estimate_where_least_squares_is_not(thesis_arm):
    """12 states, 0.5 N m noise: the least-squares estimate breaks the
    triangle inequality of some link; the consistent one keeps every link
    physical and the residual stays within 50 % of it."""
    reg, truth, prior, data = thesis_arm
    w, tau = data(12, 5, 0.5)
    ols, ols_cost = _ols_cost(w, tau, prior)
    assert any(not r.consistent for r in ph.consistency(ols, 3))
    est = ph.consistent_estimate(w, tau, reg.names, reg.links, prior, max_evaluations=200)
    assert all(r.consistent for r in est.links)
    assert est.cost <= 1.5 * ols_cost
    assert np.all(np.isfinite(est.pi))


def test_bad_shapes_are_refused():
    with pytest.raises(ValueError, match="do not fit"):
        ph.consistent_estimate(np.zeros((6, 10)), np.zeros(5), ["m1"] * 10, 1, np.zeros(10))
    with pytest.raises(ValueError, match="finite"):
        ph.consistent_estimate(np.full((6, 10), np.nan), np.zeros(6), ["m1"] * 10, 1, np.zeros(10))
