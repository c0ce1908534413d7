"""Run every benchmark, print it, and write ``benchmarks/RESULTS.md``.

``make bench`` calls this. Each benchmark is its own script (run it alone
for details); this one runs them in sequence in fresh processes, echoes
their output and collects it, with the machine, the compilers and the
package versions, into RESULTS.md.
"""

from __future__ import annotations

import argparse
import datetime
import importlib.metadata
import os
import platform
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BENCH = ROOT / "benchmarks"
sys.path.insert(0, str(ROOT))

from generator import progress  # noqa: E402

#: (title, script and arguments, what it measures)
SECTIONS = (
    ("Kernel speed against the peers", ["kernels.py", "--markdown"],
     "Inverse dynamics (RNEA), mass matrix (CRBA) and forward dynamics: one driver "
     "(`benchmarks/driver/bench.c`), 1000 seeded states, every variant verified against Pinocchio C++ (1e-10) "
     "first (and every peer against Pinocchio's Python API by `python -m benchmarks.peers.build`), 31 "
     "interleaved timing rounds (ns per call: median [min-max] in the text, median in the tables), callgrind "
     "instructions per call (deterministic). Two flag sets, each for every C and C++ file (driver, ours, "
     "peers): `-O3` and `-O3 -march=x86-64-v3 -ffp-contract=fast` (FMA for C and C++). "
     "`ours runtime p` reads the parameter vector from a non-const buffer defined in a separately compiled "
     "translation unit (nothing folded); `ours specialised` has the parameters folded in, generated from "
     "the robot file without friction where it has friction (`ours_fixed_nf`, the peers' semantics), else "
     "`ours_fixed`. Peers: Pinocchio C++ (header-only); CasADi C and SymForce C++, each traced from the "
     "spatial recursions (`casadi`, `symforce`: spatial RNEA, CRBA, spatial ABA) and from the 3-D link-frame "
     "Newton-Euler (`casadi_3d`, `symforce_3d`: 3-D RNEA, CRBA, and forward dynamics as CRBA M + 3-D RNEA "
     "bias + LDL^T solve, which needs fewer operations than their ABA and than M by RNEA columns); "
     "`sympy`: plain SymPy 3-D Newton-Euler with `sympy.cse` and SymPy's C printer. Forward dynamics "
     "computes different things: ours = closed-form M and bias, then an unrolled LDL^T (one division per "
     "joint, no square root) with finiteness and "
     "positive-definiteness checks; Pinocchio = ABA; casadi/symforce = spatial ABA; *_3d/sympy = M + "
     "LDL^T without checks. The best peer is the one with the fewest instructions over every peer and "
     "form; ratios are peer / ours (above 1: we are ahead)."),
    ("Generation pipeline and scaling", ["generation.py", "--robots", "puma560", "panda", "--chains", "2-10", "--timeout", "300",
                                         "--plot", "benchmarks/scaling.png", "--markdown"],
     "Derive (kinematics, Lagrange, Newton-Euler), check, emit (plan and render every file) and compile, "
     "each robot in a fresh process, cache off; peak memory is that process' maximum RSS; a robot with a "
     "stage past the time limit (`--timeout`, 300 s here) is stopped and marked exceeded. "
     "Plot: `benchmarks/scaling.png`."),
    ("Derivation (cache off): seconds per stage, peak memory", ["derivation.py"], ""),
    ("Simulation speed", ["harness_speed.py"], ""),
    ("Python API: batch forward dynamics against Pinocchio from Python",
     ["python_api.py", "--robots", "enp3dof", "puma560", "ur5", "panda", "--markdown"],
     "`Robot.forward_dynamics` on (N, n) arrays (the loop in C, a slice per core) and called per state, "
     "against `pin.aba` in a Python loop and `pin.abaInParallel` (Pinocchio's batched C++, 1 thread and "
     "every core), 10 000 seeded states, ns per state (best of 9 runs); our batch is checked against "
     "`pin.aba` at every state first (1e-10). Ours is the runtime-parameter kernel with its checks."),
    ("Bring your own robot: a URDF to C, cold", ["bring_your_own.py", "--markdown"],
     "Wall seconds of `import`, `regenerate` and two `eval`s of example-robot-data arms, each command a "
     "fresh process, the cache empty at the start."),
)


def versions() -> str:
    names = ("sympy", "numpy", "casadi", "pin", "symforce", "cmeel-eigen", "jinja2")
    found = []
    for name in names:
        try:
            found.append(f"{name} {importlib.metadata.version(name)}")
        except importlib.metadata.PackageNotFoundError:
            found.append(f"{name} (not installed)")
    return ", ".join(found)


def first_line(command: list[str]) -> str:
    try:
        return subprocess.run(command, capture_output=True, text=True, check=True).stdout.splitlines()[0]
    except (OSError, subprocess.CalledProcessError, IndexError):
        return f"{command[0]} (not found)"


def cpu() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.machine()


def run(arguments: list[str]) -> str:
    """Run one benchmark script, echoing its output; raise if it fails."""
    command = [sys.executable, str(BENCH / arguments[0]), *arguments[1:]]
    print(f"\n$ {' '.join(command[1:])}", flush=True)
    # the child's stdout is this pipe: it draws its progress (stderr) when ours would be drawn
    env = {**os.environ, progress.FORCE_ENV: "1" if progress.enabled() else "0"}
    process = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.PIPE, text=True, env=env)
    lines = []
    assert process.stdout is not None
    for line in process.stdout:
        print(line, end="", flush=True)
        lines.append(line)
    if process.wait() != 0:
        raise SystemExit(f"benchmark {arguments[0]} failed (exit {process.returncode})")
    return "".join(lines)


def split_markdown(output: str) -> tuple[str, str]:
    """Plain-text part and trailing markdown tables (lines starting with '|')."""
    lines = output.rstrip("\n").splitlines()
    text, tables = [], []
    for line in lines:
        (tables if line.startswith("|") or (tables and not line.strip()) else text).append(line)
    return "\n".join(text).rstrip(), "\n".join(tables).strip()


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reuse-generation", type=Path, metavar="JSON",
                        help="report this earlier `generation.py --json` run instead of measuring the "
                             "generation again (it takes about 20 minutes)")
    parser.add_argument("--quiet", action="store_true", help="no progress display (kernels.py's)")
    args = parser.parse_args(argv)
    progress.set_quiet(args.quiet)
    date = datetime.date.today().isoformat()
    header = [
        "# Benchmark results",
        "",
        f"Measured on {date} by `make bench` on this project's machine: {cpu()}, {os.cpu_count()} cores; "
        f"{first_line(['gcc', '--version'])}; {first_line(['g++', '--version'])}; {first_line(['valgrind', '--version'])}; "
        f"Python {platform.python_version()}; {versions()}. C/C++ is compiled with -O3 (the kernel "
        "benchmark also with -O3 -march=x86-64-v3 -ffp-contract=fast); never -march=native. Wall-clock "
        "numbers come from a small shared machine: read the ratios and the instruction counts "
        "(deterministic).",
    ]
    body = []
    for title, arguments, about in SECTIONS:
        if arguments[0] == "generation.py":
            arguments = [*arguments, "--json", "benchmarks/generation.json"]
            if args.reuse_generation:
                arguments = ["generation.py", "--robots", "--load", str(args.reuse_generation),
                             "--plot", "benchmarks/scaling.png", "--markdown"]
                about += f" (Reported from the recorded run `{args.reuse_generation.name}`.)"
        text, tables = split_markdown(run(arguments))
        body += ["", f"## {title}", ""]
        if about:
            body += [about, ""]
        if tables:
            body += [tables, ""]
        body += ["```", text, "```"]
    (BENCH / "RESULTS.md").write_text("\n".join(header + body) + "\n")
    print(f"\nwrote {BENCH / 'RESULTS.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
