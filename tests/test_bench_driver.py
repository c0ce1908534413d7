"""The kernel benchmark's driver (benchmarks/driver/bench.c) on our own
variants: it must build, verify one variant against another on its 1000
seeded states, catch a wrong one, and time them. The peers (Pinocchio,
CasADi, SymForce) take minutes to compile and run in `make bench` only."""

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
    assert len(rows) == 6 and all(float(r[3]) > 0 for r in rows)
    assert subprocess.run([str(binary), "count", "ours", "aba"]).returncode == 0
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
    bad = kernels.Variant("bad", "bad", "c", (wrong,), variants[0].include_dirs, friction=True)
    binary = kernels.build_binary("enp3dof", [variants[0], bad], tmp_path)
    verify = subprocess.run([str(binary), "verify"], capture_output=True, text=True)
    assert verify.returncode == 1
    assert "bad rnea" in verify.stdout and "FAIL" in verify.stdout.split("bad rnea")[1].splitlines()[0]
    crba = [line for line in verify.stdout.splitlines() if line.startswith("verify bad crba")]
    assert crba and crba[0].endswith(" ok")
