"""Dynamics: thesis formulas, both formulations, named checks, gains.

Exact symbolic comparisons use :func:`generator.derive.simplify.is_trig_zero`
(remainder modulo sin^2 + cos^2 - 1: a decision procedure, not a heuristic).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from generator.verify.checks import CheckReport, require_checked, run_checks
from generator.describe import parse_description
from generator.derive.dynamics.chain import pseudo_inertia
from generator.derive.dynamics.lagrange import derive_lagrange
from generator.derive.dynamics.newton_euler import derive_newton_euler
from generator.errors import DescriptionError, ModelCheckError
from generator.control.gains import controller_gains, max_diagonal_inertia
from generator.derive.model import NumericModel
from generator.derive.simplify import is_trig_zero

ROBOTS = Path(__file__).resolve().parents[1] / "robots"
ALL = ("planar2r", "enp3dof", "scara", "puma560")


@pytest.fixture(scope="module")
def models(dynamic_models):
    return dynamic_models


@pytest.fixture(scope="module")
def thesis(models):
    model = models("enp3dof")
    s = {p.name: p.symbol for p in model.desc.parameters}
    return model, s


# ---------------------------------------------------------------- thesis arm


def test_pseudo_inertia_matrices_are_thesis_III_18(thesis):
    """III-18a..c, built from the thesis' own tensors diag(0, 0, I_i) (III-25)."""
    _, s = thesis
    m1, m2, m3, lg1, lg2, lg3, h = (s[k] for k in ("m1", "m2", "m3", "lg1", "lg2", "lg3", "h"))
    I1, I2, I3 = s["I1"], s["I2"], s["I3"]
    H1 = pseudo_inertia(m1, sp.Matrix([0, 0, -lg1]), sp.diag(0, 0, I1))
    H2 = pseudo_inertia(m2, sp.Matrix([lg2, 0, h]), sp.diag(0, 0, I2))
    H3 = pseudo_inertia(m3, sp.Matrix([lg3, 0, 0]), sp.diag(0, 0, I3))
    expected1 = sp.Matrix([[I1 / 2, 0, 0, 0], [0, I1 / 2, 0, 0],
                           [0, 0, m1 * lg1**2 - I1 / 2, -m1 * lg1], [0, 0, -m1 * lg1, m1]])
    expected2 = sp.Matrix([[m2 * lg2**2 + I2 / 2, 0, m2 * lg2 * h, m2 * lg2], [0, I2 / 2, 0, 0],
                           [m2 * lg2 * h, 0, m2 * h**2 - I2 / 2, m2 * h], [m2 * lg2, 0, m2 * h, m2]])
    expected3 = sp.Matrix([[m3 * lg3**2 + I3 / 2, 0, 0, m3 * lg3], [0, I3 / 2, 0, 0],
                           [0, 0, -I3 / 2, 0], [m3 * lg3, 0, 0, m3]])
    for got, want in ((H1, expected1), (H2, expected2), (H3, expected3)):
        assert sp.simplify(got - want) == sp.zeros(4, 4)


@pytest.mark.parametrize("method", ["lagrange", "newton-euler"])
def test_thesis_mass_matrix_entries(thesis, method):
    """M33, M23 (III-19) exactly; M22 with both I2 and I3."""
    model, s = thesis
    M = sp.Matrix(model.dynamics(method).M)
    q1, q2, q3 = model.q
    I2, I3, m2, m3, l2, lg2, lg3 = (s[k] for k in ("I2", "I3", "m2", "m3", "l2", "lg2", "lg3"))
    M33 = I3 + m3 * lg3**2
    M23 = I3 + m3 * lg3**2 + m3 * l2 * lg3 * sp.cos(q3)
    M22_printed = I2 + m2 * lg2**2 + 2 * l2 * m3 * lg3 * sp.cos(q3) + m3 * l2**2 + m3 * lg3**2
    assert is_trig_zero(M[2, 2] - M33, model.q)
    assert is_trig_zero(M[1, 2] - M23, model.q)
    assert is_trig_zero(M[2, 1] - M23, model.q)
    assert is_trig_zero(M[1, 1] - (M22_printed + I3), model.q)
    # the printed M22 of III-19 lacks I3: a typo of the thesis
    assert not is_trig_zero(M[1, 1] - M22_printed, model.q)
    assert sp.simplify(M[1, 1] - M22_printed - I3) == 0


@pytest.mark.parametrize("method", ["lagrange", "newton-euler"])
def test_thesis_gravity_vector_III_21(thesis, method):
    model, s = thesis
    g = sp.Matrix(model.dynamics(method).g)
    _, q2, q3 = model.q
    g0, m2, m3, l2, lg2, lg3 = (s[k] for k in ("g0", "m2", "m3", "l2", "lg2", "lg3"))
    expected = sp.Matrix([
        0,
        -g0 * (m2 * sp.cos(q2) * lg2 + m3 * sp.cos(q2) * l2 + m3 * sp.cos(q2 + q3) * lg3),
        -m3 * g0 * sp.cos(q2 + q3) * lg3,
    ])
    for got, want in zip(g, expected):
        assert is_trig_zero(got - want, model.q)


def test_thesis_h_equals_literal_triple_sum_I_53(thesis):
    """Our recursive W_k equals the literal double derivative sum of I-53."""
    model, _ = thesis
    desc, kin = model.desc, model.kin
    from generator.derive.dynamics.lagrange import link_pseudo_inertias

    H = link_pseudo_inertias(desc)
    n = desc.dof
    T = [sp.Matrix(f) for f in kin.frames]
    h_literal = []
    for i in range(n):
        total = sp.Integer(0)
        for j in range(n):
            for m in range(n):
                for k in range(max(i, j, m), n):
                    d2 = T[k + 1].diff(kin.q[j]).diff(kin.q[m])
                    d1 = T[k + 1].diff(kin.q[i])
                    total += (d2 * H[k] * d1.T).trace() * kin.dq[j] * kin.dq[m]
        h_literal.append(total)
    h = model.dynamics("lagrange").h
    for got, want in zip(h, h_literal):
        assert is_trig_zero(got - want, model.q)


def test_literal_I_52_mass_matrix(thesis):
    """M_ij by the literal trace formula I-52 with sympy derivatives."""
    model, _ = thesis
    from generator.derive.dynamics.lagrange import link_pseudo_inertias

    H = link_pseudo_inertias(model.desc)
    T = [sp.Matrix(f) for f in model.kin.frames]
    M = model.dynamics("newton-euler").M
    n = model.desc.dof
    for i in range(n):
        for j in range(n):
            value = sum(
                ((T[k + 1].diff(model.q[j]) * H[k] * T[k + 1].diff(model.q[i]).T).trace()
                 for k in range(max(i, j), n)),
                sp.Integer(0),
            )
            assert is_trig_zero(M[i, j] - value, model.q)


def test_planar2r_textbook_closed_forms(models):
    """Spong, Hutchinson, Vidyasagar (2006) 7.4: M, C (Christoffel), g."""
    model = models("planar2r")
    s = {p.name: p.symbol for p in model.desc.parameters}
    q1, q2 = model.q
    dq1, dq2 = model.dq
    m1, m2, l1, lc1, lc2, I1, I2, g0 = (s[k] for k in ("m1", "m2", "l1", "lc1", "lc2", "I1", "I2", "g0"))
    d11 = m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * sp.cos(q2)) + I1 + I2
    d12 = m2 * (lc2**2 + l1 * lc2 * sp.cos(q2)) + I2
    d22 = m2 * lc2**2 + I2
    hh = -m2 * l1 * lc2 * sp.sin(q2)
    C = sp.Matrix([[hh * dq2, hh * dq2 + hh * dq1], [-hh * dq1, 0]])
    g = sp.Matrix([(m1 * lc1 + m2 * l1) * g0 * sp.cos(q1) + m2 * lc2 * g0 * sp.cos(q1 + q2),
                   m2 * lc2 * g0 * sp.cos(q1 + q2)])
    for method in ("lagrange", "newton-euler"):
        dyn = model.dynamics(method)
        for got, want in zip(dyn.M, sp.Matrix([[d11, d12], [d12, d22]])):
            assert is_trig_zero(got - want, model.q)
        for got, want in zip(dyn.C, C):
            assert is_trig_zero(got - want, model.q)
        for got, want in zip(dyn.g, g):
            assert is_trig_zero(got - want, model.q)


# ------------------------------------------------------------- cross-checks


@pytest.mark.parametrize("name", ["planar2r", "enp3dof", "scara"])
def test_symbolic_equality_small_robots(models, name):
    model = models(name)
    lag, ne = model.dynamics("lagrange"), model.dynamics("newton-euler")
    for a, b in ((lag.M, ne.M), (lag.h, ne.h), (lag.g, ne.g), (lag.C, ne.C)):
        for x, y in zip(a, b):
            assert is_trig_zero(x - y, model.q)
    assert is_trig_zero(lag.kinetic - ne.kinetic, model.q)
    assert is_trig_zero(lag.potential - ne.potential, model.q)


@pytest.mark.slow
@pytest.mark.parametrize("name", ALL)
def test_all_named_checks_pass(models, name):
    report = run_checks(models(name), samples=50, seed=0)
    assert report.passed, report.format()
    names = {r.name for r in report.results}
    assert "lagrange_equals_newton_euler_numeric" in names
    assert ("lagrange_equals_newton_euler_symbolic" in names) == (models(name).desc.dof <= 4)
    require_checked(report)  # does not raise


def test_a_wrong_model_fails_the_checks(models):
    """The checks can fail: corrupt one entry of the Newton-Euler M."""
    import dataclasses

    model = models("planar2r")
    ne = model.dynamics("newton-euler")
    M = sp.Matrix(ne.M)
    M[0, 1] = M[0, 1] * sp.Rational(1001, 1000)
    broken = dataclasses.replace(model, newton_euler=dataclasses.replace(ne, M=sp.ImmutableMatrix(M)))
    report = run_checks(broken, samples=10)
    assert not report.passed
    failed = {r.name for r in report.results if not r.passed}
    assert "lagrange_equals_newton_euler_symbolic" in failed
    assert "lagrange_equals_newton_euler_numeric" in failed
    with pytest.raises(ModelCheckError, match="lagrange_equals_newton_euler_numeric"):
        require_checked(report)
    assert "FAIL" in report.format()


def test_check_report_counts():
    from generator.verify.checks import CheckResult

    report = CheckReport("x", (CheckResult("a", True, "ok"), CheckResult("b", False, "bad")))
    assert not report.passed
    assert report.failures == ["b: bad"]
    assert report.format().splitlines()[-1] == "1 passed, 1 failed"


# --------------------------------------------------------- numeric behaviour


@pytest.mark.parametrize("name", ALL)
def test_forward_dynamics_inverts_inverse_dynamics(models, name):
    nm = NumericModel(models(name))
    rng = np.random.default_rng(3)
    desc = models(name).desc
    for _ in range(10):
        q = np.array([rng.uniform(max(j.limits.lower, -3), min(j.limits.upper, 3)) for j in desc.joints])
        dq, ddq = rng.uniform(-1, 1, desc.dof), rng.uniform(-2, 2, desc.dof)
        tau = nm.evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq).ravel()
        back = nm.evaluate("forward_dynamics", q=q, dq=dq, tau=tau).ravel()
        np.testing.assert_allclose(back, ddq, rtol=1e-10, atol=1e-10)


def test_drive_terms_are_reflected_through_the_gear(models):
    """I-75: M + Gr^2 Ma on the diagonal, V + Gr^2 Va as viscous damping."""
    model = models("enp3dof")
    nm = NumericModel(model)
    q = [0.3, -0.4, 0.5]
    rigid = NumericModel(model).evaluate("mass_matrix", q=q) - 65.5**2 * 7.1e-6 * np.eye(3)
    lag = sp.lambdify([model.q, model.p], model.dynamics("lagrange").M)
    np.testing.assert_allclose(rigid, np.array(lag(q, model.desc.parameter_vector()), float), atol=1e-15)
    friction = nm.evaluate("friction", dq=[1.0, -2.0, 0.5]).ravel()
    np.testing.assert_allclose(friction, 65.5**2 * 3.5e-6 * np.array([1.0, -2.0, 0.5]), rtol=1e-14)


def test_coulomb_friction_levels(models):
    """PUMA joint 1: +|G| Tc+ for positive velocity, -|G| Tc- for negative, 0 at rest."""
    nm = NumericModel(models("puma560"))
    damping = 62.6111**2 * 1.48e-3
    up = nm.evaluate("friction", dq=[1e-3, 0, 0, 0, 0, 0]).ravel()[0]
    down = nm.evaluate("friction", dq=[-1e-3, 0, 0, 0, 0, 0]).ravel()[0]
    rest = nm.evaluate("friction", dq=[0, 0, 0, 0, 0, 0]).ravel()[0]
    assert up == pytest.approx(62.6111 * 0.395 + damping * 1e-3, rel=1e-12)
    assert down == pytest.approx(-62.6111 * 0.435 - damping * 1e-3, rel=1e-12)
    assert rest == 0.0


def test_negative_coulomb_friction_is_rejected(tmp_path):
    text = (ROBOTS / "planar2r.yaml").read_text().replace("coulomb: 0.1", "coulomb: -0.1", 1)
    with pytest.raises(DescriptionError, match=r"joints\[0\]\.friction\.coulomb.*must not be negative"):
        parse_description(text, source="bad.yaml")


def test_lagrange_and_newton_euler_accept_unsimplified_mode(models):
    model = models("planar2r")
    raw_l = derive_lagrange(model.desc, model.kin, simplify=False)
    raw_n = derive_newton_euler(model.desc, model.kin, simplify=False)
    for x, y in zip(raw_l.M, raw_n.M):
        assert is_trig_zero(x - y, model.q)


# ------------------------------------------------------------------- gains


def test_gains_reproduce_thesis_joint_3(models):
    """Tables 4.3 and 4.4, joint 3 (a_3 = I3 + m3 lg3^2 does not depend on q)."""
    model = models("enp3dof")
    pd = controller_gains(model, "pd", 50.0)
    pid = controller_gains(model, "pid", 50.0)
    assert pd[2].kp == pytest.approx(103.9186, abs=5e-5)
    assert pd[2].kd == pytest.approx(4.1417, abs=5e-5)
    assert pid[2].kp == pytest.approx(311.7558, abs=5e-5)
    assert pid[2].ki == pytest.approx(5.1959e3, abs=0.05)
    assert pid[2].kd == pytest.approx(6.22, abs=5e-3)


def test_gains_joint_2_maximum_is_at_stretched_elbow(models):
    """M22 = c + 2 m3 l2 lg3 cos q3 is largest at q3 = 0: a_2 exact."""
    model = models("enp3dof")
    p = model.desc.parameter_defaults
    expected = (p["I2"] + p["I3"] + p["m2"] * p["lg2"] ** 2 + p["m3"] * (p["l2"] + p["lg3"]) ** 2)
    bound = max_diagonal_inertia(model, 1)
    assert bound.value == pytest.approx(expected, rel=1e-12)
    assert bound.q[2] == pytest.approx(0.0, abs=1e-6)
    assert bound.variables == ("q3",)


def test_gains_joint_1_maximum_matches_dense_search(models):
    model = models("enp3dof")
    bound = max_diagonal_inertia(model, 0)
    f = sp.lambdify([model.q, model.p], sp.Matrix(model.dynamics("lagrange").M)[0, 0])
    grid = np.linspace(-np.pi, np.pi, 181)
    p = model.desc.parameter_vector()
    dense = max(f([0.0, a, b], p) for a in grid for b in grid)
    assert bound.value >= dense - 1e-12
    assert bound.value == pytest.approx(dense, rel=1e-3)


def test_gains_ctc_and_formulas(models):
    model = models("enp3dof")
    ctc = controller_gains(model, "ctc", 50.0, zeta=1.0)
    assert [(g.kp, g.kd) for g in ctc] == [(2500.0, 100.0)] * 3  # IV.6: Kp = 2500, Kd = 100
    pd = controller_gains(model, "pd", 20.0, zeta=0.7)
    armature = 65.5**2 * 7.1e-6
    damping = 65.5**2 * 3.5e-6
    for g in pd:
        assert g.inertia == pytest.approx(g.a + armature, rel=1e-14)
        assert g.kp == pytest.approx(g.inertia * 400.0, rel=1e-14)
        assert g.kd == pytest.approx(2 * 0.7 * g.inertia * 20.0 - damping, rel=1e-14)
    with pytest.raises(ValueError):
        controller_gains(model, "lqr", 50.0)
    with pytest.raises(ValueError):
        controller_gains(model, "pd", -1.0)


@pytest.mark.parametrize("name", ["planar2r", "enp3dof", "scara"])
def test_trace_form_christoffel_equals_the_definition(models, name):
    """C from the trace form (Lagrange) and by polarisation (Newton-Euler)
    equal the Christoffel symbols of the first kind computed from M."""
    from generator.derive.dynamics.model import christoffel_matrix

    model = models(name)
    for method in ("lagrange", "newton-euler"):
        dyn = model.dynamics(method)
        reference = christoffel_matrix(sp.Matrix(dyn.M), model.q, model.dq)
        for got, want in zip(dyn.C, reference):
            assert is_trig_zero(got - want, model.q)


def test_trace_form_christoffel_equals_the_definition_numerically_on_puma(models):
    from generator.derive.dynamics.model import christoffel_matrix
    from generator.derive.numeric import lambdify_matrix

    model = models("puma560")
    dyn = model.dynamics("newton-euler")
    reference = lambdify_matrix([model.q, model.dq, model.p], christoffel_matrix(sp.Matrix(dyn.M), model.q, model.dq))
    ours = [lambdify_matrix([model.q, model.dq, model.p], model.dynamics(m).C) for m in ("lagrange", "newton-euler")]
    rng = np.random.default_rng(60)
    p = model.desc.parameter_vector()
    for _ in range(5):
        q, dq = rng.uniform(-2, 2, 6), rng.uniform(-2, 2, 6)
        ref = reference(q, dq, p)
        for f in ours:
            np.testing.assert_allclose(f(q, dq, p), ref, rtol=1e-11, atol=1e-11)
