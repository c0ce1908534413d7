"""Bring-your-own-robot benchmark: wall seconds of what a new user runs on a
URDF, from a cold start (an empty cache, a fresh process per command).

For each arm of example-robot-data (the UR5 to ``tool0``, the Franka Panda to
``panda_link8``), in a fresh temporary folder with ``ROBOGEN_CACHE`` pointing
to an empty folder:

    import        python -m generator import URDF --tip TIP --out arm.yaml
    regenerate    python -m generator regenerate arm.yaml --out generated
    eval first    python -m generator eval arm.yaml inverse_dynamics ...
                  (a cold model cache: derives what regenerate did not cache,
                  builds and compiles the model kernels)
    eval again    the same command (the compiled library is cached)

Each command is a subprocess timed with ``time.perf_counter`` (wall time,
Python start-up included, as the user sees it).

    python benchmarks/bring_your_own.py [--arms ur5 panda] [--markdown] [--json out.json]
"""

from __future__ import annotations

import argparse
import importlib.metadata
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: name: (file inside example-robot-data's robots/ folder, tip link)
ARMS = {
    "ur5": ("ur_description/urdf/ur5_robot.urdf", "tool0"),
    "panda": ("panda_description/urdf/panda.urdf", "panda_link8"),
}
STEPS = ("import", "regenerate", "eval first", "eval again")


def erd_file(relative: str) -> Path:
    dist = importlib.metadata.distribution("example-robot-data")
    return Path(dist.locate_file("cmeel.prefix/share/example-robot-data/robots/" + relative))


def _timed(command: list[str], cwd: Path, env: dict[str, str]) -> float:
    start = time.perf_counter()
    result = subprocess.run(command, cwd=cwd, env=env, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if result.returncode != 0:
        raise SystemExit(f"{' '.join(command)} failed:\n{result.stderr}")
    return elapsed


def measure(name: str) -> dict[str, float]:
    relative, tip = ARMS[name]
    python = [sys.executable, "-m", "generator"]
    with tempfile.TemporaryDirectory(prefix=f"robogen-byo-{name}-") as tmp:
        folder = Path(tmp)
        env = dict(os.environ, ROBOGEN_CACHE=str(folder / "cache"), PYTHONPATH=str(ROOT))
        robot = folder / f"{name}.yaml"
        times = {"import": _timed([*python, "import", str(erd_file(relative)), "--tip", tip, "--name", name,
                                   "--out", str(robot)], folder, env)}
        times["regenerate"] = _timed([*python, "regenerate", str(robot), "--out", str(folder / "generated")],
                                     folder, env)
        dof = robot.read_text().count("\n  - name: ")
        state = ",".join(["0.1"] * dof)
        command = [*python, "eval", str(robot), "inverse_dynamics", f"--q={state}", f"--dq={state}",
                   f"--ddq={state}"]
        times["eval first"] = _timed(command, folder, env)
        times["eval again"] = _timed(command, folder, env)
    return times


def table(results: dict[str, dict[str, float]], markdown: bool) -> str:
    header = ["arm", *STEPS, "import + regenerate"]
    rows = [[name, *(f"{t[s]:.1f}" for s in STEPS), f"{t['import'] + t['regenerate']:.1f}"]
            for name, t in results.items()]
    if markdown:
        lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in rows])
    widths = [max(len(str(c)) for c in col) for col in zip(header, *rows)]
    return "\n".join("  ".join(str(c).rjust(w) for c, w in zip(r, widths)) for r in [header, *rows])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--arms", nargs="*", default=list(ARMS), choices=list(ARMS))
    parser.add_argument("--markdown", action="store_true")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    results = {name: measure(name) for name in args.arms}
    print("wall seconds, cold cache, one process per command")
    print(table(results, args.markdown))
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
