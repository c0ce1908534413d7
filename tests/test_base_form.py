"""The recursions in base parameters (generator.derive.dynamics.base_form),
which the specialised kernels use: with the regrouped link parameters pi',
Newton-Euler and the CRBA give Pinocchio's tau and M (a model this test
builds from the robot file), with fewer non-zero link parameters."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import sympy as sp

from generator.derive.dynamics.base_form import link_bodies, regrouped_values
from generator.derive.dynamics.chain import joint_frames
from generator.derive.dynamics.crba import crba_mass_matrix
from generator.derive.dynamics.newton_euler import newton_euler
from generator.derive.model import derive_regressor_model

from .pinocchio_oracle import build_pinocchio_model

ROBOTS = Path(__file__).resolve().parents[1] / "robots"


@pytest.mark.parametrize("robot,standard,regrouped", [("enp3dof", 16, 8), ("puma560", 34, 20), ("ur5", None, None)])
def test_regrouped_recursions_equal_pinocchio(dynamic_models, robot, standard, regrouped):
    model = dynamic_models(robot)
    desc = model.desc
    reg = derive_regressor_model(model).regressor
    p = desc.parameter_vector()
    values = regrouped_values(reg, (model.q, model.dq, model.ddq, model.p), p)
    assert values is not None
    pi = np.array(sp.Matrix(reg.values[:10 * desc.dof, 0]).xreplace(dict(zip(model.p, p))).tolist(), float).ravel()
    assert np.count_nonzero(values) < np.count_nonzero(pi)
    if standard is not None:
        assert (np.count_nonzero(pi), np.count_nonzero(values)) == (standard, regrouped)
    defaults = dict(zip(model.p, map(sp.Float, p)))
    frames = [f.__class__(**{**f.__dict__, "pre": f.pre.xreplace(defaults), "motion": f.motion.xreplace(defaults)})
              for f in joint_frames(desc)]
    bodies = link_bodies([sp.Float(v) for v in values])
    gravity = sp.Matrix(desc.gravity).xreplace(defaults)
    tau = newton_euler(frames, model.q, model.dq, model.ddq, gravity, bodies=bodies).tau
    mass = crba_mass_matrix(frames, bodies=bodies)
    f_tau = sp.lambdify([model.q, model.dq, model.ddq], tau, "numpy")
    f_mass = sp.lambdify([model.q], mass, "numpy")
    reference = build_pinocchio_model(ROBOTS / f"{robot}.yaml")
    reference.armature = np.zeros(reference.nv)
    data = reference.createData()
    rng = np.random.default_rng(5)
    for _ in range(10):
        q, dq, ddq = rng.uniform(-np.pi, np.pi, desc.dof), rng.uniform(-2, 2, desc.dof), rng.uniform(-5, 5, desc.dof)
        expected = pin.rnea(reference, data, q, dq, ddq)
        np.testing.assert_allclose(np.asarray(f_tau(q, dq, ddq), float).ravel(), expected,
                                   rtol=0, atol=1e-10 * max(1.0, float(np.abs(expected).max())))
        m = pin.crba(reference, data, q)
        m = np.triu(m) + np.triu(m, 1).T
        np.testing.assert_allclose(np.asarray(f_mass(q), float), m, rtol=0, atol=1e-11 * max(1.0, float(np.abs(m).max())))


def test_a_regrouping_that_does_not_reproduce_the_torques_is_refused(dynamic_models, monkeypatch):
    """The check on fresh states: a split that drops an identifiable column fails it."""
    from generator.identify import base

    model = dynamic_models("enp3dof")
    reg = derive_regressor_model(model).regressor
    real_split = base.split_columns

    def lossy(w):
        independent, dependent, zero = real_split(w)
        return independent[1:], dependent + independent[:1], zero

    monkeypatch.setattr(base, "split_columns", lossy)
    assert regrouped_values(reg, (model.q, model.dq, model.ddq, model.p), model.desc.parameter_vector()) is None
