"""Simulation speed: the C harness against the same model integrated in a
NumPy loop and by SciPy, measured in the same run, and the whole thesis
scenario set against real time.

Run with ``make bench``. Timings are wall-clock seconds on this machine;
the ratios are what to read (the machine is small and noisy).
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

from generator.describe import load_description  # noqa: E402
from generator.derive.model import NumericModel, derive_model  # noqa: E402
from generator.simulate.runner import run_scenario  # noqa: E402
from generator.simulate.scenario import load_scenario  # noqa: E402

SCENARIO = ROOT / "scenarios" / "thesis" / "pid_long_free.yaml"


Q0 = np.array([0.8816353119, -0.7627530318, 1.4144029123])  # IK of the scenario's start


def python_model():
    """The thesis arm's lambdified model and the scenario's PID gains."""
    numeric = NumericModel(derive_model(load_description(ROOT / "robots" / "enp3dof.yaml")))
    gains = load_scenario(SCENARIO).notes["gains"]
    return numeric, tuple(np.array(gains[k]) for k in ("kp", "ki", "kd"))


def numpy_loop(steps: int, dt: float) -> float:
    """ode1 with the lambdified model and the same PID law, in Python."""
    numeric, (kp, ki, kd) = python_model()
    q = Q0.copy()
    dq = np.zeros(3)
    integral = np.zeros(3)
    target = q + 0.1
    start = time.perf_counter()
    for _ in range(steps):
        e = target - q
        integral += e * dt
        tau = kp * e + ki * integral - kd * dq
        ddq = numeric.evaluate("forward_dynamics", q=q, dq=dq, tau=tau).ravel()
        q, dq = q + dt * dq, dq + dt * ddq
    return time.perf_counter() - start


def scipy_run(duration: float) -> float:
    numeric, (kp, ki, kd) = python_model()
    q0 = Q0
    target = q0 + 0.1

    def rhs(_t, x):
        q, dq, integral = x[:3], x[3:6], x[6:]
        e = target - q
        tau = kp * e + ki * integral - kd * dq
        ddq = numeric.evaluate("forward_dynamics", q=q, dq=dq, tau=tau).ravel()
        return np.concatenate([dq, ddq, e])

    start = time.perf_counter()
    solve_ivp(rhs, (0.0, duration), np.concatenate([q0, np.zeros(6)]), method="RK45", rtol=1e-8, atol=1e-10)
    return time.perf_counter() - start


def main() -> int:
    out = ROOT / "build" / "bench"
    scenario = load_scenario(SCENARIO)
    result = run_scenario(scenario, out / scenario.name, plots=False)
    harness_rate = result.summary["steps_per_second"]
    steps = 2000
    numpy_rate = steps / numpy_loop(steps, scenario.step)
    scipy_wall = scipy_run(0.5) / 0.5
    print("simulation speed, thesis arm, PID, ode1 at 0.1 ms:")
    print(f"  C harness (with logging every 10 steps): {harness_rate:12.4g} steps/s")
    print(f"  NumPy loop, lambdified model:            {numpy_rate:12.4g} steps/s  ratio C/NumPy {harness_rate / numpy_rate:8.1f}x")
    harness_wall_per_s = result.summary["wall_s"] / result.summary["simulated_s"]
    print(f"  SciPy solve_ivp RK45 (rtol 1e-8):        {scipy_wall:12.4g} wall s per simulated s;"
          f" C harness {harness_wall_per_s:.3g}, ratio {scipy_wall / harness_wall_per_s:8.1f}x")
    total_sim = total_wall = 0.0
    for path in sorted((ROOT / "scenarios" / "thesis").glob("*.yaml")):
        s = run_scenario(load_scenario(path), out / path.stem, plots=False).summary
        total_sim += s["simulated_s"]
        total_wall += s["wall_s"]
    print(f"  thesis scenario set: {total_sim:.1f} s simulated in {total_wall:.2f} s of harness time"
          f" = {total_sim / total_wall:.0f}x faster than real time")
    return 0


if __name__ == "__main__":
    os.environ.setdefault("PYTHONHASHSEED", "0")
    sys.exit(main())
