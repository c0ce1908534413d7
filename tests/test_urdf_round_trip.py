"""Round trip: ``import(export-urdf(x))`` is the same robot as ``x``.

Each shipped robot is exported to URDF and imported back, both through the
command line as a user runs them. The imported model's rigid-body dynamics
must equal the original's at seeded states: M (without the rotor inertia
Gr^2 Ma, which URDF cannot carry, taken off by this file's own lines from
the description's numbers), h, g, and the tool pose. URDF has no gravity
either: the imported file is given the original's gravity vector."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from generator.describe import load_description
from generator.derive.model import NumericModel, derive_model

from .conftest import ROBOTS_DIR, SHIPPED

ROOT = Path(__file__).resolve().parents[1]


def _run(*args: str) -> None:
    result = subprocess.run([sys.executable, "-m", "generator", *args], capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stderr


def _rotor_inertia(desc) -> np.ndarray:
    subs = desc.default_substitutions()
    values = []
    for joint in desc.joints:
        d = joint.drive
        values.append(0.0 if d is None else float((d.gear_ratio ** 2 * d.rotor_inertia).subs(subs)))
    return np.diag(values)


@pytest.mark.parametrize("name", SHIPPED)
def test_import_of_export_is_the_same_robot(tmp_path, name):
    urdf = tmp_path / f"{name}.urdf"
    back = tmp_path / f"{name}_back.yaml"
    _run("export-urdf", str(ROBOTS_DIR / f"{name}.yaml"), "--out", str(urdf))
    _run("import", str(urdf), "--tip", "tool", "--name", f"{name}_back", "--out", str(back))
    original = load_description(ROBOTS_DIR / f"{name}.yaml")
    subs = original.default_substitutions()
    gravity = ", ".join(repr(float(sp.sympify(g).subs(subs))) for g in original.gravity)
    text = back.read_text()
    assert "\ngravity: [0, 0, -9.81]\n" in text
    back.write_text(text.replace("\ngravity: [0, 0, -9.81]\n", f"\ngravity: [{gravity}]\n"))
    imported = load_description(back)
    assert imported.convention == "urdf" and imported.dof == original.dof
    ours, theirs = NumericModel(derive_model(original)), NumericModel(derive_model(imported))
    rotor = _rotor_inertia(original)
    rng = np.random.default_rng(17)
    for _ in range(30):
        q = np.array([rng.uniform(max(j.limits.lower, -np.pi), min(j.limits.upper, np.pi))
                      for j in original.joints])
        dq = rng.uniform(-2, 2, original.dof)
        np.testing.assert_allclose(theirs.evaluate("mass_matrix", q=q), ours.evaluate("mass_matrix", q=q) - rotor,
                                   atol=1e-12, rtol=0)
        np.testing.assert_allclose(theirs.evaluate("coriolis", q=q, dq=dq), ours.evaluate("coriolis", q=q, dq=dq),
                                   atol=1e-12, rtol=0)
        np.testing.assert_allclose(theirs.evaluate("gravity", q=q), ours.evaluate("gravity", q=q),
                                   atol=1e-12, rtol=0)
        np.testing.assert_allclose(theirs.evaluate("tool_pose", q=q), ours.evaluate("tool_pose", q=q),
                                   atol=1e-12, rtol=0)
