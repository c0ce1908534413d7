"""Exciting trajectories (issue 13): the Fourier series and its derivatives
(against finite differences written here), and the optimised one on the
thesis arm against random feasible trajectories of the same form, inside
the limits on a grid 50 times finer than the one optimised on."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from generator.derive.dynamics.regressor import derive_regressor
from generator.derive.model import NumericModel, derive_model
from generator.derive.numeric import lambdify_matrix
from generator.describe import load_description
from generator.identify import excitation as ex
from generator.identify.base import Symbols, base_parameters

ROOT = Path(__file__).resolve().parents[1]


def test_fourier_series_derivatives_and_period():
    rng = np.random.default_rng(4)
    tr = ex.FourierTrajectory(4.0, rng.normal(size=3), rng.normal(size=(3, 4)), rng.normal(size=(3, 4)))
    t = np.linspace(0.0, 4.0, 40001)
    q, dq, ddq = tr.evaluate(t)
    h = t[1] - t[0]
    assert np.allclose(np.gradient(q, h, axis=0)[1:-1], dq[1:-1], atol=1e-6)
    assert np.allclose(np.gradient(dq, h, axis=0)[1:-1], ddq[1:-1], atol=2e-5)
    assert np.allclose(q[0], q[-1], atol=1e-12) and np.allclose(dq[0], dq[-1], atol=1e-12)  # periodic


@pytest.fixture(scope="module")
def thesis_arm():
    model = derive_model(load_description(ROOT / "robots" / "enp3dof.yaml"))
    reg = derive_regressor(model.desc, model.kin)
    y_of = lambdify_matrix([model.q, model.dq, model.ddq, model.p], reg.matrix)
    p = NumericModel(model).default_p()
    base = base_parameters(reg, y_of, p, Symbols(model.q, model.dq, model.ddq, model.p))
    joints = model.desc.joints
    limits = ex.limits_of([max(j.limits.lower, -np.pi) for j in joints], [min(j.limits.upper, np.pi) for j in joints],
                          [2.0] * 3, [10.0] * 3)
    return base, y_of, p, limits


def test_optimised_excitation_beats_random_ones_within_the_limits(thesis_arm):
    """5 harmonics, T = 10 s, 100 samples: the optimised stack's condition
    number is several times below that of random feasible series (seeded),
    and the optimum respects every bound at 5000 times per period."""
    base, y_of, p, limits = thesis_arm
    rng = np.random.default_rng(5)
    random = [ex.stacked_condition(base, y_of, p, ex.random_feasible(limits, 5, 10.0, rng, 100), 100)
              for _ in range(10)]
    best = ex.optimise_excitation(base, y_of, p, limits, harmonics=5, period=10.0, samples=100, seed=0,
                                  iterations=30)
    assert best.condition < 0.3 * float(np.median(random)), (best.condition, random)
    assert np.min(ex.constraint_margins(best.trajectory, limits, 5000)) >= 0.0
    assert best.condition == pytest.approx(ex.stacked_condition(base, y_of, p, best.trajectory, 100), rel=1e-12)


def test_excitation_is_reproducible_with_its_seed(thesis_arm):
    base, y_of, p, limits = thesis_arm
    runs = [ex.optimise_excitation(base, y_of, p, limits, harmonics=2, period=5.0, samples=40, seed=9,
                                   iterations=3) for _ in range(2)]
    assert runs[0].condition == runs[1].condition
    assert np.array_equal(runs[0].trajectory.a, runs[1].trajectory.a)


def test_limits_that_no_series_fits_are_an_error():
    limits = ex.limits_of([0.0], [1e-12], [1e-12], [1e-12])
    with pytest.raises(ValueError, match="no random trajectory fits"):
        ex.random_feasible(limits, 3, 1.0, np.random.default_rng(0), 50)
