"""CasADi export: every exported casadi.Function equals the SymPy model."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from generator.export.casadi import EXPORTED, casadi_functions
from generator.describe import load_description
from generator.derive.model import NumericModel, derive_model

ROBOTS = Path(__file__).resolve().parents[1] / "robots"
NAMES = sorted(p.stem for p in ROBOTS.glob("*.yaml"))


@pytest.mark.parametrize("name", NAMES)
def test_casadi_functions_equal_the_model(name):
    desc = load_description(ROBOTS / f"{name}.yaml")
    model = derive_model(desc)
    numeric = NumericModel(model)
    functions = casadi_functions(model)
    assert set(functions) == set(EXPORTED)
    rng = np.random.default_rng(50)
    lower = np.array([max(j.limits.lower, -np.pi) for j in desc.joints])
    upper = np.array([min(j.limits.upper, np.pi) for j in desc.joints])
    p = desc.parameter_vector() * rng.uniform(0.9, 1.1, len(desc.parameters))
    for _ in range(10):
        values = {"q": rng.uniform(lower, upper), "dq": rng.uniform(-2, 2, desc.dof),
                  "ddq": rng.uniform(-3, 3, desc.dof), "tau": rng.uniform(-5, 5, desc.dof), "p": p}
        for fname, inputs in EXPORTED.items():
            got = np.array(functions[fname](*[values[i] for i in inputs]), dtype=float)
            ref = numeric.evaluate(fname, **values)
            scale = max(1.0, float(np.max(np.abs(ref))))
            assert float(np.max(np.abs(got.reshape(ref.shape) - ref))) <= 1e-12 * scale, fname


def test_casadi_function_signature():
    desc = load_description(ROBOTS / "enp3dof.yaml")
    functions = casadi_functions(derive_model(desc))
    fd = functions["forward_dynamics"]
    assert fd.name_in() == ["q", "dq", "tau", "p"]
    assert fd.size1_out(0) == 3
    jac = functions["jacobian"]
    assert (jac.size1_out(0), jac.size2_out(0)) == (6, 3)
