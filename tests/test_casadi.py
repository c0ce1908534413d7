"""CasADi export: every exported casadi.Function equals the SymPy model, and
the ``export-casadi`` verb writes files that casadi loads back and that equal
Pinocchio at seeded states (1e-10)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest

from generator.export.casadi import EXPORTED, casadi_functions
from generator.describe import load_description
from generator.derive.model import NumericModel, derive_model

from .pinocchio_oracle import build_pinocchio_model, joint_coulomb, joint_viscous, tool_placement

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


# --------------------------------------------------------------------------
# the export-casadi verb: files written by a subprocess, loaded with casadi,
# against Pinocchio (an independent implementation) at seeded states

ROOT = ROBOTS.parent
TOL = 1e-10


def _run_export(robogen_cache, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, ROBOGEN_CACHE=str(robogen_cache))
    return subprocess.run([sys.executable, "-m", "generator", "export-casadi", *args],
                          cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)


def _one_line_error(result: subprocess.CompletedProcess, *fragments: str) -> None:
    assert result.returncode == 2, (result.returncode, result.stdout, result.stderr)
    assert "Traceback" not in result.stderr and result.stdout == ""
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), result.stderr
    for fragment in fragments:
        assert fragment in lines[0], lines[0]


class _PinocchioReference:
    """Every exported quantity from Pinocchio, with friction and the tool
    transform added from the description's numbers."""

    def __init__(self, desc, p):
        robot = ROBOTS / f"{desc.name}.yaml"  # the oracle reads the robot file itself
        by_name = dict(zip((parameter.name for parameter in desc.parameters), p))
        self.model = build_pinocchio_model(robot, by_name)
        tool = tool_placement(robot, by_name)
        last = self.model.njoints - 1
        self.tool = self.model.addFrame(pin.Frame("tool", last, tool, pin.FrameType.OP_FRAME))
        self.data = self.model.createData()
        self.viscous = joint_viscous(robot, by_name)
        self.coulomb = joint_coulomb(robot, by_name)

    def friction(self, dq):
        coulomb = [plus if v > 0 else -minus if v < 0 else 0.0 for v, (plus, minus) in zip(dq, self.coulomb)]
        return self.viscous * dq + np.array(coulomb)

    def _jacobian_rate(self, q, dq):
        pin.computeJointJacobiansTimeVariation(self.model, self.data, q, dq)
        pin.updateFramePlacements(self.model, self.data)
        return pin.getFrameJacobianTimeVariation(self.model, self.data, self.tool, pin.LOCAL_WORLD_ALIGNED)

    def derivative(self, name, q, dq, ddq, tau):
        """The derivative quantities: Pinocchio's RNEA and ABA derivatives
        with the viscous friction added (Coulomb's derivative is 0 away from
        dq = 0), and d J / d q_k as the time variation of its tool Jacobian
        at the unit velocity e_k."""
        model, data = self.model, self.data
        n = model.nv
        if name == "jacobian_derivatives":
            return np.hstack([self._jacobian_rate(q, e) for e in np.eye(n)])
        if name == "inverse_dynamics_derivatives":
            d_q, d_v, _ = pin.computeRNEADerivatives(model, data, q, dq, ddq)
            return np.hstack([d_q, d_v + np.diag(self.viscous)])
        d_q, d_v, inverse = pin.computeABADerivatives(model, data, q, dq, tau - self.friction(dq))
        inverse = np.triu(inverse) + np.triu(inverse, 1).T
        return np.hstack([d_q, d_v - inverse @ np.diag(self.viscous), inverse])

    def evaluate(self, name, q, dq, ddq, tau):
        model, data = self.model, self.data
        if name.endswith("_derivatives"):
            return self.derivative(name, q, dq, ddq, tau)
        if name in ("tool_pose", "position", "jacobian"):
            pin.forwardKinematics(model, data, q)
            pin.updateFramePlacements(model, data)
            pose = data.oMf[self.tool].homogeneous
            if name == "jacobian":  # [v; w] of the tool point, in the reference frame
                return pin.computeFrameJacobian(model, data, q, self.tool, pin.LOCAL_WORLD_ALIGNED)
            return pose if name == "tool_pose" else pose[:3, 3]
        if name == "mass_matrix":
            mass = pin.crba(model, data, q)
            return np.triu(mass) + np.triu(mass, 1).T
        gravity = pin.computeGeneralizedGravity(model, data, q)
        nle = pin.nonLinearEffects(model, data, q, dq)
        return {
            "gravity": lambda: gravity,
            "coriolis": lambda: nle - gravity,
            "bias": lambda: nle + self.friction(dq),
            "inverse_dynamics": lambda: pin.rnea(model, data, q, dq, ddq) + self.friction(dq),
            "forward_dynamics": lambda: pin.aba(model, data, q, dq, tau - self.friction(dq)),
        }[name]()


def _states(desc, rng, count):
    lower = np.array([max(j.limits.lower, -np.pi) for j in desc.joints])
    upper = np.array([min(j.limits.upper, np.pi) for j in desc.joints])
    for _ in range(count):
        yield {"q": rng.uniform(lower, upper), "dq": rng.uniform(-2, 2, desc.dof),
               "ddq": rng.uniform(-3, 3, desc.dof), "tau": rng.uniform(-5, 5, desc.dof)}


def _assert_matches_pinocchio(desc, functions: dict, seed: int) -> None:
    rng = np.random.default_rng(seed)
    p = desc.parameter_vector() * rng.uniform(0.9, 1.1, len(desc.parameters))
    reference = _PinocchioReference(desc, p)
    for state in _states(desc, rng, 10):
        for name, function in functions.items():
            if name in ("regressor", "base_regressor"):
                continue  # columns Pinocchio orders its own way: tests/test_regressor_kernels.py
            inputs = EXPORTED[name]
            got = np.array(function(*[p if i == "p" else state[i] for i in inputs]), dtype=float)
            ref = np.asarray(reference.evaluate(name, **state), dtype=float)
            scale = max(1.0, float(np.max(np.abs(ref))))
            error = float(np.max(np.abs(got.reshape(ref.shape) - ref)))
            assert error <= TOL * scale, f"{desc.name} {name}: {error:.3e}"


@pytest.mark.parametrize("name", ["enp3dof", "scara"])
def test_export_casadi_file_loads_and_equals_pinocchio(robogen_cache, tmp_path, name):
    out = tmp_path / "new" / "folder" / f"{name}.casadi"  # missing folders are created
    result = _run_export(robogen_cache, f"robots/{name}.yaml", "--out", str(out), "--samples", "10")
    assert result.returncode == 0 and result.stderr == "", result.stderr
    assert f"casadi.FileDeserializer({str(out)!r}).unpack()" in result.stdout
    assert sorted(p.name for p in out.parent.iterdir()) == [out.name]  # no temporary file left
    loaded = ca.FileDeserializer(str(out)).unpack()
    assert [f.name() for f in loaded] == [f"{name}_{q}" for q in EXPORTED]
    for function, quantity in zip(loaded, EXPORTED):
        assert function.name_in() == list(EXPORTED[quantity])
    desc = load_description(ROBOTS / f"{name}.yaml")
    _assert_matches_pinocchio(desc, dict(zip(EXPORTED, loaded)), seed=70)


def test_export_casadi_one_quantity_loads_with_function_load(robogen_cache, tmp_path):
    out = tmp_path / "fd.casadi"
    out.write_text("an older file, replaced\n")
    result = _run_export(robogen_cache, "robots/enp3dof.yaml", "--out", str(out), "--quantity", "forward_dynamics",
                         "--samples", "10")
    assert result.returncode == 0 and result.stderr == "", result.stderr
    function = ca.Function.load(str(out))
    assert function.name() == "enp3dof_forward_dynamics"
    assert function.name_in() == ["q", "dq", "tau", "p"]
    _assert_matches_pinocchio(load_description(ROBOTS / "enp3dof.yaml"), {"forward_dynamics": function}, seed=71)
    assert sorted(p.name for p in tmp_path.iterdir()) == [out.name]


def test_export_casadi_errors_are_one_line_and_leave_the_target_alone(robogen_cache, tmp_path):
    target = tmp_path / "keep.casadi"
    target.write_text("previous export\n")
    bad_robot = tmp_path / "bad_robot.yaml"
    bad_robot.write_text((ROBOTS / "enp3dof.yaml").read_text().replace("dh_convention: modified",
                                                                       "dh_convention: craig"))
    a_file = tmp_path / "plain.txt"
    a_file.write_text("not a folder\n")
    cases = [
        ((str(tmp_path / "nope.yaml"), "--out", str(target)), ("nope.yaml", "cannot read file")),
        ((str(bad_robot), "--out", str(target)), ("bad_robot.yaml", "dh_convention", "craig")),
        (("robots/enp3dof.yaml", "--out", str(tmp_path)), ("--out", "is a folder")),
        (("robots/enp3dof.yaml", "--out", str(a_file / "x.casadi")), ("--out", "plain.txt is not a folder")),
        (("robots/enp3dof.yaml", "--out", str(a_file / "sub" / "x.casadi")), ("--out", "plain.txt is not a folder")),
        (("robots/enp3dof.yaml", "--out", str(target), "--quantity", "velocity"), ("--quantity", "'velocity'")),
        (("robots/enp3dof.yaml",), ("--out",)),
    ]
    for args, fragments in cases:
        _one_line_error(_run_export(robogen_cache, *args), *fragments)
    assert target.read_text() == "previous export\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad_robot.yaml", "keep.casadi", "plain.txt"]


def test_export_casadi_failed_write_removes_the_temporary_file(tmp_path, monkeypatch):
    from generator.cli import _write_atomically
    from generator.errors import UsageError

    target = tmp_path / "model.casadi"
    target.write_text("previous export\n")

    def refuse(src, dst):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(os, "replace", refuse)
    with pytest.raises(UsageError, match="cannot write"):
        _write_atomically(target, "new text")
    assert target.read_text() == "previous export\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model.casadi"]
