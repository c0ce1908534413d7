"""The regressor kernels of the generated C (issue 13): <robot>_regressor and
<robot>_base_regressor of generated/, called through the native binding,
against the SymPy regressor, against the C inverse dynamics, against
Pinocchio's joint-torque regressor of a model this file builds by hand, and
through every door they are offered at: eval (text and JSON), the CasADi
export and the Octave MEX gateway."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from generator import cli
from generator.derive.dynamics.regressor import derive_regressor
from generator.derive.kinematics import acceleration_symbol
from generator.derive.model import derive_model
from generator.derive.numeric import lambdify_matrix
from generator.describe import load_description
from generator.identify.base import Symbols, base_parameters
from generator.native.binding import NativeModel
from generator.native.models import find_kernel_source

ROOT = Path(__file__).resolve().parents[1]
ROBOTS = tuple(sorted(p.stem for p in (ROOT / "robots").glob("*.yaml")))


class Reference:
    """The SymPy side of one robot: its regressor, compiled by lambdify, pi(p),
    the base parameters (numeric groupings: the same columns, quicker)."""

    def __init__(self, robot: str) -> None:
        self.desc = load_description(ROOT / "robots" / f"{robot}.yaml")
        kin = derive_model(self.desc, dynamics=False).kin  # the regressor needs the kinematics' symbols only
        n = self.desc.dof
        ddq = tuple(acceleration_symbol(i + 1) for i in range(n))
        p = self.desc.parameter_symbols
        self.reg = derive_regressor(self.desc, kin)
        self.y_of = lambdify_matrix([kin.q, kin.dq, ddq, p], self.reg.matrix)
        self.pi_of = lambdify_matrix([p], self.reg.values)
        self.base = base_parameters(self.reg, self.y_of, self.desc.parameter_vector(), Symbols(kin.q, kin.dq, ddq, p),
                                    symbolic=False)


@pytest.fixture(scope="module")
def robot():
    cache: dict[str, tuple[Reference, NativeModel]] = {}

    def get(name: str) -> tuple[Reference, NativeModel]:
        if name not in cache:
            source = find_kernel_source(ROOT / "robots" / f"{name}.yaml")
            assert source is not None and "committed" in source.origin, f"generated/{name} is stale"
            cache[name] = (Reference(name), NativeModel(source))
        return cache[name]

    return get


def states(n: int, count: int, seed: int):
    """Seeded states, dq with both signs (the Coulomb columns)."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield {"q": rng.uniform(-np.pi, np.pi, n), "dq": rng.uniform(-2.0, 2.0, n), "ddq": rng.uniform(-5.0, 5.0, n)}


def relative(a: np.ndarray, b: np.ndarray) -> float:
    """max |a - b| over the scale of b (at least 1)."""
    return float(np.abs(np.asarray(a) - np.asarray(b)).max() / max(1.0, float(np.abs(b).max())))


@pytest.mark.parametrize("name", ROBOTS)
def test_c_regressor_is_the_sympy_regressor(robot, name):
    """Y of the C equals the SymPy regressor (1e-12 of its scale), at the
    default parameters and at perturbed ones (the kernel reads p), and its
    columns are named as the regressor's."""
    ref, native = robot(name)
    assert native.column_names("regressor") == ref.reg.names
    assert (native.nr, native.nb) == (len(ref.reg.names), ref.base.count)
    rng = np.random.default_rng(1)
    for p in (native.default_parameters, native.default_parameters * rng.uniform(0.8, 1.2, native.np_)):
        for state in states(native.nq, 8, 7):
            ours = native.evaluate("regressor", {**state, "p": p})
            assert ours.shape == (native.nq, native.nr)
            assert relative(ours, ref.y_of(state["q"], state["dq"], state["ddq"], p)) <= 1e-12


@pytest.mark.parametrize("name", ROBOTS)
def test_c_regressors_times_parameters_are_the_c_inverse_dynamics(robot, name):
    """Y_C pi(p) and Y_base,C pi_base equal <robot>_inverse_dynamics to 1e-12
    of the torque scale; the base columns are the independent ones, named
    with R where a parameter absorbed others."""
    ref, native = robot(name)
    p = native.default_parameters
    pi = ref.pi_of(p).ravel()
    pi_base = ref.base.values(pi)
    names = native.column_names("base_regressor")
    assert names == ref.base.base_names
    assert [n.removesuffix("R") for n in names] == [ref.reg.names[j] for j in ref.base.independent]
    for state in states(native.nq, 20, 8):
        tau = native.evaluate("inverse_dynamics", {**state, "p": p}).ravel()
        y = native.evaluate("regressor", {**state, "p": p})
        y_base = native.evaluate("base_regressor", {**state, "p": p})
        assert relative(y @ pi, tau) <= 1e-12
        assert relative(y_base @ pi_base, tau) <= 1e-12
        assert relative(y_base, y[:, list(ref.base.independent)]) <= 1e-12


# ------------------------------------------------- Pinocchio, built by hand


def enp3dof_pinocchio() -> tuple[pin.Model, np.ndarray]:
    """The thesis arm from its robot file's numbers (modified DH, each link's
    data in its own frame; the joint sits at that frame), and per joint the
    drive's Gr^2 Jm and Gr^2 Bm."""
    import yaml

    data = yaml.safe_load((ROOT / "robots" / "enp3dof.yaml").read_text())
    v = {k: float(e["value"]) for k, e in data["parameters"].items()}
    rows = [(0.0, 0.0, v["l0"] + v["l1"]), (-np.pi / 2, 0.0, v["d2"]), (0.0, v["l2"], 0.0)]  # alpha, a, d
    coms = [(0.0, 0.0, -v["lg1"]), (v["lg2"], 0.0, v["h"]), (v["lg3"], 0.0, 0.0)]
    inertias = [np.diag([v["I1"]] * 3), np.diag([0.0, v["I2"], v["I2"]]), np.diag([0.0, v["I3"], v["I3"]])]
    masses = [v["m1"], v["m2"], v["m3"]]
    model = pin.Model()
    model.gravity.linear = np.array([0.0, 0.0, -v["g0"]])
    parent = 0
    for k, (alpha, a, d) in enumerate(rows):
        c, s = np.cos(alpha), np.sin(alpha)
        rx = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
        parent = model.addJoint(parent, pin.JointModelRZ(), pin.SE3(rx, rx @ np.array([a, 0.0, d])), f"j{k + 1}")
        model.appendBodyToJoint(parent, pin.Inertia(masses[k], np.array(coms[k]), inertias[k]), pin.SE3.Identity())
    gear = v["Gr"] ** 2
    model.armature = np.full(3, gear * v["Jm"])
    return model, np.full(3, gear * v["Bm"])


#: Pinocchio's [m, mc, Ixx, Ixy, Iyy, Ixz, Iyz, Izz] position of each of our m, mx, my, mz, xx, xy, xz, yy, yz, zz
PINOCCHIO_COLUMN = (0, 1, 2, 3, 4, 5, 7, 6, 8, 9)


def test_c_regressor_is_pinocchios_on_the_thesis_arm(robot):
    """enp3dof: the C's rigid columns are pinocchio.computeJointTorqueRegressor's
    (the joint frames are the modified DH frames on both sides), its drive
    columns are ddq_j and dq_j, and with Pinocchio's own body parameters, the
    armature and the viscous friction, Y_C pi = Pinocchio's RNEA + viscous
    friction (1e-12 of the torque scale)."""
    _, native = robot("enp3dof")
    model, viscous = enp3dof_pinocchio()
    data = model.createData()
    names = native.column_names("regressor")
    pi = np.zeros(native.nr)
    for k in range(3):
        pi[10 * k:10 * k + 10] = model.inertias[k + 1].toDynamicParameters()[list(PINOCCHIO_COLUMN)]
        pi[names.index(f"ia{k + 1}")] = model.armature[k]
        pi[names.index(f"fv{k + 1}")] = viscous[k]
    assert names[30:] == ("ia1", "fv1", "ia2", "fv2", "ia3", "fv3")
    for state in states(3, 20, 9):
        q, dq, ddq = state["q"], state["dq"], state["ddq"]
        ours = native.evaluate("regressor", {**state, "p": native.default_parameters})
        theirs = pin.computeJointTorqueRegressor(model, data, q, dq, ddq)
        for k in range(3):
            assert relative(ours[:, 10 * k:10 * k + 10], theirs[:, 10 * k:10 * k + 10][:, list(PINOCCHIO_COLUMN)]) \
                <= 1e-12
        assert np.array_equal(ours[:, 30::2], np.diag(ddq)) and np.array_equal(ours[:, 31::2], np.diag(dq))
        tau = pin.rnea(model, data, q, dq, ddq) + viscous * dq  # its RNEA adds the armature
        assert relative(ours @ pi, tau) <= 1e-12


def test_coulomb_columns_are_the_sign_of_the_rate(robot):
    """planar2r (Coulomb friction on both joints): the fc columns are sign(dq_j)
    in row j, zero elsewhere, also at dq = 0 exactly."""
    _, native = robot("planar2r")
    names = native.column_names("regressor")
    for dq in ([1.5, -0.25], [0.0, 3.0], [-2.0, 0.0]):
        y = native.evaluate("regressor", {"q": [0.3, -0.4], "dq": dq, "ddq": [0.1, 0.2],
                                          "p": native.default_parameters})
        for j in range(2):
            expected = np.zeros(2)
            expected[j] = np.sign(dq[j])
            assert np.array_equal(y[:, names.index(f"fc{j + 1}")], expected)


# ------------------------------------------------------------ eval, CasADi, MEX


def test_eval_text_and_json_name_the_columns(robot, capsys):
    """eval prints one line per column (its name, then tau1..n) and --json
    gives the columns with the n x r values; both are the C's numbers."""
    ref, native = robot("enp3dof")
    path = str(ROOT / "robots" / "enp3dof.yaml")
    state = {"q": np.array([0.3, -0.7, 1.1]), "dq": np.array([0.5, -1.5, 2.0]), "ddq": np.array([1.0, 2.0, -3.0])}
    options = ["--q", "0.3,-0.7,1.1", "--dq", "0.5,-1.5,2", "--ddq", "1,2,-3"]
    for quantity in ("regressor", "base_regressor"):
        expected = native.evaluate(quantity, {**state, "p": native.default_parameters})
        assert cli.main(["eval", path, quantity, *options, "--json"]) == 0
        data = json.loads(capsys.readouterr().out)
        assert data["columns"] == list(native.column_names(quantity)) and data["quantity"] == quantity
        assert np.array_equal(np.array(data["value"]), expected)
        assert cli.main(["eval", path, quantity, *options]) == 0
        lines = capsys.readouterr().out.splitlines()
        assert lines[0].startswith(f"{quantity} (") and lines[1].split() == ["tau1", "tau2", "tau3"]
        table = {line.split()[0]: [float(x) for x in line.split()[1:]] for line in lines[2:]}
        assert list(table) == list(native.column_names(quantity))
        for j, name in enumerate(table):
            np.testing.assert_allclose(table[name], expected[:, j], rtol=1e-9, atol=1e-12)
    assert "zz1R" in data["columns"] and data["columns"][0] == "zz1R"


def test_eval_numeric_reference_names_the_columns(capsys):
    """--method lagrange answers from the numeric reference: the same names."""
    path = str(ROOT / "robots" / "planar2r.yaml")
    assert cli.main(["eval", path, "base_regressor", "--q", "0.1,0.2", "--dq", "0.3,-0.4", "--ddq", "1,2",
                     "--method", "lagrange", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["columns"] == ["mx1R", "my1", "zz1R", "mx2", "my2", "zz2", "fv1", "fc1", "fv2", "fc2"]
    assert data["method"] == "lagrange" and np.array(data["value"]).shape == (2, 10)


def test_casadi_export_equals_the_c(robot, tmp_path, capsys):
    """export-casadi writes both regressors; casadi evaluates them to the C's numbers."""
    import casadi as ca

    _, native = robot("planar2r")
    out = tmp_path / "planar2r.casadi"
    assert cli.main(["export-casadi", str(ROOT / "robots" / "planar2r.yaml"), "--out", str(out)]) == 0
    capsys.readouterr()
    functions = {f.name(): f for f in ca.FileDeserializer(str(out)).unpack()}
    p = native.default_parameters * 1.1
    for state in states(2, 3, 10):
        for quantity in ("regressor", "base_regressor"):
            f = functions[f"planar2r_{quantity}"]
            assert f.name_in() == ["q", "dq", "ddq", "p"]
            got = np.array(f(state["q"], state["dq"], state["ddq"], p), dtype=float)
            assert relative(got, native.evaluate(quantity, {**state, "p": p})) <= 1e-12


needs_octave = pytest.mark.skipif(
    shutil.which("mkoctfile") is None and not os.environ.get("CI"),
    reason="GNU Octave (mkoctfile) is not installed; CI installs it",
)


@needs_octave
def test_octave_mex_regressors_equal_the_c(robot, tmp_path):
    """enp3dof_mex('regressor', q, dq, ddq[, p]) and 'base_regressor' in GNU Octave."""
    _, native = robot("enp3dof")
    folder = ROOT / "generated" / "enp3dof"
    built = subprocess.run(["mkoctfile", "--mex", "-o", str(tmp_path / "enp3dof_mex.mex"),
                            str(folder / "enp3dof_mex.c"), str(folder / "enp3dof_model.c")],
                           capture_output=True, text=True)
    assert built.returncode == 0, built.stderr
    state = next(states(3, 1, 11))
    p = native.default_parameters * 1.05
    vec = lambda v: "[" + " ".join(repr(float(x)) for x in v) + "]"  # noqa: E731
    args = ", ".join(vec(state[k]) for k in ("q", "dq", "ddq"))
    script = "\n".join([f"addpath('{tmp_path}');", "r = struct();",
                        f"v = enp3dof_mex('regressor', {args}, {vec(p)}); r.regressor = struct('size', size(v), 'data', v(:)');",
                        f"v = enp3dof_mex('base_regressor', {args}); r.base_regressor = struct('size', size(v), 'data', v(:)');",
                        "printf('%s\\n', jsonencode(r));"])
    (tmp_path / "check.m").write_text(script)
    run = subprocess.run(["octave-cli", "--no-gui", "--norc", "--quiet", str(tmp_path / "check.m")], cwd=tmp_path,
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    data = json.loads(run.stdout.strip().splitlines()[-1])
    for quantity, params in (("regressor", p), ("base_regressor", native.default_parameters)):
        expected = native.evaluate(quantity, {**state, "p": params})
        assert data[quantity]["size"] == list(expected.shape)
        got = np.array(data[quantity]["data"], dtype=float).reshape(expected.shape, order="F")
        assert relative(got, expected) <= 1e-15
