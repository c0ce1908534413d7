"""The Python API's batch calls against Pinocchio from Python.

Forward dynamics at ``--states`` seeded states (10 000 by default), per
state, in wall nanoseconds (best of ``--repeat`` timed runs of the whole
batch):

* ``robogen batch``: ``Robot.forward_dynamics(q, dq, tau)`` on (N, n)
  arrays, one foreign call whose loop is in C (input checks in Python,
  the kernel's own finiteness and positive-definiteness checks in C);
* ``robogen loop``: the same method called once per state from Python;
* ``pinocchio.aba loop``: ``pin.aba`` called once per state from Python,
  the way RTB and Pinocchio users write it;
* ``pinocchio.abaInParallel``: Pinocchio's batched C++ (a ``ModelPool``,
  columns of (n, N) arrays), with 1 thread and with every core.

Before timing, our batch is checked against ``pin.aba`` at every state
(the robot file's friction taken off the torque, as the test oracle
builds the model: 1e-10 relative). Ratios are theirs / ours (above 1: we
are faster).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402

from generator import Robot  # noqa: E402
from tests.pinocchio_oracle import build_pinocchio_model, joint_coulomb, joint_viscous  # noqa: E402

ROBOTS = {"enp3dof": ROOT / "robots" / "enp3dof.yaml", "puma560": ROOT / "robots" / "puma560.yaml",
          "ur5": ROOT / "robots" / "ur5.yaml", "panda": ROOT / "benchmarks" / "robots" / "panda.yaml"}


def states(robot: Robot, count: int, seed: int = 7) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    n = robot.dof
    return rng.uniform(-np.pi, np.pi, (count, n)), rng.uniform(-2, 2, (count, n)), rng.uniform(-20, 20, (count, n))


def rigid_torque(path: Path, tau: np.ndarray, dq: np.ndarray) -> np.ndarray:
    """tau less the robot file's friction (the oracle's model has none)."""
    viscous = joint_viscous(path)
    coulomb = joint_coulomb(path)
    plus = np.array([c[0] for c in coulomb])
    minus = np.array([c[1] for c in coulomb])
    return tau - viscous * dq - np.where(dq > 0, plus, np.where(dq < 0, -minus, 0.0))


def best(function, repeat: int) -> float:
    """Best wall seconds of ``repeat`` runs of ``function``."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def measure(name: str, count: int, repeat: int) -> dict[str, float]:
    path = ROBOTS[name]
    robot = Robot.load(path)
    model = build_pinocchio_model(path)
    data = model.createData()
    q, dq, tau = states(robot, count)
    rigid = rigid_torque(path, tau, dq)
    ours = robot.forward_dynamics(q, dq, tau)
    worst = max(float(np.max(np.abs(ours[k] - pin.aba(model, data, q[k], dq[k], rigid[k]))))
                / max(1.0, float(np.max(np.abs(ours[k])))) for k in range(count))
    if worst > 1e-10:
        raise SystemExit(f"{name}: robogen and pin.aba differ by {worst:.2e}")
    cores = os.cpu_count() or 1
    pool = pin.ModelPool(model, cores)
    qt, dqt, taut = (np.asfortranarray(a.T) for a in (q, dq, rigid))
    out = np.zeros_like(qt)
    parallel = pin.abaInParallel(1, pool, qt, dqt, taut)
    if float(np.max(np.abs(parallel.T - ours))) > 1e-10 * max(1.0, float(np.max(np.abs(ours)))):
        raise SystemExit(f"{name}: pin.abaInParallel differs from robogen")
    loop_count = min(count, 2000)
    per = {
        "robogen batch": best(lambda: robot.forward_dynamics(q, dq, tau), repeat) / count,
        "robogen loop": best(lambda: [robot.forward_dynamics(q[k], dq[k], tau[k]) for k in range(loop_count)],
                             max(1, repeat // 3)) / loop_count,
        "pinocchio.aba loop": best(lambda: [pin.aba(model, data, q[k], dq[k], rigid[k]) for k in range(count)],
                                   max(1, repeat // 3)) / count,
        "pinocchio.abaInParallel 1 thread": best(lambda: pin.abaInParallel(1, pool, qt, dqt, taut, out),
                                                 repeat) / count,
        f"pinocchio.abaInParallel {cores} threads": best(lambda: pin.abaInParallel(cores, pool, qt, dqt, taut, out),
                                                         repeat) / count,
    }
    return {"dof": robot.dof, "verified": worst, **{k: v * 1e9 for k, v in per.items()}}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", nargs="+", default=["enp3dof", "puma560", "ur5"], choices=sorted(ROBOTS))
    parser.add_argument("--states", type=int, default=10_000)
    parser.add_argument("--repeat", type=int, default=9)
    parser.add_argument("--markdown", action="store_true", help="also print a markdown table")
    args = parser.parse_args(argv)
    results = {}
    for name in args.robots:
        results[name] = measure(name, args.states, args.repeat)
        row = results[name]
        print(f"{name} ({row['dof']} joints, {args.states} states; robogen = pin.aba within {row['verified']:.1e}):")
        for key, value in row.items():
            if key in ("dof", "verified"):
                continue
            ratio = value / row["robogen batch"]
            print(f"  {key:<34} {value:10.1f} ns/state   {ratio:7.1f} x robogen batch")
    if args.markdown:
        keys = [k for k in next(iter(results.values())) if k not in ("dof", "verified")]
        print()
        print("| robot | " + " | ".join(keys) + " | pin.aba loop / robogen batch |")
        print("|---|" + "--:|" * (len(keys) + 1))
        for name, row in results.items():
            cells = " | ".join(f"{row[k]:.0f}" for k in keys)
            print(f"| {name} | {cells} | {row['pinocchio.aba loop'] / row['robogen batch']:.1f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
