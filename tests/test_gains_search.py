"""The inertia search of the model-based gains (generator.control.gains) against
a brute force written here: the mass-matrix entries lambdified by SymPy itself
(not the generator's compiler), a dense grid over the joint-limit box, then
successive finer grids around the best point (no optimiser, no gradient)."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from generator.control.gains import _relevant, max_diagonal_inertia



@pytest.fixture(scope="module")
def models(dynamic_models):
    return dynamic_models


def brute_force_max(model, joint: int, drop: int = 0) -> tuple[float, list[str]]:
    """max M_jj over the box of the angles it names (q_1..q_drop set to 0): a
    grid of 121 points per angle, then 40 zooms of 21 points per angle around
    the best, each 4 times narrower (clipped to the box). At most 2 angles."""
    desc = model.desc
    entry = sp.Matrix(model.dynamics("lagrange").M)[joint, joint].subs({s: 0 for s in model.q[:drop]})
    names = sorted((s for s in entry.free_symbols if s in set(model.q)), key=list(model.q).index)
    assert len(names) <= 2
    values = dict(zip(desc.parameter_symbols, desc.parameter_vector()))
    f = sp.lambdify(names, entry.subs(values), "numpy")
    boxes = []
    for s in names:
        limits = desc.joints[list(model.q).index(s)].limits
        boxes.append((max(limits.lower, -np.pi), min(limits.upper, np.pi)))
    if not names:
        return float(f()), []
    lo, hi = np.array(boxes).T

    def best_of(axes):
        points = np.array(list(itertools.product(*axes))).T
        v = np.broadcast_to(f(*points), points.shape[1:])
        k = int(np.argmax(v))
        return float(v[k]), points[:, k]

    value, x = best_of([np.linspace(a, b, 121) for a, b in boxes])
    half = (hi - lo) / 120
    for _ in range(40):
        axes = [np.clip(np.linspace(c - h, c + h, 21), a, b) for c, h, a, b in zip(x, half, lo, hi)]
        v, x_new = best_of(axes)
        if v >= value:
            value, x = v, x_new
        half = half / 4
    return value, [str(s) for s in names]


@pytest.mark.parametrize("joint", [0, 1, 2])
def test_search_finds_the_brute_force_maximum_enp3dof(models, joint):
    model = models("enp3dof")
    dense, names = brute_force_max(model, joint)
    bound = max_diagonal_inertia(model, joint)
    assert list(bound.variables) == names
    assert bound.value == pytest.approx(dense, rel=1e-12, abs=1e-15)


def test_search_finds_the_brute_force_maximum_puma560_wrist(models):
    """M_44 of the Puma: the search before this one stopped 6e-6 short of it.
    Its expanded expression names q5 and q6, but link 6 is symmetric about
    its axis, so the search moves q5 alone (q6 is checked not to matter)."""
    model = models("puma560")
    bound = max_diagonal_inertia(model, 3)
    assert bound.variables == ("q5",)
    entry = sp.Matrix(model.dynamics("lagrange").M)[3, 3]
    values = dict(zip(model.desc.parameter_symbols, model.desc.parameter_vector()))
    # the angles dropped do not matter: M_44 at the maximiser with q1..q4 moved at random
    f = sp.lambdify(list(model.q), entry.subs(values), "numpy")
    rng = np.random.default_rng(7)
    for _ in range(5):
        q = np.array(bound.q)
        q[:4] = rng.uniform(-2.0, 2.0, 4)
        q[5] = rng.uniform(-2.0, 2.0)
        assert f(*q) == pytest.approx(bound.value, rel=1e-12)
    dense, names = brute_force_max(model, 3, drop=4)
    assert names == ["q5", "q6"]
    assert bound.value == pytest.approx(dense, rel=1e-12)


class _Stub:
    """A diagonal whose entry 1 depends on q0 (not a serial chain's)."""

    def values(self, joint, states):
        return 1.0 + 0.5 * np.cos(states[:, 0]) + 0.25 * np.sin(states[:, 2])


def test_angles_that_matter_are_kept():
    rng = np.random.default_rng(0)
    boxes = [(-3.0, 3.0), (-3.0, 3.0)]
    assert _relevant(_Stub(), 1, [0, 2], boxes, np.zeros(3), rng) == [0, 2]


def test_angles_that_cancel_are_dropped():
    class Cancelling(_Stub):
        def values(self, joint, states):
            return 2.0 + np.sin(states[:, 0]) ** 2 + np.cos(states[:, 0]) ** 2 + np.cos(states[:, 2])

    rng = np.random.default_rng(0)
    assert _relevant(Cancelling(), 1, [0, 2], [(-3.0, 3.0), (-3.0, 3.0)], np.zeros(3), rng) == [2]


@pytest.mark.parametrize("robot", ["enp3dof", "puma560", "ur5"])
def test_numeric_diagonal_equals_pinocchio_crba(models, robot):
    """The search's M_jj (the composite recursion in NumPy) against Pinocchio's
    CRBA on a model the test builds from the robot file, at seeded states."""
    import pinocchio as pin

    from generator.control.gains import DiagonalInertia

    from .pinocchio_oracle import build_pinocchio_model

    model = models(robot)
    reference = build_pinocchio_model(Path(__file__).resolve().parents[1] / "robots" / f"{robot}.yaml")
    reference.armature = np.zeros(reference.nv)
    data = reference.createData()
    diagonal = DiagonalInertia(model)
    states = np.random.default_rng(11).uniform(-np.pi, np.pi, (25, model.desc.dof))
    expected = np.array([np.diag(pin.crba(reference, data, q)) for q in states])
    got = np.array([diagonal.values(j, states) for j in range(model.desc.dof)]).T
    assert np.max(np.abs(got - expected)) <= 1e-12 * max(1.0, float(np.max(np.abs(expected))))
