"""Kernel speed: our generated C against the peers, in one driver.

For each robot (the thesis arm, the PUMA 560, the 7-DOF Franka Panda) this
builds one benchmark binary from ``benchmarks/driver/bench.c`` and every
variant's sources, verifies every variant against Pinocchio on 1000 seeded
states (1e-10), times inverse dynamics (RNEA), the mass matrix (CRBA) and
forward dynamics (ABA) in interleaved rounds, and counts instructions per
call with callgrind. The same for the derivatives (``--functions``):
``rnea_derivatives`` ([d tau / d q, d tau / d dq], n x 2n) and
``aba_derivatives`` ([d ddq / d q, d ddq / d dq, M^-1], n x 3n): ours are
the generated ``inverse_dynamics_derivatives`` / ``forward_dynamics_derivatives``
kernels, Pinocchio's are ``computeRNEADerivatives`` / ``computeABADerivatives``,
CasADi's ``casadi.jacobian`` of its traced recursions (both forms); each
variant is verified in the binary against Pinocchio's C++ (1e-9) and, from a
dump of its outputs, against Pinocchio's Python API (1e-9). Variants:

* ``ours``: the generated model C with a truly runtime parameter vector:
  ``p`` is a non-const buffer defined in a separately compiled translation
  unit (``<tag>_params.c``), filled by ``<tag>_init`` before timing, so the
  compiler cannot fold a parameter into the kernels;
* ``ours_fixed``: the specialised variant (parameters folded in);
* ``ours_fixed_nf``: the same, generated from a copy of the robot file
  without friction and rotor damping: the peers' semantics (our kernels
  otherwise compute friction too, which the peers do not);
* ``ours_libm``: that specialised C again, with libm's ``sin`` and ``cos``
  in place of ``robogen_sincos`` (``-DROBOGEN_LIBM_TRIG``): the part of
  our lead that is the trigonometry (about 170 instructions a pair with
  libm, 90 with ours) is the difference of the two rows;
* ``pinocchio``: Pinocchio C++ (header-only) on the same model;
* ``casadi`` / ``casadi_3d``: CasADi-generated C, traced in SX from the
  spatial recursions (RNEA, CRBA, ABA) / from the 3-D link-frame ones
  (Newton-Euler RNEA, CRBA, M + LDL^T solve for forward dynamics);
* ``symforce`` / ``symforce_3d``: SymForce-generated C++ of the same two
  forms (if it installs);
* ``sympy``: plain SymPy 3-D Newton-Euler, ``sympy.cse``, SymPy's C printer.

SymForce and SymPy have no derivative functions (their rows are absent).

Every variant is built and measured with each flag set of ``FLAG_SETS``
(``-O3``; ``-O3 -march=x86-64-v3 -ffp-contract=fast``, if this CPU has
x86-64-v3), C and C++ alike. Run with ``make bench`` or
``PYTHONPATH=. .venv/bin/python benchmarks/kernels.py [--robots ...] [--flags ...]
[--functions ...]``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks import callgrind  # noqa: E402
from benchmarks.peers.variant import ALL_FUNCTIONS, DERIVATIVES, output_columns  # noqa: E402

import yaml  # noqa: E402

from generator.verify.checks import check_model  # noqa: E402
from generator.describe import load_description  # noqa: E402
from generator.errors import DescriptionError  # noqa: E402
from generator.emit.kernels import plan_model  # noqa: E402
from generator.emit.pipeline import regenerate, specialised_prefix  # noqa: E402
from generator.emit.render import numeric_header, render_model, write_into  # noqa: E402
from generator.derive.model import derive_model  # noqa: E402
from generator import progress  # noqa: E402

BUILD = ROOT / "build" / "kernels"
DRIVER = ROOT / "benchmarks" / "driver" / "bench.c"
FUNCTIONS = ALL_FUNCTIONS
"""rnea, crba, aba, rnea_derivatives, aba_derivatives (``benchmarks.peers.variant``)."""
DERIVATIVE_TOLERANCE = 1e-9
"""Largest relative error of a derivative variant against Pinocchio's Python API."""
ROBOTS = {
    "enp3dof": ROOT / "robots" / "enp3dof.yaml",
    "puma560": ROOT / "robots" / "puma560.yaml",
    "panda": ROOT / "benchmarks" / "robots" / "panda.yaml",
}
CFLAGS = ["-O3", "-std=c99", "-fno-math-errno"]
CXXFLAGS = ["-O3", "-std=c++17", "-fno-math-errno"]
FLAG_SETS: dict[str, tuple[str, ...]] = {
    "-O3": (),
    "-O3 -march=x86-64-v3 -ffp-contract=fast": ("-march=x86-64-v3", "-ffp-contract=fast"),
}
"""Flags added to every C and C++ compile (driver, ours, peers), per set."""
X86_64_V3 = ("avx", "avx2", "bmi1", "bmi2", "f16c", "fma", "abm", "movbe", "xsave")
"""The /proc/cpuinfo flags x86-64-v3 needs (abm: lzcnt)."""


def supported_flag_sets(cpuinfo: Path = Path("/proc/cpuinfo")) -> dict[str, tuple[str, ...]]:
    """``FLAG_SETS`` without the x86-64-v3 set when this CPU lacks one of its features."""
    try:
        flags = next((line.split(":", 1)[1].split() for line in cpuinfo.read_text().splitlines()
                      if line.startswith("flags")), [])
    except OSError:
        flags = []
    has_v3 = all(f in flags for f in X86_64_V3)
    return {name: extra for name, extra in FLAG_SETS.items()
            if has_v3 or "-march=x86-64-v3" not in extra}


def flag_dir(flags: str) -> str:
    """A folder name for a flag set ('O3', 'O3_march_x86-64-v3_ffp-contract_fast')."""
    return "_".join(part.lstrip("-").replace("=", "_") for part in flags.split())


@dataclass(frozen=True)
class Variant:
    """One implementation with the uniform ABI (``<tag>_rnea`` ...)."""

    name: str
    tag: str
    language: str  # "c" or "c++"
    sources: tuple[Path, ...]
    include_dirs: tuple[Path, ...] = ()
    flags: tuple[str, ...] = ()
    needs_init: bool = False
    friction: bool = False  # our kernels include friction: the driver removes it
    link_flags: tuple[str, ...] = ()
    functions: tuple[str, ...] = FUNCTIONS  # those of FUNCTIONS it has
    private: str = ""  # symbols <private>_* of its objects made local (a second build of one model)


@dataclass
class Result:
    robot: str
    dof: int
    flags: str = "-O3"
    verify: dict[tuple[str, str], float] = field(default_factory=dict)
    time: dict[tuple[str, str], tuple[float, float, float]] = field(default_factory=dict)
    instructions: dict[tuple[str, str], float] = field(default_factory=dict)
    skipped: dict[str, str] = field(default_factory=dict)
    verify_python: dict[tuple[str, str], float] = field(default_factory=dict)


def generated_dir(robot: str, path: Path) -> Path:
    """The generated C of a robot: the committed ``generated/`` for shipped
    robots, else rendered under ``build/bench`` (written only on change)."""
    shipped = ROOT / "generated" / robot
    if path.parent == ROOT / "robots" and shipped.is_dir():
        return shipped
    out = BUILD / "generated"
    regenerate(path, out)
    return out / robot


def ours_adapter(robot: str, prefix: str, tag: str, out: Path, runtime_params: bool = False) -> Path:
    """A C file giving a generated model variant the uniform ABI.

    With ``runtime_params`` the kernels read ``p`` from ``<tag>_params``, a
    non-const buffer defined in another translation unit
    (``params_source``): nothing of it can be folded. Otherwise they get
    the model's constant ``<prefix>_default_params`` (the specialised
    variants, whose parameters are folded anyway).
    """
    upper = prefix.upper()
    params = f"{tag}_params" if runtime_params else f"{prefix}_default_params"
    extern = (f"/* defined, non-const, in {tag}_params.c (compiled on its own) */\n"
              f"extern double {tag}_params[{upper}_NP];\n") if runtime_params else ""
    text = f"""/* uniform benchmark ABI for {prefix}_model.c (written by benchmarks/kernels.py);
 * one translation unit with the model, as the peers' wrappers are with theirs */
#include "{prefix}_model.c"
{extern}
void {tag}_rnea(const double *q, const double *dq, const double *ddq, double *tau)
{{
    {prefix}_inverse_dynamics(q, dq, ddq, {params}, tau);
}}

void {tag}_crba(const double *q, double *m)
{{
    {prefix}_mass_matrix(q, {params}, m);
}}

void {tag}_aba(const double *q, const double *dq, const double *tau, double *ddq)
{{
    (void){prefix}_forward_dynamics(q, dq, tau, {params}, ddq);
}}

void {tag}_friction(const double *dq, double *out)
{{
    {prefix}_friction(dq, {params}, out);
}}

void {tag}_rnea_derivatives(const double *q, const double *dq, const double *ddq, double *out)
{{
    {prefix}_inverse_dynamics_derivatives(q, dq, ddq, {params}, out);
}}

void {tag}_aba_derivatives(const double *q, const double *dq, const double *tau, double *out)
{{
    (void){prefix}_forward_dynamics_derivatives(q, dq, tau, {params}, out);
}}

typedef char {tag}_nq_check[{upper}_NQ > 0 ? 1 : -1];
"""
    path = out / f"{tag}_adapter.c"
    path.write_text(text)
    return path


def params_source(prefix: str, tag: str, out: Path) -> Path:
    """``<tag>_params.c``: the runtime parameter buffer and ``<tag>_init``, which fills it
    with the model's defaults (its own translation unit: the kernels cannot see the values)."""
    upper = prefix.upper()
    text = f"""/* runtime parameters of {tag} (written by benchmarks/kernels.py): a non-const buffer,
 * defined here and compiled apart from the kernels, so that none of it is folded */
#include "{prefix}_model.h"

double {tag}_params[{upper}_NP];

void {tag}_init(void)
{{
    int i;
    for (i = 0; i < {upper}_NP; ++i) {{
        {tag}_params[i] = {prefix}_default_params[i];
    }}
}}
"""
    path = out / f"{tag}_params.c"
    path.write_text(text)
    return path


def our_variants(robot: str, path: Path, out: Path) -> list[Variant]:
    """``ours`` (runtime p in another translation unit) and ``ours_fixed`` (specialised)."""
    gen = generated_dir(robot, path)
    tag = f"ours_{robot}"
    runtime = Variant("ours", tag, "c", (ours_adapter(robot, robot, tag, out, runtime_params=True),
                                         params_source(robot, tag, out)), (gen,), needs_init=True,
                      friction=True)
    fixed_tag = f"ours_fixed_{robot}"
    fixed = Variant("ours_fixed", fixed_tag, "c",
                    (ours_adapter(robot, specialised_prefix(robot), fixed_tag, out),), (gen,), friction=True)
    return [runtime, fixed]


def frictionless_copy(path: Path, out: Path) -> Path | None:
    """The robot file without joint friction and rotor damping, renamed
    ``<robot>_nf``: our model with the peers' semantics (None if the robot
    has no friction to remove)."""
    data = yaml.safe_load(path.read_text())
    removed = False
    for joint in data["joints"]:
        removed |= joint.pop("friction", None) is not None
        drive = joint.get("drive")
        if isinstance(drive, dict):
            removed |= drive.pop("rotor_damping", None) is not None
    if not removed:
        return None
    data["name"] = f"{data['name']}_nf"
    copy = out / f"{data['name']}.yaml"
    copy.write_text(yaml.safe_dump(data, sort_keys=False))
    try:
        load_description(copy)
    except DescriptionError as error:  # parameters only friction used
        unused = str(error).split("defined but never used: ", 1)
        if len(unused) != 2:
            raise
        for name in unused[1].split(", "):
            del data["parameters"][name.strip()]
        copy.write_text(yaml.safe_dump(data, sort_keys=False))
    return copy


def libm_variant(robot: str, specialised: Variant, out: Path) -> Variant:
    """``ours_libm``: ``specialised`` (the peers' semantics) with libm's sin and cos for
    ``robogen_sincos`` (``-DROBOGEN_LIBM_TRIG``): what the kernels cost without our
    trigonometry. Its copy of the model's symbols is made local, so that it links beside
    ``specialised``."""
    source = specialised.sources[0]
    text = source.read_text().replace(specialised.tag, f"ours_libm_{robot}")
    included = next(line for line in text.splitlines() if line.startswith('#include "'))
    prefix = included.split('"')[1].removesuffix("_model.c")
    adapter = out / f"ours_libm_{robot}_adapter.c"
    adapter.write_text(text)
    return Variant("ours_libm", f"ours_libm_{robot}", "c", (adapter,), specialised.include_dirs,
                   flags=("-DROBOGEN_LIBM_TRIG",), friction=specialised.friction, private=prefix)


def frictionless_variant(robot: str, out: Path) -> Variant | None:
    """``ours_fixed_nf``: the specialised kernels of the frictionless copy."""
    out.mkdir(parents=True, exist_ok=True)
    copy = frictionless_copy(ROBOTS[robot], out)
    if copy is None:
        return None
    desc = load_description(copy)
    checked = check_model(derive_model(desc))
    plan = plan_model(checked, source=copy.name, specialise=True, prefix=specialised_prefix(desc.name))
    folder = out / "nf"
    write_into(folder, [numeric_header(), *render_model(plan)])
    tag = f"ours_fixed_nf_{robot}"
    adapter = ours_adapter(desc.name, plan.provenance.robot, tag, out)
    return Variant("ours_fixed_nf", tag, "c", (adapter,), (folder,))


_SIGNATURES = {
    "rnea": "const double *q, const double *dq, const double *ddq, double *tau",
    "crba": "const double *q, double *m",
    "aba": "const double *q, const double *dq, const double *tau, double *ddq",
    "rnea_derivatives": "const double *q, const double *dq, const double *ddq, double *out",
    "aba_derivatives": "const double *q, const double *dq, const double *tau, double *out",
}
"""The C prototype of each function of ``FUNCTIONS`` (after ``<tag>_<function>(``)."""


def variants_header(variants: list[Variant], nq: int, lower: list[float], upper: list[float]) -> str:
    """``variants.h``: declarations, uniform adapters and the variant table (a function a
    variant does not have is NULL)."""
    lines = ["/* written by benchmarks/kernels.py */", "#ifndef BENCH_VARIANTS_H", "#define BENCH_VARIANTS_H",
             f"#define BENCH_NQ {nq}", f"#define BENCH_NVARIANTS {len(variants)}",
             "#define M_PI_BOUND 3.141592653589793",
             "typedef void (*kernel_fn)(const double *a, const double *b, const double *c, double *out);",
             f"struct bench_variant {{ const char *name; void (*init)(void); kernel_fn fn[{len(FUNCTIONS)}];"
             " void (*friction)(const double *dq, double *out); };",
             "static const double bench_q_lower[BENCH_NQ] = {" + ", ".join(repr(v) for v in lower) + "};",
             "static const double bench_q_upper[BENCH_NQ] = {" + ", ".join(repr(v) for v in upper) + "};"]
    for v in variants:
        t = v.tag
        for function in v.functions:
            lines.append(f"void {t}_{function}({_SIGNATURES[function]});")
            call = f"{t}_crba(a, o);" if function == "crba" else f"{t}_{function}(a, b, c, o);"
            unused = "(void)b; (void)c; " if function == "crba" else ""
            lines.append(f"static void a_{t}_{function}(const double *a, const double *b, const double *c,"
                         f" double *o) {{ {unused}{call} }}")
        if v.needs_init:
            lines.append(f"void {t}_init(void);")
        if v.friction:
            lines.append(f"void {t}_friction(const double *dq, double *out);")
    rows = []
    for v in variants:
        t = v.tag
        init = f"{t}_init" if v.needs_init else "0"
        friction = f"{t}_friction" if v.friction else "0"
        fns = ", ".join(f"a_{t}_{f}" if f in v.functions else "0" for f in FUNCTIONS)
        rows.append(f'    {{"{v.name}", {init}, {{{fns}}}, {friction}}}')
    lines += ["static const struct bench_variant bench_variants[BENCH_NVARIANTS] = {", ",\n".join(rows), "};",
              "#endif"]
    return "\n".join(lines) + "\n"


def compile_cached(cmd: list[str], source: Path, obj: Path, includes: tuple[Path, ...]) -> None:
    """Compile unless ``obj`` was built by the same command from the same
    bytes of the source and of the files of its include folders inside this
    repository (Pinocchio's headers take minutes to compile; installed
    headers are pinned by the package versions)."""
    digest = hashlib.sha256(("\0".join(cmd) + "\0").encode() + source.read_bytes())
    for folder in includes:
        if folder.resolve().is_relative_to(ROOT):
            for path in sorted(folder.glob("*.[ch]*")):
                digest.update(path.name.encode() + path.read_bytes())
    key = digest.hexdigest()
    stamp = obj.with_suffix(".key")
    if obj.is_file() and stamp.is_file() and stamp.read_text() == key:
        return
    subprocess.run(cmd, check=True)
    stamp.write_text(key)


def build_binary(robot: str, variants: list[Variant], out: Path, extra: tuple[str, ...] = ()) -> Path:
    """The driver linked with every variant, each source its own object, all with ``extra``."""
    out.mkdir(parents=True, exist_ok=True)
    desc = load_description(ROBOTS[robot])
    lower = [j.limits.lower for j in desc.joints]
    upper = [j.limits.upper for j in desc.joints]
    (out / "variants.h").write_text(variants_header(variants, desc.dof, lower, upper))
    objects = []
    for v in variants:
        for source in v.sources:
            obj = out / f"{v.tag}_{source.stem}.o"
            compiler, flags = (["gcc"], CFLAGS) if v.language == "c" and source.suffix == ".c" else (["g++"], CXXFLAGS)
            cmd = [*compiler, *flags, *v.flags, *extra, *[f"-I{d}" for d in v.include_dirs], "-c", str(source), "-o", str(obj)]
            compile_cached(cmd, source, obj, v.include_dirs)
            if v.private:
                subprocess.run(["objcopy", "--wildcard", f"--localize-symbol={v.private}_*", str(obj)], check=True)
            objects.append(obj)
    driver = out / "bench.o"
    subprocess.run(["gcc", *CFLAGS, "-std=gnu99", *extra, f"-I{out}", "-c", str(DRIVER), "-o", str(driver)],
                   check=True)
    binary = out / "bench"
    link_flags = sorted({f for v in variants for f in v.link_flags})
    subprocess.run(["g++", "-O3", *extra, str(driver), *map(str, objects), "-o", str(binary), *link_flags, "-lm"],
                   check=True)
    return binary


def peer_variants(robot: str, out: Path, functions: tuple[str, ...] = FUNCTIONS
                  ) -> tuple[list[Variant], dict[str, str]]:
    """The peers built by ``benchmarks/peers`` that have one of ``functions``
    (Pinocchio first: the reference)."""
    from benchmarks.peers import build_peers

    variants, skipped = [], {}
    peers = sorted(build_peers(ROBOTS[robot], out / "peers", functions), key=lambda v: v.peer != "pinocchio")
    for peer in peers:
        if not peer.available:
            skipped[peer.peer] = peer.reason
            continue
        variants.append(Variant(peer.peer, peer.tag, peer.language, tuple(peer.sources),
                                tuple(peer.include_dirs), tuple(peer.compile_flags), peer.needs_init,
                                link_flags=tuple(peer.link_flags), functions=tuple(peer.functions)))
    if not variants or variants[0].name != "pinocchio":
        raise SystemExit(f"{robot}: the Pinocchio reference could not be built: {skipped.get('pinocchio')}")
    return variants, skipped


def robot_variants(robot: str, functions: tuple[str, ...] = FUNCTIONS) -> tuple[list[Variant], dict[str, str]]:
    """Every variant of a robot with one of ``functions``, Pinocchio first (sources under
    ``build/kernels/<robot>``)."""
    out = BUILD / robot
    out.mkdir(parents=True, exist_ok=True)
    peers, skipped = peer_variants(robot, out, functions)
    variants = peers + our_variants(robot, ROBOTS[robot], out)
    frictionless = frictionless_variant(robot, out)
    if frictionless is not None:
        variants.append(frictionless)
    variants.append(libm_variant(robot, variants[-1], out))
    return variants, skipped


def python_reference(model, function: str, q, dq, x):
    """Pinocchio's Python API on one state: the n x 2n or n x 3n derivative block, flattened
    column-major (``pin.computeRNEADerivatives`` / ``pin.computeABADerivatives``)."""
    import numpy as np
    import pinocchio as pin

    data = model.createData()
    if function == "rnea_derivatives":
        dtau_dq, dtau_dv, _ = pin.computeRNEADerivatives(model, data, q, dq, x)
        blocks = [dtau_dq, dtau_dv]
    else:
        ddq_dq, ddq_dv, minv = pin.computeABADerivatives(model, data, q, dq, x)
        blocks = [ddq_dq, ddq_dv, minv]
    return np.hstack(blocks).flatten(order="F")


def verify_with_python(binary: Path, robot: str, variants: list[Variant], functions: tuple[str, ...]
                       ) -> dict[tuple[str, str], float]:
    """Each variant's derivative outputs on the driver's 1000 states (``bench dump``) against
    Pinocchio's Python API: max |err| / max(1, |ref|) per (variant, function)."""
    import numpy as np

    from benchmarks.peers.reference import reference_model

    model = reference_model(ROBOTS[robot])
    n = model.nv
    errors, references = {}, {}
    for function in functions:
        for v in variants:
            if function not in v.functions:
                continue
            text = subprocess.run([str(binary), "dump", v.name, function], capture_output=True, text=True,
                                  check=True).stdout
            rows = np.array([[float(x) for x in line.split()[1:]] for line in text.splitlines()])
            if rows.shape[1] != 3 * n + n * output_columns(function, n):
                raise SystemExit(f"{robot}: bench dump {v.name} {function}: {rows.shape[1]} columns")
            states, values = rows[:, :3 * n], rows[:, 3 * n:]
            if function not in references:
                references[function] = (states, np.array([
                    python_reference(model, function, s[:n], s[n:2 * n], s[2 * n:]) for s in states]))
            ref_states, ref = references[function]
            if not np.array_equal(states, ref_states):
                raise SystemExit(f"{robot}: bench dump {v.name} {function}: other states")
            errors[(v.name, function)] = float(np.max(np.abs(values - ref) / np.maximum(1.0, np.abs(ref))))
    return errors


def measure(robot: str, variants: list[Variant], skipped: dict[str, str], flags: str,
            extra: tuple[str, ...], repeats: int, count: bool,
            functions: tuple[str, ...] = FUNCTIONS) -> Result:
    """Build with one flag set, verify against Pinocchio (C++ in the binary; the derivatives
    also against its Python API), time, count instructions."""
    binary = build_binary(robot, variants, BUILD / flag_dir(flags) / robot, extra)
    result = Result(robot, load_description(ROBOTS[robot]).dof, flags, skipped=skipped)
    verify = subprocess.run([str(binary), "verify", *functions], capture_output=True, text=True)
    for line in verify.stdout.splitlines():
        _, name, function, err, _ = line.split()
        result.verify[(name, function)] = float(err)
    if verify.returncode != 0:
        raise SystemExit(f"{robot} ({flags}): a variant disagrees with Pinocchio:\n{verify.stdout}")
    derivatives = tuple(f for f in functions if f in DERIVATIVES)
    result.verify_python = verify_with_python(binary, robot, variants, derivatives)
    bad = {k: e for k, e in result.verify_python.items() if not e <= DERIVATIVE_TOLERANCE}
    if bad:
        raise SystemExit(f"{robot} ({flags}): disagrees with Pinocchio's Python API "
                         f"(> {DERIVATIVE_TOLERANCE:g}): {bad}")
    timing = subprocess.run([str(binary), "time", str(repeats), *functions], capture_output=True, text=True,
                            check=True)
    for line in timing.stdout.splitlines():
        _, name, function, median, low, high = line.split()
        result.time[(name, function)] = (float(median), float(low), float(high))
    if count and callgrind.available():
        # callgrind counts are deterministic whatever else runs: one per core at once
        # (the timing above ran alone)
        cells = [(v.name, function) for v in variants for function in functions if function in v.functions]
        with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
            counts = pool.map(lambda cell: callgrind.instructions_per_call(
                [str(binary), "count", *cell], "bench_loop", 1000), cells)
            result.instructions.update(zip(cells, counts))
    return result


def run_robot(robot: str, repeats: int, count: bool,
              flag_sets: dict[str, tuple[str, ...]] | None = None,
              functions: tuple[str, ...] = FUNCTIONS) -> list[Result]:
    """One ``Result`` per flag set (the variants generated once)."""
    variants, skipped = robot_variants(robot, functions)
    variants = [v for v in variants if set(v.functions) & set(functions)]
    sets = supported_flag_sets() if flag_sets is None else flag_sets
    return [measure(robot, variants, skipped, flags, extra, repeats, count, functions)
            for flags, extra in sets.items()]


def table(results: list[Result]) -> str:
    """Plain-text table: ns/call (median [min-max]), instructions/call, ratios to ours_fixed,
    errors against Pinocchio (C++ in the binary; Python API for the derivatives)."""
    lines = []
    for r in results:
        names = sorted({n for n, _ in r.time}, key=lambda n: (n != "pinocchio", n))
        lines.append(f"{r.robot} ({r.dof} DOF), {r.flags}: ns/call median [min-max] | instructions/call | "
                     "ratio variant/ours_fixed in instructions")
        for function in FUNCTIONS:
            for name in names:
                if (name, function) not in r.time:
                    continue
                med, low, high = r.time[(name, function)]
                ins = r.instructions.get((name, function))
                base = r.instructions.get(("ours_fixed", function))
                ratio = f"{ins / base:6.2f}x" if ins and base else "   -   "
                ins_text = f"{ins:9.0f}" if ins else "        -"
                err = r.verify.get((name, function))
                err_text = "reference" if err is None else f"max err {err:.1e}"
                if (name, function) in r.verify_python:
                    err_text += f", vs Python API {r.verify_python[(name, function)]:.1e}"
                lines.append(f"  {function:<16} {name:<14} {med:9.1f} [{low:8.1f}-{high:9.1f}] ns"
                             f" {ins_text} instr {ratio}  {err_text}")
        for name, reason in r.skipped.items():
            lines.append(f"  {name}: not measured: {reason}")
    return "\n".join(lines)


PEERS = ("pinocchio", "casadi", "casadi_3d", "symforce", "symforce_3d", "sympy")
COMPUTES = {
    "rnea": ("inverse dynamics", {"ours": "closed-form tau", "pinocchio": "RNEA", "casadi": "spatial RNEA",
                                  "symforce": "spatial RNEA", "casadi_3d": "3-D RNEA",
                                  "symforce_3d": "3-D RNEA", "sympy": "3-D RNEA"}),
    "crba": ("mass matrix", {"ours": "closed-form M", "pinocchio": "CRBA", "casadi": "CRBA",
                             "symforce": "CRBA", "casadi_3d": "CRBA", "symforce_3d": "CRBA",
                             "sympy": "CRBA"}),
    "aba": ("forward dynamics", {"ours": "closed-form M + bias, unrolled LDL^T with checks",
                                 "pinocchio": "ABA", "casadi": "spatial ABA", "symforce": "spatial ABA",
                                 "casadi_3d": "M + LDL^T", "symforce_3d": "M + LDL^T",
                                 "sympy": "M + LDL^T"}),
    "rnea_derivatives": ("inverse dynamics derivatives", {
        "ours": "closed-form d tau / d (q, dq), friction included", "pinocchio": "computeRNEADerivatives",
        "casadi": "AD jacobian of spatial RNEA", "casadi_3d": "AD jacobian of 3-D RNEA"}),
    "aba_derivatives": ("forward dynamics derivatives", {
        "ours": "-M^-1 d tau / d (q, dq) and M^-1, Cholesky with checks",
        "pinocchio": "computeABADerivatives", "casadi": "AD jacobian of spatial ABA",
        "casadi_3d": "AD jacobian of M + LDL^T"}),
}
"""What each variant computes, per function (the labels of the results table)."""


def _ours(r: Result) -> str:
    """Our specialised variant with the peers' semantics (no friction)."""
    return "ours_fixed_nf" if any(n == "ours_fixed_nf" for n, _ in r.time) else "ours_fixed"


def best_peer(r: Result, function: str) -> str | None:
    """The peer (any form, Pinocchio included) with the fewest instructions."""
    peers = {n: r.instructions[(n, function)] for n in PEERS if (n, function) in r.instructions}
    return min(peers, key=peers.get) if peers else None


def targets(results: list[Result]) -> str:
    """Markdown: per robot, function and flag set, instructions and ns side by side.

    ``ours`` specialised is ours_fixed_nf (same semantics as the peers) when
    the robot has friction, else ours_fixed; the best peer is the one with
    the fewest instructions over every peer and form; ratios are peer / ours.
    A second table lists every peer in both forms.
    """
    lines = ["| robot | function | flags | ours specialised: instr | ns | ours runtime p: instr | ns | "
             "best peer (computes) | instr | ns | peer/ours instr | peer/ours ns | "
             "ours with libm's sin, cos: instr | ns | peer/that instr | ns | Pinocchio: instr | ns |",
             "|---|---|---|--:|--:|--:|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|"]
    every = ["| robot | function | flags | " + " | ".join(PEERS) + " |",
             "|---|---|---|" + "--:|" * len(PEERS)]
    for r in results:
        ours = _ours(r)
        for function in FUNCTIONS:
            title, computes = COMPUTES[function]
            label = f"{title} (ours: {computes['ours']})" if function == "aba" else title
            if (ours, function) not in r.time:
                continue
            mine, ns = r.instructions.get((ours, function)), r.time[(ours, function)][0]
            best = best_peer(r, function)
            if not mine or best is None:
                continue
            runtime_i, runtime_ns = r.instructions[("ours", function)], r.time[("ours", function)][0]
            peer_i, peer_ns = r.instructions[(best, function)], r.time[(best, function)][0]
            pin_i, pin_ns = r.instructions[("pinocchio", function)], r.time[("pinocchio", function)][0]
            libm_i = r.instructions.get(("ours_libm", function), float("nan"))
            libm_ns = r.time.get(("ours_libm", function), (float("nan"),))[0]
            lines.append(f"| {r.robot} | {label} | `{r.flags}` | {mine:.0f} | {ns:.1f} | {runtime_i:.0f} | "
                         f"{runtime_ns:.1f} | {best} ({computes[best]}) | {peer_i:.0f} | {peer_ns:.1f} | "
                         f"{peer_i / mine:.2f} | {peer_ns / ns:.2f} | {libm_i:.0f} | {libm_ns:.1f} | "
                         f"{peer_i / libm_i:.2f} | {peer_ns / libm_ns:.2f} | {pin_i:.0f} | {pin_ns:.1f} |")
            cells = []
            for name in PEERS:
                if (name, function) in r.instructions:
                    cells.append(f"{r.instructions[(name, function)]:.0f} / {r.time[(name, function)][0]:.1f}")
                else:
                    cells.append("-")
            every.append(f"| {r.robot} | {title} | `{r.flags}` | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n\nEvery peer and form, instructions / ns per call:\n\n" + "\n".join(every)


def derivative_table(results: list[Result]) -> str:
    """Markdown: the derivative functions, ours (specialised without friction, specialised,
    runtime p) against CasADi (the better of its two forms, in instructions) and Pinocchio;
    ratios peer / ours specialised (ours_fixed_nf where the robot has friction)."""
    lines = ["| robot | function | flags | ours spec. nf: instr | ns | ours spec.: instr | ns | "
             "ours runtime p: instr | ns | CasADi AD (form): instr | ns | Pinocchio: instr | ns | "
             "Pinocchio/ours instr | ns | CasADi/ours instr | ns |",
             "|---|---|---|--:|--:|--:|--:|--:|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|"]
    for r in results:
        ours = _ours(r)
        for function in DERIVATIVES:
            if (ours, function) not in r.instructions:
                continue

            def cell(name: str) -> tuple[float, float]:
                return r.instructions.get((name, function), float("nan")), r.time[(name, function)][0]

            casadis = [n for n in ("casadi", "casadi_3d") if (n, function) in r.instructions]
            best = min(casadis, key=lambda n: r.instructions[(n, function)])
            (mi, mn), (fi, fn), (ri, rn) = cell(ours), cell("ours_fixed"), cell("ours")
            (ci, cn), (pi, pn) = cell(best), cell("pinocchio")
            form = "spatial" if best == "casadi" else "3-D"
            lines.append(f"| {r.robot} | {COMPUTES[function][0]} | `{r.flags}` | {mi:.0f} | {mn:.1f} | "
                         f"{fi:.0f} | {fn:.1f} | {ri:.0f} | {rn:.1f} | {ci:.0f} ({form}) | {cn:.1f} | "
                         f"{pi:.0f} | {pn:.1f} | {pi / mi:.2f} | {pn / mn:.2f} | {ci / mi:.2f} | {cn / mn:.2f} |")
    return "\n".join(lines)


def machine_line(flag_sets: dict[str, tuple[str, ...]]) -> str:
    """CPU, compilers and the flag sets measured."""
    from benchmarks.run_all import cpu, first_line

    sets = "; ".join(f"[{name}]" for name in flag_sets)
    missing = [name for name in FLAG_SETS if name not in flag_sets]
    note = f" (not supported by this CPU: {', '.join(missing)})" if missing else ""
    return (f"{cpu()}, {os.cpu_count()} cores; {first_line(['gcc', '--version'])}; "
            f"{first_line(['g++', '--version'])}; flag sets, C and C++ alike: {sets}{note}")


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", nargs="*", default=list(ROBOTS), choices=list(ROBOTS))
    parser.add_argument("--flags", nargs="*", choices=list(FLAG_SETS), default=None,
                        help="flag sets to measure (default: every one this CPU supports)")
    parser.add_argument("--functions", nargs="+", choices=list(FUNCTIONS), default=list(FUNCTIONS),
                        help="functions to measure (default all; e.g. rnea_derivatives aba_derivatives)")
    parser.add_argument("--repeats", type=int, default=31, help="interleaved timing rounds")
    parser.add_argument("--no-count", action="store_true", help="skip callgrind instruction counts")
    parser.add_argument("--json", type=Path, help="write the raw results here")
    parser.add_argument("--markdown", action="store_true", help="also print the results tables (markdown)")
    parser.add_argument("--quiet", action="store_true", help="no progress display on stderr")
    args = parser.parse_args(argv)
    if not 1 <= args.repeats <= 1000:
        parser.error("--repeats must be in 1..1000")
    supported = supported_flag_sets()
    flag_sets = supported if args.flags is None else {f: FLAG_SETS[f] for f in args.flags if f in supported}
    functions = tuple(f for f in FUNCTIONS if f in args.functions)
    if args.quiet:
        progress.set_quiet(True)
    results = [r for robot in progress.track(args.robots, "kernels", unit="robot")
               for r in run_robot(robot, args.repeats, not args.no_count, flag_sets, functions)]
    print(machine_line(flag_sets))
    print(table(results))
    if args.markdown:
        print()
        print(targets(results))
        if any(f in DERIVATIVES for f in functions):
            print()
            print(derivative_table(results))
    if args.json:
        args.json.write_text(json.dumps([
            {"robot": r.robot, "dof": r.dof, "flags": r.flags, "skipped": r.skipped,
             "verify": {f"{n}/{f}": e for (n, f), e in r.verify.items()},
             "verify_python": {f"{n}/{f}": e for (n, f), e in r.verify_python.items()},
             "time_ns": {f"{n}/{f}": t for (n, f), t in r.time.items()},
             "instructions": {f"{n}/{f}": i for (n, f), i in r.instructions.items()}}
            for r in results], indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
