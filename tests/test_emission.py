"""Emission-layer transformations: CRBA mass matrix, trigonometric
reduction, numeric constants kept as symbols. Each is an exact identity;
these tests prove it on the shipped robots (the compiled kernels built from
them are compared with the model in test_codegen)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from generator.describe import load_description
from generator.derive.dynamics.chain import joint_frames
from generator.derive.dynamics.crba import crba_mass_matrix
from generator.emit.kernels import dynamics_chain
from generator.emit.trig import reduce_trig
from generator.derive.model import NumericModel, derive_model
from generator.derive.numeric import lambdify_matrix
from generator.derive.simplify import is_trig_zero

ROBOTS = Path(__file__).resolve().parents[1] / "robots"
NAMES = sorted(p.stem for p in ROBOTS.glob("*.yaml"))


@pytest.mark.parametrize("name", NAMES)
def test_crba_equals_the_model_mass_matrix(name):
    desc = load_description(ROBOTS / f"{name}.yaml")
    model = derive_model(desc)
    crba = crba_mass_matrix(joint_frames(desc), model.dynamics("newton-euler").armature)
    assert crba == crba.T
    f = lambdify_matrix([model.q, model.p], crba)
    numeric = NumericModel(model)
    rng = np.random.default_rng(21)
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, desc.dof)
        p = desc.parameter_vector() * rng.uniform(0.8, 1.2, len(desc.parameters))
        reference = numeric.evaluate("mass_matrix", q=q, p=p)
        assert np.max(np.abs(f(q, p) - reference)) <= 1e-12 * max(1.0, np.max(np.abs(reference)))


@pytest.mark.parametrize("name", ["planar2r", "enp3dof"])
def test_crba_equals_the_model_mass_matrix_exactly(name):
    desc = load_description(ROBOTS / f"{name}.yaml")
    model = derive_model(desc)
    crba = crba_mass_matrix(joint_frames(desc), model.dynamics("newton-euler").armature)
    M = model.dynamics("lagrange").mass_matrix
    for i in range(desc.dof):
        for j in range(desc.dof):
            assert is_trig_zero(sp.expand(crba[i, j] - M[i, j]), model.q), (i, j)


def test_trig_reduction_leaves_one_call_pair_per_angle():
    q1, q2, q3 = sp.symbols("q1 q2 q3")
    entries = [sp.sin(q1 + q2), sp.cos(2 * q1) * q3, sp.cos(q1 - q2 + sp.pi / 3), sp.sin(q1 * q2),
               sp.sin(q2 - 3 * q1), sp.cos(q1 + q2 + q3) + sp.sin(q3)]
    prelude, reduced, names = reduce_trig(entries, [q1, q2, q3])
    calls = set()
    for _, rhs in prelude:
        calls |= rhs.atoms(sp.sin, sp.cos)
    assert calls == {sp.sin(q1), sp.cos(q1), sp.sin(q2), sp.cos(q2), sp.sin(q3), sp.cos(q3)}
    assert sp.sin(q1 * q2) in reduced[3].atoms(sp.sin)  # not a combination of angles: still a call
    values = {q1: sp.Float(0.7), q2: sp.Float(-1.3), q3: sp.Float(2.1)}
    env = dict(values)
    for symbol, rhs in prelude:
        env[symbol] = sp.Float(rhs.xreplace(env).evalf(20), 20)
    for original, rewritten in zip(entries, reduced):
        assert float(sp.N(rewritten.xreplace(env))) == pytest.approx(float(sp.N(original.xreplace(values))), abs=1e-14)
    again, _, again_names = reduce_trig(list(reversed(entries)), [q1, q2, q3])
    assert again == prelude and again_names == names  # canonical order, whatever the input order


def test_trig_reduction_is_a_no_op_without_angles():
    x = sp.Symbol("x")
    assert reduce_trig([sp.sin(x)], []) == ([], [sp.sin(x)], {})


@pytest.mark.parametrize("name", NAMES)
def test_dynamics_chain_keeps_numbers_as_symbols(name):
    desc = load_description(ROBOTS / f"{name}.yaml")
    chain = dynamics_chain(desc)
    originals = joint_frames(desc)
    for frame, original in zip(chain.frames, originals):
        for matrix in (frame.pre, frame.motion, frame.com, frame.inertia):
            for entry in matrix:
                assert not (entry.is_Number and entry not in (0, 1, -1)), entry
        values = {s: sp.Float(v, 30) for s, v in chain.constants.items()}
        for ours, theirs in ((frame.pre, original.pre), (frame.inertia, original.inertia)):
            difference = (ours.xreplace(values) - theirs).applyfunc(lambda e: sp.N(e, 20))
            assert all(abs(complex(e.subs({s: 0.3 for s in e.free_symbols}))) < 1e-15 for e in difference)
