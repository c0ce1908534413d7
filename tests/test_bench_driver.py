"""The kernel benchmark's driver (benchmarks/driver/bench.c) on our own
variants: it must build, verify one variant against another on its 1000
seeded states, catch a wrong one, and time them. The peers (Pinocchio,
CasADi, SymForce) take minutes to compile and run in `make bench` only;
the 3-D recursions, the SymPy and CasADi 3-D peers of the thesis arm and
the runtime-parameter layout are checked here."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks import kernels  # noqa: E402


def _variants(tmp_path):
    return kernels.our_variants("enp3dof", kernels.ROBOTS["enp3dof"], tmp_path)


def test_driver_verifies_and_times_our_variants(tmp_path):
    binary = kernels.build_binary("enp3dof", _variants(tmp_path), tmp_path)
    verify = subprocess.run([str(binary), "verify"], capture_output=True, text=True)
    assert verify.returncode == 0, verify.stdout
    lines = verify.stdout.splitlines()
    assert [line.split()[1:3] for line in lines] == [["ours_fixed", f] for f in kernels.FUNCTIONS]
    assert all(float(line.split()[3]) < 1e-13 for line in lines)
    timing = subprocess.run([str(binary), "time", "3"], capture_output=True, text=True, check=True)
    rows = [line.split() for line in timing.stdout.splitlines()]
    assert len(rows) == 2 * len(kernels.FUNCTIONS) and all(float(r[3]) > 0 for r in rows)
    only = subprocess.run([str(binary), "time", "2", "aba_derivatives"], capture_output=True, text=True, check=True)
    assert [line.split()[1:3] for line in only.stdout.splitlines()] == [
        ["ours", "aba_derivatives"], ["ours_fixed", "aba_derivatives"]]
    assert subprocess.run([str(binary), "count", "ours", "aba"]).returncode == 0
    assert subprocess.run([str(binary), "count", "ours", "rnea_derivatives"]).returncode == 0
    assert subprocess.run([str(binary), "count", "nobody", "aba"], capture_output=True).returncode == 2


def test_driver_catches_a_wrong_variant(tmp_path):
    variants = _variants(tmp_path)
    wrong = tmp_path / "wrong.c"
    wrong.write_text(
        '#include "enp3dof_fixed_model.c"\n'
        "void bad_rnea(const double *q, const double *dq, const double *ddq, double *tau)\n"
        "{ enp3dof_fixed_inverse_dynamics(q, dq, ddq, enp3dof_fixed_default_params, tau); tau[1] *= 1.000001; }\n"
        "void bad_crba(const double *q, double *m) { enp3dof_fixed_mass_matrix(q, enp3dof_fixed_default_params, m); }\n"
        "void bad_aba(const double *q, const double *dq, const double *tau, double *ddq)\n"
        "{ (void)enp3dof_fixed_forward_dynamics(q, dq, tau, enp3dof_fixed_default_params, ddq); }\n"
        "void bad_friction(const double *dq, double *out) { enp3dof_fixed_friction(dq, enp3dof_fixed_default_params, out); }\n")
    bad = kernels.Variant("bad", "bad", "c", (wrong,), variants[0].include_dirs, friction=True,
                          functions=("rnea", "crba", "aba"))  # no derivatives: their rows are skipped
    binary = kernels.build_binary("enp3dof", [variants[0], bad], tmp_path)
    verify = subprocess.run([str(binary), "verify"], capture_output=True, text=True)
    assert verify.returncode == 1
    assert "bad rnea" in verify.stdout and "FAIL" in verify.stdout.split("bad rnea")[1].splitlines()[0]
    crba = [line for line in verify.stdout.splitlines() if line.startswith("verify bad crba")]
    assert crba and crba[0].endswith(" ok")
    assert "derivatives" not in verify.stdout


def test_runtime_parameters_live_in_another_translation_unit(tmp_path):
    """``ours`` reads p[] from a non-const buffer that only another object defines."""
    runtime = _variants(tmp_path)[0]
    assert runtime.name == "ours" and runtime.needs_init
    adapter, params = runtime.sources
    assert adapter.name == "ours_enp3dof_adapter.c" and params.name == "ours_enp3dof_params.c"
    text = adapter.read_text()
    assert "extern double ours_enp3dof_params[ENP3DOF_NP];" in text
    assert "default_params" not in text.split("extern double", 1)[1]  # no kernel gets the constants
    assert '#include "enp3dof_model.c"' not in params.read_text()  # the buffer's TU has no kernels
    kernels.build_binary("enp3dof", [runtime], tmp_path)
    symbols = {}
    for source in runtime.sources:
        obj = tmp_path / f"{runtime.tag}_{source.stem}.o"
        nm = subprocess.run(["nm", str(obj)], capture_output=True, text=True, check=True).stdout
        symbols[source.name] = {line.split()[-1]: line.split()[-2] for line in nm.splitlines()}
    assert symbols[adapter.name]["ours_enp3dof_params"] == "U"  # used, not defined, by the kernels
    assert symbols[params.name]["ours_enp3dof_params"] in "BD"  # defined writable (bss/data) there
    assert "ours_enp3dof_rnea" not in symbols[params.name]


def test_flag_sets_and_x86_64_v3_detection(tmp_path):
    cpuinfo = tmp_path / "cpuinfo"
    cpuinfo.write_text("flags\t\t: fpu sse2 avx fma\n")
    assert list(kernels.supported_flag_sets(cpuinfo)) == ["-O3"]
    cpuinfo.write_text("flags\t\t: fpu sse2 " + " ".join(kernels.X86_64_V3) + "\n")
    assert list(kernels.supported_flag_sets(cpuinfo)) == list(kernels.FLAG_SETS)
    assert kernels.FLAG_SETS["-O3 -march=x86-64-v3 -ffp-contract=fast"] == (
        "-march=x86-64-v3", "-ffp-contract=fast")


def test_three_d_recursions_agree_with_pinocchio():
    """The link-frame RNEA, the RNEA columns of M and M + LDL^T, on floats, against
    Pinocchio's Python API at 1e-10 (the traced peers are these same functions)."""
    import numpy as np
    import pinocchio as pin

    from benchmarks.peers import linkframe, spatial
    from benchmarks.peers.reference import chain_from_model, reference_model

    for path in (kernels.ROBOTS["puma560"], kernels.ROBOTS["panda"]):
        model = reference_model(path)
        chain, data = chain_from_model(model), model.createData()
        rng = np.random.default_rng(3)
        for _ in range(50):
            q, dq, x = (rng.uniform(-1.5, 1.5, model.nv) for _ in range(3))
            scale = lambda ref: np.maximum(1.0, np.abs(ref))  # noqa: E731
            tau = pin.rnea(model, data, q, dq, x)
            mine = np.array(linkframe.rnea(chain, spatial.FLOAT, list(q), list(dq), list(x)))
            assert np.max(np.abs(mine - tau) / scale(tau)) < 1e-10
            m = pin.crba(model, data, q)
            m = np.triu(m) + np.triu(m, 1).T
            columns = np.array(linkframe.crba_columns(chain, spatial.FLOAT, list(q)))
            assert np.max(np.abs(columns - m) / scale(m)) < 1e-10
            ddq = pin.aba(model, data, q, dq, x)
            for form in linkframe.MASS_FORMS:
                fd = np.array(linkframe.forward_dynamics(chain, spatial.FLOAT, list(q), list(dq), list(x), form))
                assert np.max(np.abs(fd - ddq) / scale(ddq)) < 1e-10


def test_sympy_and_casadi_3d_peers_compile_and_agree_with_pinocchio(tmp_path):
    """The generated C of the SymPy peer and of CasADi's 3-D form, through ctypes,
    against Pinocchio's Python API on 1000 seeded states (1e-10)."""
    from benchmarks.peers import build, casadi_peer, sympy_peer
    from benchmarks.peers.reference import chain_from_model, reference_model

    path = kernels.ROBOTS["enp3dof"]
    model = reference_model(path)
    chain = chain_from_model(model)
    ref = build.reference_states(path, model)
    for variant in (sympy_peer.build(chain, "enp3dof", tmp_path), casadi_peer.build(chain, "enp3dof", tmp_path, "3d")):
        library, _ = build.compile_cached(variant, tmp_path / f"lib{variant.tag}.so")
        errors = build.verify(build.PeerLibrary.load(variant, library), ref)
        assert all(errors[f] < 1e-10 for f in build.FUNCTIONS), (variant.tag, errors)


def _pinocchio_derivatives(model, function, q, dq, x):
    """The oracle: Pinocchio's Python API, the ABI's column-major n x 2n / n x 3n block."""
    import numpy as np
    import pinocchio as pin

    data = model.createData()
    if function == "rnea_derivatives":
        blocks = pin.computeRNEADerivatives(model, data, q, dq, x)[:2]
    else:
        blocks = pin.computeABADerivatives(model, data, q, dq, x)
    return np.hstack(blocks).flatten(order="F")


def test_derivative_rows_agree_with_pinocchio_python_api(tmp_path):
    """The CasADi AD peers (both forms, through ctypes, 1000 seeded states) and our kernels
    (through the driver's dump, friction removed as for the timing rows) against
    pinocchio.computeRNEADerivatives / computeABADerivatives at 1e-9."""
    import ctypes

    import numpy as np

    from benchmarks.peers import build, casadi_peer
    from benchmarks.peers.reference import chain_from_model, reference_model
    from benchmarks.peers.variant import DERIVATIVES, output_columns

    path = kernels.ROBOTS["enp3dof"]
    model = reference_model(path)
    n, chain = model.nv, chain_from_model(model)
    ref = build.reference_states(path, model)
    pointer = ctypes.POINTER(ctypes.c_double)
    for form in ("spatial", "3d"):
        variant = casadi_peer.build(chain, "enp3dof", tmp_path, form)
        assert set(DERIVATIVES) <= set(variant.functions)
        library, _ = build.compile_cached(variant, tmp_path / f"lib{variant.tag}.so")
        handle = ctypes.CDLL(str(library))
        for function, third in (("rnea_derivatives", ref.ddq), ("aba_derivatives", ref.tau_in)):
            fn = getattr(handle, variant.symbol(function))
            fn.argtypes, fn.restype = [pointer] * 4, None
            worst = 0.0
            for k in range(len(ref.q)):
                args = [np.ascontiguousarray(a[k]) for a in (ref.q, ref.dq, third)]
                out = np.zeros(n * output_columns(function, n))
                fn(*(a.ctypes.data_as(pointer) for a in args), out.ctypes.data_as(pointer))
                want = _pinocchio_derivatives(model, function, *args)
                worst = max(worst, float(np.max(np.abs(out - want) / np.maximum(1.0, np.abs(want)))))
            assert worst < 1e-9, (variant.tag, function, worst)

    variants = _variants(tmp_path)
    binary = kernels.build_binary("enp3dof", variants, tmp_path)
    errors = kernels.verify_with_python(binary, "enp3dof", variants, DERIVATIVES)
    assert sorted(errors) == sorted((v.name, f) for v in variants for f in DERIVATIVES)
    assert all(e < 1e-9 for e in errors.values()), errors
    states = subprocess.run([str(binary), "dump", "ours", "aba_derivatives"], capture_output=True, text=True,
                            check=True).stdout.splitlines()
    assert len(states) == 1000 and len(states[0].split()) == 1 + 3 * n + 3 * n * n


def test_harness_speed_benchmark_reads_its_scenario():
    """benchmarks/harness_speed.py's Python peers take the scenario's own gains
    (the benchmark once crashed there, after its first lines, in `make bench` only)."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import harness_speed

    numeric, gains = harness_speed.python_model()
    assert [g.shape for g in gains] == [(3,)] * 3 and all(float(g.min()) > 0.0 for g in gains)
    assert harness_speed.numpy_loop(20, 1e-4) > 0.0
