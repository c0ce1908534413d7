"""The generated MEX gateway, built with Octave's mkoctfile and called from
GNU Octave: a real MATLAB-style client. Its numbers equal Python's."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from generator.describe import load_description
from generator.derive.model import NumericModel, derive_model

ROOT = Path(__file__).resolve().parents[1]
#: its module fixtures are built once: its tests stay on one pytest-xdist worker
pytestmark = pytest.mark.xdist_group("test_mex")
NAMES = ["enp3dof", "puma560"]

needs_octave = pytest.mark.skipif(
    shutil.which("mkoctfile") is None and not os.environ.get("CI"),
    reason="GNU Octave (mkoctfile) is not installed; CI installs it",
)


@pytest.fixture(scope="module", params=NAMES)
def built(request, tmp_path_factory):
    name = request.param
    folder = ROOT / "generated" / name
    out = tmp_path_factory.mktemp(f"mex_{name}")
    result = subprocess.run(["mkoctfile", "--mex", "-o", str(out / f"{name}_mex.mex"),
                             str(folder / f"{name}_mex.c"), str(folder / f"{name}_model.c")],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return name, out


def octave(folder: Path, script: str) -> str:
    path = folder / "mex_check.m"
    path.write_text(script)
    result = subprocess.run(["octave-cli", "--no-gui", "--norc", "--quiet", str(path)], cwd=folder,
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    return result.stdout


@needs_octave
def test_octave_calls_match_python(built):
    name, folder = built
    desc = load_description(ROOT / "robots" / f"{name}.yaml")
    numeric = NumericModel(derive_model(desc))
    rng = np.random.default_rng(40)
    n = desc.dof
    q, dq, ddq = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
    tau = numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq).ravel()
    vec = lambda v: "[" + " ".join(repr(float(x)) for x in v) + "]"  # noqa: E731
    quantities = {
        "tool_pose": f"'tool_pose', {vec(q)}",
        "jacobian": f"'jacobian', {vec(q)}",
        "mass_matrix": f"'mass_matrix', {vec(q)}",
        "coriolis_matrix": f"'coriolis_matrix', {vec(q)}, {vec(dq)}",
        "inverse_dynamics": f"'inverse_dynamics', {vec(q)}, {vec(dq)}, {vec(ddq)}",
        "forward_dynamics": f"'forward_dynamics', {vec(q)}, {vec(dq)}, {vec(tau)}",
        "manipulability": f"'manipulability', {vec(q)}",
        "jacobian_derivatives": f"'jacobian_derivatives', {vec(q)}",
        "inverse_dynamics_derivatives": f"'inverse_dynamics_derivatives', {vec(q)}, {vec(dq)}, {vec(ddq)}",
        "forward_dynamics_derivatives": f"'forward_dynamics_derivatives', {vec(q)}, {vec(dq)}, {vec(tau)}",
    }
    lines = [f"addpath('{folder}');", "r = struct();"]
    for key, args in quantities.items():
        lines.append(f"v = {name}_mex({args}); r.{key} = struct('rows', rows(v), 'data', v(:)');")
    lines.append("p = [" + " ".join(repr(float(v)) for v in desc.parameter_vector() * 1.05) + "];")
    lines.append(f"v = {name}_mex('mass_matrix', {vec(q)}, p); r.mass_matrix_p = struct('rows', rows(v), 'data', v(:)');")
    # full-pose IK: a pose the robot takes (q inside its limits), from a start 0.1 away
    lower = np.array([j.limits.lower for j in desc.joints])
    upper = np.array([j.limits.upper for j in desc.joints])
    q_ik = np.clip(q, lower + 0.1, upper - 0.1)
    pose = numeric.evaluate("tool_pose", q=q_ik)
    lines.append(f"T = reshape({vec(pose.ravel(order='F'))}, 4, 4);")
    lines.append(f"[v, s, res] = {name}_mex('ik_pose', T, {vec(q_ik + 0.1)}, 1, 0.5);"
                 " r.ik_pose = struct('q', v(:)', 'status', s, 'residual', res);")
    lines.append("printf('%s\\n', jsonencode(r));")
    data = json.loads(octave(folder, "\n".join(lines)).strip().splitlines()[-1])
    for key in quantities:
        ref = numeric.evaluate(key, q=q, dq=dq, ddq=ddq, tau=tau)
        got = np.array(data[key]["data"], dtype=float).reshape(ref.shape, order="F")
        np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12, err_msg=key)
    ref = numeric.evaluate("mass_matrix", q=q, p=desc.parameter_vector() * 1.05)
    got = np.array(data["mass_matrix_p"]["data"]).reshape(ref.shape, order="F")
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12)
    assert data["ik_pose"]["status"] == 0 and data["ik_pose"]["residual"] <= 1e-10
    np.testing.assert_allclose(numeric.evaluate("tool_pose", q=data["ik_pose"]["q"]), pose, atol=1e-9)


@needs_octave
def test_octave_errors_are_clear(built):
    name, folder = built
    script = f"""addpath('{folder}');
try, {name}_mex('mass_matrix', [1 2]); catch e, disp(e.message); end
try, {name}_mex('no_such_thing', [1 2 3]); catch e, disp(e.message); end
try, {name}_mex(); catch e, disp(e.message); end
try, {name}_mex('ik_pose', eye(3), zeros(1, 6), 1, 1); catch e, disp(e.message); end
"""
    out = octave(folder, script)
    assert "q must be a real vector of" in out
    assert "unknown quantity 'no_such_thing'" in out
    assert "the first argument is the quantity name" in out
    assert "target (4x4) must be a real vector of 16 elements" in out
