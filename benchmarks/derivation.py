"""Derivation-time benchmark: seconds to derive kinematics, both dynamic
formulations and to run every model check, per robot, with the cache off.

Run with ``make bench`` (or ``python benchmarks/derivation.py [ROBOT ...]``).
Peak memory is the process' maximum resident set size after each robot.
"""

from __future__ import annotations

import os
import resource
import sys
import time
from pathlib import Path

os.environ["ROBOGEN_CACHE"] = "off"

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from generator.verify.checks import run_checks  # noqa: E402
from generator.describe import load_description  # noqa: E402
from generator.derive.dynamics.lagrange import derive_lagrange  # noqa: E402
from generator.derive.dynamics.newton_euler import derive_newton_euler  # noqa: E402
from generator.derive.kinematics import derive_kinematics  # noqa: E402
from generator.derive.model import RobotModel  # noqa: E402


def bench(name: str) -> dict[str, float]:
    desc = load_description(ROOT / "robots" / f"{name}.yaml")
    times: dict[str, float] = {}
    start = time.perf_counter()
    kin = derive_kinematics(desc)
    times["kinematics"] = time.perf_counter() - start
    start = time.perf_counter()
    lag = derive_lagrange(desc, kin)
    times["lagrange"] = time.perf_counter() - start
    start = time.perf_counter()
    ne = derive_newton_euler(desc, kin)
    times["newton_euler"] = time.perf_counter() - start
    start = time.perf_counter()
    report = run_checks(RobotModel(desc, kin, lag, ne))
    times["checks"] = time.perf_counter() - start
    times["total"] = sum(times.values())
    times["passed"] = float(report.passed)
    times["peak_mib"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    return times


def main(names: list[str]) -> int:
    names = names or ["planar2r", "enp3dof", "scara", "puma560"]
    print(f"{'robot':<10} {'dof':>3} {'kinematics':>10} {'lagrange':>9} {'newton-e.':>9} "
          f"{'checks':>7} {'total s':>8} {'peak MiB':>9}  checks")
    for name in names:
        t = bench(name)
        dof = load_description(ROOT / "robots" / f"{name}.yaml").dof
        print(f"{name:<10} {dof:>3} {t['kinematics']:>10.2f} {t['lagrange']:>9.2f} {t['newton_euler']:>9.2f} "
              f"{t['checks']:>7.2f} {t['total']:>8.2f} {t['peak_mib']:>9.0f}  {'pass' if t['passed'] else 'FAIL'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
