"""Generated C: strict compilation, the numeric equivalence ladder
(SymPy subs == lambdify == compiled C == Pinocchio), provenance,
determinism, and that generated/ is exactly the generator's output."""

from __future__ import annotations

import ctypes
import hashlib
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import sympy as sp

from generator.describe import load_description
from generator.emit.pipeline import regenerate, render_robot, specialised_prefix
from generator.errors import DescriptionError
from generator.derive.model import NumericModel, derive_model, symbolic_quantity
from generator.derive.numeric import substitute_numbers
from generator.derive.quantities import QUANTITIES

from .ckernels import OPTIMISE_FLAGS, STRICT, CompiledModel, compile_library, compilers
from .pinocchio_oracle import build_pinocchio_model

ROOT = Path(__file__).resolve().parents[1]
ROBOTS = ROOT / "robots"
GENERATED = ROOT / "generated"
NAMES = sorted(p.stem for p in ROBOTS.glob("*.yaml"))
RTOL = 1e-12


@pytest.fixture(scope="module")
def build(tmp_path_factory):
    return tmp_path_factory.mktemp("cbuild")


@pytest.fixture(scope="module")
def robots(build):
    cache = {}

    def get(name):
        if name not in cache:
            desc = load_description(ROBOTS / f"{name}.yaml")
            model = derive_model(desc)
            cache[name] = (desc, NumericModel(model),
                           CompiledModel(name, build, desc.dof, desc.parameter_vector()))
        return cache[name]

    return get


def _states(desc, seed, count=20):
    rng = np.random.default_rng(seed)
    lower = np.array([max(j.limits.lower, -np.pi) for j in desc.joints])
    upper = np.array([min(j.limits.upper, np.pi) for j in desc.joints])
    for _ in range(count):
        yield (rng.uniform(lower, upper), rng.uniform(-2, 2, desc.dof), rng.uniform(-3, 3, desc.dof),
               rng.uniform(-5, 5, desc.dof))


def _assert_close(ours, reference, what):
    ours, reference = np.asarray(ours), np.asarray(reference)
    scale = max(1.0, float(np.max(np.abs(reference))))
    error = float(np.max(np.abs(ours - reference)))
    assert error <= RTOL * scale, f"{what}: error {error:.3e} (scale {scale:.3e})"


# ---------------------------------------------------------- compilation


@pytest.mark.parametrize("compiler", compilers())
@pytest.mark.parametrize("name", NAMES)
def test_generated_model_compiles_strictly(tmp_path, name, compiler):
    folder = GENERATED / name
    for prefix in (name, specialised_prefix(name)):
        cmd = [compiler, *STRICT, *OPTIMISE_FLAGS, "-c", str(folder / f"{prefix}_model.c"), "-I", str(folder),
               "-o", str(tmp_path / "model.o")]
        result = subprocess.run(cmd, capture_output=True, text=True)
        assert result.returncode == 0, result.stderr
        assert result.stderr == ""


def test_clang_is_available_in_ci():
    if os.environ.get("CI"):
        assert "clang" in compilers(), "CI must install clang (see .ci/run)"


@pytest.mark.parametrize("name", NAMES)
def test_exported_symbols_are_prefixed(tmp_path, name):
    folder = GENERATED / name
    for source in sorted(folder.glob("*.c")):
        if source.name.endswith("_mex.c"):
            continue  # needs mex.h; its only export is mexFunction (tested with Octave)
        obj = tmp_path / (source.stem + ".o")
        subprocess.run(["gcc", *STRICT, "-DSL_LITE", "-c", str(source), "-I", str(folder),
                        "-I", str(ROOT / "sfunctions"), "-o", str(obj)], check=True)
        symbols = subprocess.run(["nm", "-g", "--defined-only", str(obj)], capture_output=True, text=True,
                                 check=True).stdout.split()
        exported = symbols[2::3]
        assert exported, (source.name, symbols)
        prefixes = (f"{name}_", f"sfun_{name}_")
        assert all(s.startswith(prefixes) for s in exported), (source.name, exported)


@pytest.mark.parametrize("compiler", compilers())
@pytest.mark.parametrize("name", NAMES)
def test_sfunctions_and_blocks_compile_strictly(tmp_path, name, compiler):
    """Every other C file of the folder (the models: the test above; the MEX
    gateway needs mex.h, tests/test_mex.py builds it with Octave)."""
    folder = GENERATED / name
    for source in sorted(folder.glob("*.c")):
        if source.name.endswith(("_mex.c", "_model.c")):
            continue
        cmd = [compiler, *STRICT, *OPTIMISE_FLAGS, "-DSL_LITE", "-c", str(source), "-I", str(folder),
               "-I", str(ROOT / "sfunctions"), "-o", str(tmp_path / "x.o")]
        result = subprocess.run(cmd, capture_output=True, text=True)
        assert result.returncode == 0 and result.stderr == "", (source.name, result.stderr)


#: the include line of the shared numeric core (templates/common/robogen_numeric.h)
NUMERIC = '"robogen_numeric.h"'


@pytest.mark.parametrize("name", NAMES)
def test_generated_files_are_self_contained(name):
    allowed = {
        f"{name}_model.h": {"<math.h>"},
        f"{name}_model.c": {"<math.h>", f'"{name}_model.h"', NUMERIC},
        f"{name}_fixed_model.h": {"<math.h>"},
        f"{name}_fixed_model.c": {"<math.h>", f'"{name}_fixed_model.h"', NUMERIC},
        f"{name}_blocks.h": {f'"{name}_model.h"'},
        f"{name}_blocks.c": {"<math.h>", f'"{name}_blocks.h"', NUMERIC},
        "robogen_numeric.h": {"<math.h>"},
        f"{name}_mex.c": {"<string.h>", '"mex.h"', f'"{name}_model.h"'},
        f"{name}_harness.h": {'"simstruc_lite.h"', f'"{name}_blocks.h"'},
    }
    sfunction = {'"simstruc_lite.h"', '"simstruc.h"', f'"{name}_blocks.h"', '"simulink.c"', '"sl_register.h"',
                 '"cg_sfun.h"'}
    files = sorted((GENERATED / name).glob("*.[ch]"))
    assert len(files) >= 10
    for path in files:
        text = path.read_text()
        includes = set(re.findall(r"#include\s*(\S+)", text))
        expected = sfunction if path.name.startswith("sfun_") else allowed[path.name]
        assert includes <= expected, (path.name, includes)
        for banned in ("malloc", "calloc", "realloc", "free(", "printf", "M_PI", "static double *", "static int *"):
            assert banned not in text, f"{banned} in {path.name}"


# ----------------------------------------------------- equivalence ladder

C_QUANTITIES = [q.name for q in QUANTITIES]


@pytest.mark.parametrize("name", NAMES)
def test_compiled_c_equals_lambdify(robots, name):
    desc, numeric, compiled = robots(name)
    checked, skipped = 0, 0
    for quantity in C_QUANTITIES:
        if desc.dof > 4 and quantity == "jacobian_det" and len(derive_model(desc).kin.task_rows) != desc.dof:
            skipped += 1  # det J of a non-square task Jacobian (7 DOF): no kernel
            continue
        assert compiled.has(quantity), f"{name}_{quantity} missing from the generated C"
        for q, dq, ddq, tau in _states(desc, seed=4):
            ref = numeric.evaluate(quantity, q=q, dq=dq, ddq=ddq, tau=tau)
            ours = compiled.evaluate(quantity, q=q, dq=dq, ddq=ddq, tau=tau)
            _assert_close(ours, ref, f"{name}_{quantity}")
        checked += 1
    assert checked + skipped == len(C_QUANTITIES) and skipped <= 1


@pytest.mark.parametrize("name", NAMES)
def test_compiled_c_with_other_parameters(robots, name):
    """The runtime parameter vector really is used: perturbed p, same agreement."""
    desc, numeric, compiled = robots(name)
    rng = np.random.default_rng(8)
    p = desc.parameter_vector() * rng.uniform(0.9, 1.1, len(desc.parameters))
    for q, dq, ddq, _ in _states(desc, seed=9, count=5):
        for quantity in ("tool_pose", "mass_matrix", "inverse_dynamics", "bias"):
            _assert_close(compiled.evaluate(quantity, q=q, dq=dq, ddq=ddq, p=p),
                          numeric.evaluate(quantity, q=q, dq=dq, ddq=ddq, p=p), f"{name}_{quantity}")
        if desc.parameters:
            changed = compiled.evaluate("tool_pose", q=q, p=p) - compiled.evaluate("tool_pose", q=q)
            assert np.max(np.abs(changed)) > 0 or name == "puma560"


@pytest.mark.parametrize("name", NAMES)
def test_specialised_variant_equals_the_default_and_ignores_p(robots, build, name):
    """``<robot>_fixed``: parameters folded in; equal to the model at the
    default parameters, whatever p[] it is handed."""
    desc, numeric, _ = robots(name)
    fixed = CompiledModel(name, build, desc.dof, desc.parameter_vector(), prefix=specialised_prefix(name))
    rng = np.random.default_rng(12)
    other_p = desc.parameter_vector() * rng.uniform(0.5, 1.5, len(desc.parameters))
    for quantity in C_QUANTITIES:
        if desc.dof > 4 and quantity == "jacobian_det" and len(derive_model(desc).kin.task_rows) != desc.dof:
            continue
        for q, dq, ddq, tau in _states(desc, seed=13, count=10):
            ref = numeric.evaluate(quantity, q=q, dq=dq, ddq=ddq, tau=tau)
            _assert_close(fixed.evaluate(quantity, q=q, dq=dq, ddq=ddq, tau=tau), ref, f"{name}_fixed_{quantity}")
            _assert_close(fixed.evaluate(quantity, q=q, dq=dq, ddq=ddq, tau=tau, p=other_p), ref,
                          f"{name}_fixed_{quantity} with another p")


@pytest.mark.parametrize("name", NAMES)
def test_specialised_variant_never_costs_more_operations(name):
    manifest = json.loads((GENERATED / name / "MANIFEST.json").read_text())
    fixed = manifest["specialised"]["kernels"]
    assert manifest["specialised"]["prefix"] == specialised_prefix(name)
    for kernel, record in manifest["kernels"].items():
        assert fixed[kernel]["operations"]["total"] <= record["operations"]["total"], kernel
    # folding must pay off where the parameters are symbols in the robot file
    if name == "enp3dof":
        assert fixed["mass_matrix"]["operations"]["total"] < 0.6 * manifest["kernels"]["mass_matrix"]["operations"]["total"]


@pytest.mark.parametrize("name", ["planar2r", "enp3dof"])
def test_subs_equals_lambdify_for_dynamics(robots, name):
    """The slow exact rung: SymPy subs + evalf at two states."""
    desc, numeric, _ = robots(name)
    model = numeric.model
    for q, dq, ddq, _ in _states(desc, seed=12, count=2):
        values = dict(zip(model.q, q)) | dict(zip(model.dq, dq)) | dict(zip(model.ddq, ddq))
        values |= dict(zip(model.p, desc.parameter_vector()))
        for quantity in ("mass_matrix", "coriolis", "gravity", "inverse_dynamics"):
            exact = substitute_numbers(symbolic_quantity(model, quantity), values)
            _assert_close(numeric.evaluate(quantity, q=q, dq=dq, ddq=ddq), exact, quantity)


@pytest.mark.parametrize("name", NAMES)
def test_compiled_c_equals_pinocchio(robots, name):
    desc, _, compiled = robots(name)
    model = build_pinocchio_model(ROBOTS / f"{name}.yaml")
    data = model.createData()
    for q, dq, ddq, tau in _states(desc, seed=21, count=10):
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        _assert_close(compiled.evaluate("mass_matrix", q=q), mass, "M")
        rigid = compiled.evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq) - compiled.evaluate("friction", dq=dq)
        _assert_close(rigid.ravel(), pin.rnea(model, data, q, dq, ddq), "tau")
        aba_tau = tau + compiled.evaluate("friction", dq=dq).ravel()  # Pinocchio has no friction
        _assert_close(compiled.evaluate("forward_dynamics", q=q, dq=dq, tau=aba_tau).ravel(),
                      pin.aba(model, data, q, dq, tau), "ddq")


def test_forward_dynamics_rejects_non_finite_input(robots):
    desc, _, compiled = robots("enp3dof")
    q = (ctypes.c_double * 3)(0.1, float("nan"), 0.2)
    zeros = (ctypes.c_double * 3)(0, 0, 0)
    out = (ctypes.c_double * 3)(7, 7, 7)
    p = (ctypes.c_double * len(desc.parameters))(*desc.parameter_vector())
    status = compiled.call("forward_dynamics", q, zeros, zeros, p, out)
    assert status == 6  # ENP3DOF_BAD_INPUT
    assert list(out) == [0.0, 0.0, 0.0]


# ------------------------------------------------------------------- IK in C


def test_closed_form_ik_in_c_matches_python(robots):
    from generator.derive.ik import closed_form_for

    desc, numeric, compiled = robots("enp3dof")
    solver = closed_form_for(desc)
    p = desc.parameter_vector()
    c_p = (ctypes.c_double * len(p))(*p)
    rng = np.random.default_rng(30)
    for _ in range(100):
        q = rng.uniform(-np.pi, np.pi, 3)
        target = numeric.evaluate("position", q=q).ravel()
        python = solver.solve(target, p)
        for branch in range(4):
            out = (ctypes.c_double * 3)()
            status = compiled.call("ik_closed_form", (ctypes.c_double * 3)(*target), branch, c_p, out)
            expected = python[branch]
            assert status == {"ok": 0, "singular": 1}[expected.status]
            np.testing.assert_allclose(list(out), expected.q, atol=1e-12)
    out = (ctypes.c_double * 3)(9, 9, 9)
    assert compiled.call("ik_closed_form", (ctypes.c_double * 3)(3.0, 3.0, 3.0), 0, c_p, out) == 2
    assert list(out) == [9, 9, 9]
    assert compiled.call("ik_closed_form", (ctypes.c_double * 3)(0.2, 0.4, 0.7), 4, c_p, out) == 6


@pytest.mark.parametrize("name", NAMES)
def test_numeric_ik_in_c_converges(robots, name):
    desc, numeric, compiled = robots(name)
    rng = np.random.default_rng(31)
    p = desc.parameter_vector()
    c_p = (ctypes.c_double * len(p))(*p)
    lower = np.array([max(j.limits.lower, -np.pi) for j in desc.joints])
    upper = np.array([min(j.limits.upper, np.pi) for j in desc.joints])
    for _ in range(10):
        q = rng.uniform(lower, upper)
        target = numeric.evaluate("position", q=q).ravel()
        q0 = np.clip(q + rng.uniform(-0.2, 0.2, desc.dof), lower, upper)
        out = (ctypes.c_double * desc.dof)()
        residual = ctypes.c_double()
        status = compiled.call("ik_numeric", (ctypes.c_double * 3)(*target), (ctypes.c_double * desc.dof)(*q0),
                               c_p, 200, ctypes.c_double(1e-10), out, ctypes.byref(residual))
        assert status == 0, (name, q, residual.value)
        np.testing.assert_allclose(numeric.evaluate("position", q=list(out)).ravel(), target, atol=1e-9)
    far = (ctypes.c_double * 3)(10.0, 10.0, 10.0)
    out = (ctypes.c_double * desc.dof)()
    residual = ctypes.c_double()
    status = compiled.call("ik_numeric", far, (ctypes.c_double * desc.dof)(*np.zeros(desc.dof)), c_p, 50,
                           ctypes.c_double(1e-10), out, ctypes.byref(residual))
    assert status == 4 and np.isfinite(residual.value) and residual.value > 1.0


# -------------------------------------------------- provenance, determinism


@pytest.mark.parametrize("name", NAMES)
def test_provenance_header(name):
    desc = load_description(ROBOTS / f"{name}.yaml")
    files = sorted((GENERATED / name).glob("*.[ch]"))
    assert len(files) >= 10
    for path in files:
        if path.name == "robogen_numeric.h":
            continue  # hand-written, copied verbatim: test_numeric_core_is_one_shared_copy
        head = path.read_text().split("*/", 1)[0]
        assert f"source:    robots/{name}.yaml (sha256 {desc.sha256})" in head
        assert re.search(r"template:  templates/(model|blocks|sfunction|mex|harness)/\S+\.jinja", head), head
        assert "generator: generator " in head and "sympy " in head
        text = path.read_text()
        assert not re.search(r"\b20\d\d-\d\d-\d\d\b|\b\d\d:\d\d:\d\d\b", text), "timestamp in output"
        assert "/work/" not in text and "/home/" not in text and "/tmp/" not in text
    manifest = json.loads((GENERATED / name / "MANIFEST.json").read_text())
    assert manifest["source_sha256"] == hashlib.sha256((ROBOTS / f"{name}.yaml").read_bytes()).hexdigest()
    for kernel in ("mass_matrix", "inverse_dynamics", "jacobian"):
        assert manifest["kernels"][kernel]["operations"]["total"] > 0


@pytest.mark.parametrize("name", NAMES)
def test_numeric_core_is_one_shared_copy(name):
    """Each robot folder holds a verbatim copy of the numeric core, listed in
    its MANIFEST and included by the model and block sources, which define
    none of its helpers themselves."""
    folder = GENERATED / name
    core = (ROOT / "templates" / "common" / "robogen_numeric.h").read_bytes()
    assert (folder / "robogen_numeric.h").read_bytes() == core
    assert "robogen_numeric.h" in json.loads((folder / "MANIFEST.json").read_text())["files"]
    helpers = set(re.findall(rb"^static inline \w+ \*?(robogen_\w+)\(", core, flags=re.M))
    assert {b"robogen_cholesky", b"robogen_cholesky_solve", b"robogen_spd_solve", b"robogen_lu_det",
            b"robogen_saturate", b"robogen_wrap_to_pi"} <= helpers
    for source in (f"{name}_model.c", f"{specialised_prefix(name)}_model.c", f"{name}_blocks.c"):
        text = (folder / source).read_text()
        assert f"#include {NUMERIC}" in text, source
        assert "robogen_" in text.split(f"#include {NUMERIC}", 1)[1], source
        defined = set(re.findall(r"^(?:static )?(?:inline )?(?:int|double|void) \*?(\w+)\(", text, flags=re.M))
        assert not {d for d in defined if d.startswith("robogen_")}, source
        copies = ("_cholesky", "_cholesky_solve", "_spd_solve", "_lu_det", "_clip", "_clamp", "_wrap", "_all_finite")
        assert not [d for d in defined if d.endswith(copies)], source
        assert "sqrt(d)" not in text and "3.14159265358979323846" not in text, source


def test_newton_euler_inverse_dynamics_is_cheaper_than_lagrange():
    manifest = json.loads((GENERATED / "puma560" / "MANIFEST.json").read_text())
    ne = manifest["kernels"]["inverse_dynamics"]["operations"]["total"]
    assert ne < manifest["inverse_dynamics_lagrange_form_operations"]


@pytest.mark.parametrize("name", ["planar2r", "enp3dof", "scara"])
def test_generated_folder_is_current(name):
    """What the generator renders now is byte-identical to what is committed."""
    robot, files = render_robot(ROBOTS / f"{name}.yaml", samples=50)
    committed = {p.name: p.read_bytes() for p in (GENERATED / robot).iterdir()}
    rendered = {f.name: f.text.encode() for f in files}
    assert rendered.keys() == committed.keys()
    for key in rendered:
        assert rendered[key] == committed[key], f"generated/{robot}/{key} is stale: run make regenerate"


@pytest.mark.slow
def test_regeneration_is_deterministic_under_hash_seeds(tmp_path):
    """Every robot regenerated from scratch (no model cache) under hash seed 1 is
    byte for byte the committed generated/, which `make regenerate` writes under
    hash seed 0 (the Makefile's): the output does not depend on the seed. The
    file sets are equal too, so this is also `make check-generated` (which CI
    therefore does not run a second time)."""
    robots = [str(ROBOTS / f"{n}.yaml") for n in NAMES]
    env = dict(os.environ, PYTHONHASHSEED="1", ROBOGEN_CACHE="off")
    proc = subprocess.run([sys.executable, "-m", "generator", "regenerate", *robots, "--out", str(tmp_path),
                           "--samples", "5"], cwd=ROOT, env=env, capture_output=True, text=True, timeout=1200)
    assert proc.returncode == 0, proc.stderr
    written = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*") if p.is_file())
    committed = sorted(p.relative_to(GENERATED) for p in GENERATED.rglob("*") if p.is_file())
    assert written == committed and written
    for rel in written:
        # (the sample count is not part of the output)
        assert (tmp_path / rel).read_bytes() == (GENERATED / rel).read_bytes(), f"generated/{rel} differs"


@pytest.mark.parametrize(
    "name_field",
    ["x; } void evil(void) { ", "int", "p__x", "robot name with spaces"],
)
def test_injection_through_names_is_rejected_before_writing(tmp_path, name_field):
    text = (ROBOTS / "planar2r.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("  lc1: {value: 0.5,", f"  {json.dumps(name_field)}: 1.0\n  lc1: {{value: 0.5,", 1))
    out = tmp_path / "out"
    with pytest.raises(DescriptionError, match="parameters"):
        regenerate(bad, out, samples=5)
    assert not out.exists()


def test_injection_through_robot_name_and_doc_is_rejected(tmp_path):
    text = (ROBOTS / "planar2r.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("name: planar2r", 'name: "planar2r_model_h */ #include <stdio.h> /*"'))
    with pytest.raises(DescriptionError, match="name"):
        regenerate(bad, tmp_path / "out", samples=5)
    bad.write_text(text.replace("l1: {value: 1.0, unit: m}", 'l1: {value: 1.0, unit: m, doc: "x */ int evil; /*"}'))
    with pytest.raises(DescriptionError, match=r"\*/"):
        regenerate(bad, tmp_path / "out", samples=5)
    assert not (tmp_path / "out").exists()


def test_compile_library_reports_errors(tmp_path):
    bad = tmp_path / "bad.c"
    bad.write_text("int f(void) { return; }\n")
    with pytest.raises(RuntimeError, match="bad.c"):
        compile_library([bad], [tmp_path], tmp_path / "libbad.so")


# ------------------------------------------------- specialised constants


def test_folding_combines_constants_without_distributing():
    from generator.emit.plan import plan_kernel

    m, l, x, y = sp.symbols("m l x y")
    matrix = sp.Matrix([m * l * x + 2 * m * x, m * (l + x), -m * (x + y), m * l])
    plan = plan_kernel("k", matrix, {"q": [x, y], "p": [m, l]}, prefix="r", doc="", unit="",
                       constants={m: 3.0, l: 0.5})
    printed = [a.expression for a in plan.outputs]
    assert printed[0] == "7.5*q[0]"  # (3*0.5 + 2*3) x: one multiplication
    assert printed[3] == "1.5"
    assert plan.unused_inputs == ("p",)
    runtime = plan_kernel("k", matrix, {"q": [x, y], "p": [m, l]}, prefix="r", doc="", unit="")
    assert plan.operations.total < runtime.operations.total
    # m (l + x) stays a product of a constant and a sum, not 1.5 + 3 x
    assert plan_kernel("k", sp.Matrix([m * (l + x) * y]), {"q": [x, y]}, prefix="r", doc="", unit="",
                       constants={m: 3.0, l: 0.5}).operations.total == 3


def test_negative_constants_print_as_valid_c(tmp_path):
    from generator.emit.plan import plan_kernel

    m, x = sp.symbols("m x")
    plan = plan_kernel("k", sp.Matrix([x - m, -m * x + sp.sin(m * x)]), {"q": [x]}, prefix="r", doc="",
                       unit="", constants={m: -0.25})
    body = "\n".join(f"    const double {a.target} = {a.expression};" for a in plan.temporaries)
    body += "\n" + "\n".join(f"    {a.target} = {a.expression};" for a in plan.outputs)
    source = tmp_path / "k.c"
    source.write_text('#include "robogen_numeric.h"\nvoid k(const double q[1], double out[2]);\n'
                      f"void k(const double q[1], double out[2])\n{{\n{body}\n}}\n")
    lib = compile_library([source], [ROOT / "templates" / "common"], tmp_path / "libk.so")
    out = (ctypes.c_double * 2)()
    ctypes.CDLL(str(lib)).k((ctypes.c_double * 1)(0.7), out)
    assert out[0] == pytest.approx(0.95, abs=1e-15)
    assert out[1] == pytest.approx(0.25 * 0.7 + np.sin(-0.175), abs=1e-15)


def test_folding_rejects_non_finite_constants():
    from generator.emit.plan import plan_kernel

    m, x = sp.symbols("m x")
    with pytest.raises(ValueError, match="non-finite"):
        plan_kernel("k", sp.Matrix([x / m + 1 / m]), {"q": [x]}, prefix="r", doc="", unit="", constants={m: 0.0})


def test_folding_keeps_what_has_nothing_to_fold_and_adds_coefficients_exactly():
    """The folder returns a subtree with no constant in it as the same object
    (no rebuild), and sums the coefficients of equal terms as 30-digit Floats:
    written here with mpmath (not the folder's arithmetic), 1/3 + 1/7 - 1 + 1
    of x y, and 1 - 1 of y, which vanishes."""
    import mpmath

    from generator.emit.plan import _Folder

    a, b, x, y, z = sp.symbols("a b x y z")
    folder = _Folder({a: 1.0 / 3.0, b: 1.0 / 7.0})
    plain = sp.sin(x * y) + x * (y + z) - z**2
    assert folder.fold(plain, "t") is plain
    total = sp.Add(a * x * y, b * x * y, -x * y, x * y, evaluate=False)
    folded = folder.fold(total, "t")
    (symbol, value), = folder.literals.items()
    with mpmath.workdps(30):
        expected = float(mpmath.mpf(1.0 / 3.0) + mpmath.mpf(1.0 / 7.0) - 1 + 1)
    assert value == expected and folded == symbol * x * y
    assert folder.fold(sp.Add(y, -y, x, evaluate=False), "t") == x
