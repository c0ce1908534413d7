"""Generation-pipeline benchmark: seconds per stage, peak memory, operation
counts and instructions per call, per robot, with the derivation cache off.

Stages, each timed on its own (``total`` is their sum):

    kinematics    load the robot file, derive frames and Jacobians
    lagrange      the Lagrange (trace form) equations of motion
    newton_euler  the recursive Newton-Euler equations of motion
    checks        every model check (``check_model``, 50 seeded states)
    emit          plan and render every file as ``render_robot`` does (model
                  kernels, the specialised variant, blocks, S-functions,
                  harness binding, manifest), nothing written to generated/
    compile       gcc -std=c99 -O2 -c of every emitted model .c and the
                  blocks .c (written to a temporary folder), one gcc per
                  file on every core as ``make -j`` would (each file's own
                  seconds are in the JSON's ``compile_files``)

Every robot runs in a fresh Python process, so its peak resident memory
(``ru_maxrss`` of that process; gcc's, by GNU time, is reported apart) is its own. A stage
that runs longer than ``--timeout`` seconds stops that robot: the stage is
recorded as exceeded and the robot's later stages are not run.

Operation counts per kernel come from the model plan
(``ModelPlan.kernel(name).plan.operations.total``; the Lagrange form of
inverse dynamics from ``lagrange_inverse_dynamics_ops``). With valgrind,
instructions per call of the emitted ``inverse_dynamics``, ``mass_matrix``
and ``forward_dynamics`` are counted by callgrind: a small C driver
(compiled -O2 against the emitted model .c) calls each kernel ``--calls``
times on varied states inside one loop function, and only that function
is counted (``benchmarks/callgrind.py``).

    python benchmarks/generation.py [--robots puma560 panda] [--chains 2-10]
        [--timeout 300] [--calls 500] [--no-callgrind] [--plot benchmarks/scaling.png]
        [--markdown] [--json build/generation.json] [--load earlier.json]

Robots are names of ``robots/*.yaml`` or ``benchmarks/robots/*.yaml``, or
paths; ``--chains`` adds the synthetic arms of ``benchmarks/chains.py``
(written to ``build/chains/``). ``--robots`` with no name measures none.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(HERE))

STAGES = ("kinematics", "lagrange", "newton_euler", "checks", "emit", "compile")
#: Kernels whose operation counts the tables show (all are in the JSON).
MAIN_KERNELS = ("inverse_dynamics", "inverse_dynamics_lagrange", "mass_matrix", "bias",
                "coriolis_matrix", "gravity", "jacobian")
#: Kernels whose instructions per call callgrind counts.
CALLGRIND_KERNELS = ("inverse_dynamics", "mass_matrix", "forward_dynamics")
CFLAGS = ["-std=c99", "-O2"]


def resolve_robot(name: str) -> Path:
    """A robot name (robots/, benchmarks/robots/) or a path to its file."""
    path = Path(name)
    if path.suffix in (".yaml", ".yml") and path.is_file():
        return path.resolve()
    for folder in (ROOT / "robots", HERE / "robots"):
        candidate = folder / f"{name}.yaml"
        if candidate.is_file():
            return candidate
    raise SystemExit(f"error: no robot file for {name!r} (robots/, benchmarks/robots/ or a path)")


# ------------------------------------------------------------------ worker


class _Progress:
    """Events of the worker, one JSON object a line (read by the parent)."""

    def __init__(self, path: Path) -> None:
        self.handle = path.open("a", buffering=1)

    def __call__(self, **event: object) -> None:
        self.handle.write(json.dumps(event) + "\n")
        self.handle.flush()


def _render_with(path: Path, model, checked):
    """``render_robot(path)`` with the derivation and the checks already
    done: the pipeline's own planning and rendering, timed apart. Returns
    (files, the runtime model plan, {"plan": wall seconds in plan_variants (both
    variants, at once on two cores), "blocks": seconds in plan_blocks (controller gains)})."""
    import generator.emit.pipeline as pipeline

    for name in ("derive_model", "check_model", "plan_variants", "render_robot"):
        if not hasattr(pipeline, name):
            raise RuntimeError(f"generator.emit.pipeline has no {name}: update benchmarks/generation.py")
    saved = {name: getattr(pipeline, name) for name in ("derive_model", "check_model", "plan_variants",
                                                        "plan_blocks")
             if hasattr(pipeline, name)}
    plans: list[tuple[dict, object]] = []
    seconds = {"plan": 0.0, "blocks": 0.0}

    def timed(label, fn, keep=None):
        def wrapper(*args, **kwargs):
            start = time.perf_counter()
            value = fn(*args, **kwargs)
            seconds[label] += time.perf_counter() - start
            if keep is not None:
                keep.append((kwargs, value))
            return value
        return wrapper

    pipeline.derive_model = lambda desc, **kwargs: model
    pipeline.check_model = lambda derived, **kwargs: checked
    pipeline.plan_variants = timed("plan", saved["plan_variants"], plans)
    if "plan_blocks" in saved:
        pipeline.plan_blocks = timed("blocks", saved["plan_blocks"])
    try:
        _, files = pipeline.render_robot(path)
    finally:
        for name, value in saved.items():
            setattr(pipeline, name, value)
    runtime = plans[0][1][0]  # plan_variants returns (runtime, specialised)
    return files, runtime, seconds


def _driver_source(robot: str, calls: int) -> str:
    """C driver: one loop function per kernel, ``calls`` calls on varied states."""
    upper = robot.upper()
    loops = {
        "inverse_dynamics": (f"double out[{upper}_NQ];",
                             f"{robot}_inverse_dynamics(qs[k], dqs[k], us[k], params, out); acc += out[0];"),
        "mass_matrix": (f"double out[{upper}_NQ * {upper}_NQ];",
                        f"{robot}_mass_matrix(qs[k], params, out); acc += out[0];"),
        "forward_dynamics": (f"double out[{upper}_NQ];",
                             f"acc += {robot}_forward_dynamics(qs[k], dqs[k], us[k], params, out) + out[0];"),
    }
    parts = [
        "/* generated by benchmarks/generation.py: callgrind driver */",
        "#include <stdio.h>", "#include <string.h>", f'#include "{robot}_model.h"', "",
        f"#define CALLS {calls}",
        f"static double qs[CALLS][{upper}_NQ], dqs[CALLS][{upper}_NQ], us[CALLS][{upper}_NQ];",
        f"static double params[{upper}_NP];",
        "static volatile double sink;", "",
        "static double uniform(unsigned long long *s, double lo, double hi) {",
        "    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;",
        "    return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;",
        "}", "",
    ]
    for name, (decl, body) in loops.items():
        parts += [
            f"__attribute__((noinline)) void loop_{name}(void) {{",
            f"    {decl}",
            "    double acc = 0.0;",
            "    for (int k = 0; k < CALLS; ++k) {",
            f"        {body}",
            "    }",
            "    sink = acc;",
            "}", "",
        ]
    parts += [
        "int main(int argc, char **argv) {",
        "    unsigned long long s = 20261213ULL;",
        "    for (int k = 0; k < CALLS; ++k)",
        f"        for (int i = 0; i < {upper}_NQ; ++i) {{",
        "            qs[k][i] = uniform(&s, -3.0, 3.0);",
        "            dqs[k][i] = uniform(&s, -2.0, 2.0);",
        "            us[k][i] = uniform(&s, -3.0, 3.0);",
        "        }",
        f"    memcpy(params, {robot}_default_params, sizeof params);",
        "    if (argc < 2) return 2;",
    ]
    for name in loops:
        parts.append(f'    if (!strcmp(argv[1], "{name}")) loop_{name}();')
    parts += ['    printf("%g\\n", sink);', "    return 0;", "}", ""]
    return "\n".join(parts)


def _callgrind(robot: str, folder: Path, model_object: Path, calls: int) -> dict[str, float]:
    import callgrind

    driver = folder / "driver.c"
    driver.write_text(_driver_source(robot, calls))
    exe = folder / "driver"
    subprocess.run(["gcc", *CFLAGS, "-I", str(folder), str(driver), str(model_object), "-o", str(exe), "-lm"],
                   check=True, capture_output=True)
    return {name: callgrind.instructions_per_call([str(exe), name], f"loop_{name}", calls)
            for name in CALLGRIND_KERNELS}


def run_worker(path: Path, progress_file: Path, workdir: Path, calls: int, use_callgrind: bool) -> int:
    os.environ["ROBOGEN_CACHE"] = "off"
    from generator.verify.checks import check_model
    from generator.describe import load_description
    from generator.derive.dynamics.lagrange import derive_lagrange
    from generator.derive.dynamics.newton_euler import derive_newton_euler
    from generator.derive.kinematics import derive_kinematics
    from generator.derive.model import RobotModel

    emit = _Progress(progress_file)
    seconds: dict[str, float] = {}

    def stage(name: str, fn):
        emit(event="start", stage=name)
        start = time.perf_counter()
        value = fn()
        seconds[name] = time.perf_counter() - start
        emit(event="done", stage=name, seconds=seconds[name])
        return value

    desc = None

    def kinematics():
        nonlocal desc
        desc = load_description(path)
        emit(event="meta", robot=desc.name, dof=desc.dof)
        return derive_kinematics(desc)

    kin = stage("kinematics", kinematics)
    lag = stage("lagrange", lambda: derive_lagrange(desc, kin))
    ne = stage("newton_euler", lambda: derive_newton_euler(desc, kin))
    model = RobotModel(desc, kin, lag, ne)
    checked = stage("checks", lambda: check_model(model, samples=50))
    files, plan, parts = stage("emit", lambda: _render_with(path, model, checked))

    folder = workdir / desc.name
    folder.mkdir(parents=True, exist_ok=True)
    for f in files:
        (folder / f.name).write_text(f.text)
    sources = sorted(f.name for f in files if f.name.endswith(("_model.c", "_blocks.c")))
    compile_seconds: dict[str, float] = {}

    gcc_peaks: list[float] = []
    # gcc's own peak memory, measured by GNU time (a child forked from this
    # process would report this process' memory as its own before exec)
    gnu_time = Path("/usr/bin/time").is_file()

    def compile_one(name: str) -> None:
        start = time.perf_counter()
        rss = f"{name}.maxrss"  # one file per gcc: they run at once
        measure = ["/usr/bin/time", "-f", "%M", "-o", rss] if gnu_time else []
        subprocess.run([*measure, "gcc", *CFLAGS, "-c", name, "-o", name[:-2] + ".o"], cwd=folder,
                       check=True, capture_output=True)
        compile_seconds[name] = time.perf_counter() - start
        if gnu_time:
            gcc_peaks.append(float((folder / rss).read_text().split()[-1]) / 1024.0)

    def compile_all():
        from concurrent.futures import ThreadPoolExecutor

        from generator.machine import usable_cores

        # one gcc per file on every core, as `make -j` builds them (the stage's time is the wall
        # time of all; each file's own time is in compile_files)
        with ThreadPoolExecutor(max_workers=usable_cores()) as pool:
            list(pool.map(compile_one, sources))

    stage("compile", compile_all)
    gcc_peak = max(gcc_peaks) if gcc_peaks else None
    ops = {k.name: k.plan.operations.total for k in plan.kernels if k.plan is not None}
    ops["inverse_dynamics_lagrange"] = plan.lagrange_inverse_dynamics_ops
    model_c = folder / f"{desc.name}_model.c"
    result = {
        "robot": desc.name, "dof": desc.dof, "seconds": seconds, "plan_seconds": parts["plan"],
        "blocks_seconds": parts["blocks"],
        "compile_files": compile_seconds, "model_c_bytes": model_c.stat().st_size,
        "peak_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0, "gcc_peak_mib": gcc_peak,
        "operations": ops, "checks": [r.name for r in checked.report.results],
    }
    emit(event="result", result=result)
    if use_callgrind:
        emit(event="start", stage="callgrind")
        start = time.perf_counter()
        result["instructions"] = _callgrind(desc.name, folder, folder / f"{desc.name}_model.o", calls)
        emit(event="done", stage="callgrind", seconds=time.perf_counter() - start)
        emit(event="result", result=result)
    return 0


# ------------------------------------------------------------------ parent


def measure(path: Path, *, timeout: float, calls: int, use_callgrind: bool) -> dict:
    """Run one robot in a fresh process; stop it if a stage exceeds ``timeout``."""
    with tempfile.TemporaryDirectory(prefix="robogen-generation-") as tmp:
        progress = Path(tmp) / "progress.jsonl"
        progress.touch()
        env = dict(os.environ, ROBOGEN_CACHE="off", PYTHONHASHSEED="0")
        command = [sys.executable, str(Path(__file__).resolve()), "--worker", str(path),
                   "--progress", str(progress), "--workdir", tmp, "--calls", str(calls)]
        if not use_callgrind:
            command.append("--no-callgrind")
        wall = time.perf_counter()
        stderr_file = Path(tmp) / "stderr.txt"
        with stderr_file.open("w") as stderr_handle:
            proc = subprocess.Popen(command, env=env, stdout=subprocess.DEVNULL, stderr=stderr_handle)
        result: dict = {"robot": path.stem, "seconds": {}}
        state = {"current": None, "started": time.perf_counter(), "offset": 0}

        def read_events(complete_only: bool = True) -> None:
            with progress.open() as handle:
                handle.seek(state["offset"])
                for line in handle:
                    if complete_only and not line.endswith("\n"):
                        break
                    state["offset"] += len(line)
                    event = json.loads(line)
                    if event["event"] == "start":
                        state["current"], state["started"] = event["stage"], time.perf_counter()
                    elif event["event"] == "done":
                        state["current"] = None
                        if event["stage"] in STAGES:
                            result["seconds"][event["stage"]] = event["seconds"]
                    elif event["event"] == "meta":
                        result.update(robot=event["robot"], dof=event["dof"])
                    elif event["event"] == "result":
                        result.update(event["result"])

        exceeded, status, usage = None, None, None
        while status is None:
            time.sleep(0.2)
            pid, wait_status, wait_usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                status, usage = wait_status, wait_usage
            read_events()
            if status is None and state["current"] is not None and time.perf_counter() - state["started"] > timeout:
                exceeded = state["current"]
                proc.kill()  # our own child
                _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        read_events(complete_only=False)
        stderr = stderr_file.read_text()
        result["wall_seconds"] = time.perf_counter() - wall
        if exceeded:
            result["exceeded"] = {"stage": exceeded, "after_seconds": timeout}
            # the stopped process' own peak (no gcc had run yet, or its peak is included)
            result.setdefault("peak_mib", usage.ru_maxrss / 1024.0)
        elif proc.returncode != 0:
            result["error"] = stderr.strip().splitlines()[-1] if stderr.strip() else f"exit {proc.returncode}"
        if set(STAGES) <= set(result["seconds"]):
            result["seconds"]["total"] = sum(result["seconds"][s] for s in STAGES)
        return result


# ------------------------------------------------------------------ reports


def _fmt(value: float | None, digits: int = 2) -> str:
    return "" if value is None else f"{value:.{digits}f}"


def stage_cell(result: dict, stage: str) -> str:
    seconds = result.get("seconds", {})
    if stage in seconds:
        return _fmt(seconds[stage])
    exceeded = result.get("exceeded")
    if exceeded and exceeded["stage"] == stage:
        return f"> {exceeded['after_seconds']:.0f}"
    return "-"


def text_table(results: list[dict]) -> str:
    head = (f"{'robot':<10} {'dof':>3} {'kinem.':>7} {'lagr.':>7} {'n-e':>7} {'checks':>7} {'emit':>7} "
            f"{'(plan)':>7} {'(gains)':>7} {'compile':>7} {'total s':>8} {'peak MiB':>8} {'gcc MiB':>8}")
    lines = [head]
    for r in results:
        cells = [stage_cell(r, s) for s in STAGES]
        lines.append(f"{r['robot']:<10} {r.get('dof', ''):>3} " + " ".join(f"{c:>7}" for c in cells[:5])
                     + f" {_fmt(r.get('plan_seconds')):>7} {_fmt(r.get('blocks_seconds')):>7} {cells[5]:>7} "
                     f"{stage_cell(r, 'total'):>8} "
                     f"{_fmt(r.get('peak_mib'), 0):>8} {_fmt(r.get('gcc_peak_mib'), 0):>8}"
                     + (f"  {r['error']}" if r.get("error") else ""))
    lines.append("")
    lines.append(f"{'robot':<10} {'dof':>3} " + " ".join(f"{k[:12]:>12}" for k in MAIN_KERNELS)
                 + "   instructions/call: " + " ".join(f"{k[:12]:>12}" for k in CALLGRIND_KERNELS))
    for r in results:
        ops = r.get("operations", {})
        ins = r.get("instructions", {})
        lines.append(f"{r['robot']:<10} {r.get('dof', ''):>3} "
                     + " ".join(f"{ops.get(k, ''):>12}" for k in MAIN_KERNELS) + "                      "
                     + " ".join(f"{_fmt(ins.get(k), 0):>12}" for k in CALLGRIND_KERNELS))
    return "\n".join(lines)


def markdown(results: list[dict]) -> str:
    lines = [
        "| robot | dof | kinematics | lagrange | newton-euler | checks | emit | (plan) | (gains) | compile "
        "| total s | peak MiB | gcc MiB |",
        "|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|",
    ]
    for r in results:
        lines.append(f"| {r['robot']} | {r.get('dof', '')} | {stage_cell(r, 'kinematics')} | "
                     f"{stage_cell(r, 'lagrange')} | {stage_cell(r, 'newton_euler')} | {stage_cell(r, 'checks')} | "
                     f"{stage_cell(r, 'emit')} | {_fmt(r.get('plan_seconds')) or '-'} | "
                     f"{_fmt(r.get('blocks_seconds')) or '-'} | {stage_cell(r, 'compile')} | "
                     f"{stage_cell(r, 'total')} | {_fmt(r.get('peak_mib'), 0) or '-'} | "
                     f"{_fmt(r.get('gcc_peak_mib'), 0) or '-'} |")
    lines += [
        "",
        "| robot | dof | " + " | ".join(k.replace("_", " ") for k in MAIN_KERNELS)
        + " | instr./call: " + " | ".join(k.replace("_", " ") for k in CALLGRIND_KERNELS) + " |",
        "|---|--:|" + "--:|" * (len(MAIN_KERNELS) + len(CALLGRIND_KERNELS)),
    ]
    for r in results:
        ops, ins = r.get("operations", {}), r.get("instructions", {})
        lines.append(f"| {r['robot']} | {r.get('dof', '')} | "
                     + " | ".join(str(ops.get(k, "-")) for k in MAIN_KERNELS) + " | "
                     + " | ".join(_fmt(ins.get(k), 0) or "-" for k in CALLGRIND_KERNELS) + " |")
    return "\n".join(lines)


def plot(results: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    chains = sorted((r for r in results if r["robot"].startswith("chain") and "dof" in r), key=lambda r: r["dof"])
    named = [r for r in results if not r["robot"].startswith("chain") and "dof" in r]
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.8))
    ax = axes[0]
    dofs = [r["dof"] for r in chains]
    bottom = [0.0] * len(chains)
    parts = {
        "kinematics": lambda r: r["seconds"].get("kinematics", 0.0),
        "lagrange": lambda r: r["seconds"].get("lagrange", 0.0),
        "newton-euler": lambda r: r["seconds"].get("newton_euler", 0.0),
        "checks": lambda r: r["seconds"].get("checks", 0.0),
        "emit: plan kernels": lambda r: r.get("plan_seconds", 0.0),
        "emit: blocks (gains)": lambda r: r.get("blocks_seconds", 0.0),
        "emit: rest (render)": lambda r: (r["seconds"].get("emit", 0.0) - r.get("plan_seconds", 0.0)
                                          - r.get("blocks_seconds", 0.0)),
        "compile (gcc -O2)": lambda r: r["seconds"].get("compile", 0.0),
    }
    for label, part in parts.items():
        heights = [part(r) for r in chains]
        ax.bar(dofs, heights, bottom=bottom, label=label)
        bottom = [b + h for b, h in zip(bottom, heights)]
    stopped = [r for r in chains if r.get("exceeded")]
    for k, r in enumerate(stopped):
        base = bottom[dofs.index(r["dof"])]
        limit = r["exceeded"]["after_seconds"]
        ax.bar([r["dof"]], [limit], bottom=[base], facecolor="none", edgecolor="0.3", hatch="//",
               label="stopped at the stage limit" if k == 0 else None)
        ax.annotate(f"{r['exceeded']['stage']}\n> {limit:.0f} s", (r["dof"], base + limit), ha="center",
                    va="bottom", fontsize=7)
    for r in named:
        if "total" in r["seconds"]:
            ax.plot(r["dof"], r["seconds"]["total"], "k*", markersize=10)
            ax.annotate(r["robot"], (r["dof"], r["seconds"]["total"]), textcoords="offset points",
                        xytext=(6, 0), fontsize=8)
    ax.set_xlabel("DOF (synthetic chains; * named robots, total)")
    ax.set_ylabel("seconds (cache off)")
    ax.set_title("generation time per stage")
    ax.legend(fontsize=7)
    ax = axes[1]
    for kernel in MAIN_KERNELS:
        points = [(r["dof"], r["operations"][kernel]) for r in chains if kernel in r.get("operations", {})]
        if points:
            ax.plot(*zip(*points), "o-", label=kernel.replace("_", " "))
    ax.set_yscale("log")
    ax.set_xlabel("DOF")
    ax.set_ylabel("floating-point operations")
    ax.set_title("operations per kernel (emitted C)")
    ax.legend(fontsize=7)
    ax = axes[2]
    for kernel in CALLGRIND_KERNELS:
        points = [(r["dof"], r["instructions"][kernel]) for r in chains if kernel in r.get("instructions", {})]
        if points:
            ax.plot(*zip(*points), "o-", label=kernel.replace("_", " "))
    ax.set_yscale("log")
    ax.set_xlabel("DOF")
    ax.set_ylabel("instructions per call (callgrind, gcc -O2)")
    ax.set_title("instructions per call")
    ax.legend(fontsize=7)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", nargs="*", default=["puma560", "panda"])
    parser.add_argument("--chains", default="", help="synthetic chain DOFs, e.g. 2-10 (default none)")
    parser.add_argument("--chain-dir", type=Path, default=ROOT / "build" / "chains")
    parser.add_argument("--timeout", type=float, default=300.0, help="seconds a stage may take (default 300)")
    parser.add_argument("--calls", type=int, default=500, help="kernel calls per callgrind loop")
    parser.add_argument("--no-callgrind", action="store_true")
    parser.add_argument("--plot", type=Path)
    parser.add_argument("--markdown", action="store_true", help="also print the tables as markdown")
    parser.add_argument("--json", type=Path, help="write the raw results here")
    parser.add_argument("--load", type=Path, action="append", default=[],
                        help="add the results of an earlier --json run (repeatable) instead of measuring them")
    parser.add_argument("--worker", type=Path, help=argparse.SUPPRESS)
    parser.add_argument("--progress", type=Path, help=argparse.SUPPRESS)
    parser.add_argument("--workdir", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    use_callgrind = not args.no_callgrind and shutil.which("valgrind") is not None
    if args.worker:
        return run_worker(args.worker, args.progress, args.workdir, args.calls, use_callgrind)

    from chains import parse_range, write_chain

    paths = [resolve_robot(name) for name in args.robots]
    paths += [write_chain(n, args.chain_dir) for n in parse_range(args.chains)] if args.chains else []
    start = time.perf_counter()
    results = [r for saved in args.load for r in json.loads(saved.read_text())]
    for path in paths:
        result = measure(path, timeout=args.timeout, calls=args.calls, use_callgrind=use_callgrind)
        results.append(result)
        total = result["seconds"].get("total")
        status = (f"exceeded in {result['exceeded']['stage']}" if result.get("exceeded")
                  else result.get("error") or f"total {total:.1f} s")
        print(f"  {result['robot']}: {status} (wall {result['wall_seconds']:.1f} s)", file=sys.stderr, flush=True)
    elapsed = time.perf_counter() - start
    print(f"generation pipeline, cache off, gcc {' '.join(CFLAGS)} ({os.cpu_count()} cores); "
          f"benchmark wall time {elapsed:.0f} s")
    print(text_table(results))
    if args.markdown:
        print()
        print(markdown(results))
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(results, indent=2) + "\n")
    if args.plot:
        plot(results, args.plot)
        print(f"plot: {args.plot}")
    return 1 if any(r.get("error") for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())
