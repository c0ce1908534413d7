"""Simulation speed: the C harness with its default logging and with the
log off, the instructions per step it spends beyond the blocks' kernels
(callgrind), the same model integrated in a NumPy loop and by SciPy, and
the whole thesis scenario set against real time.

Run with ``make bench``. Timings are wall-clock seconds on this machine
(the best of a few runs; the machine is small and noisy); the instruction
counts are exact and what to compare between versions.

The instructions per step are differences of two runs of the same
configuration, the whole run and one of ``SHORT_STEPS`` steps, so that
start-up and parsing cancel. The kernels are the blocks' S-function methods
(``mdlOutputs``, ``mdlUpdate``, ``mdlDerivatives``: plant, controller and
trajectory); the loop's overhead is the rest of the loop (scheduling,
drive chain, checks, and the log's rows with the kinematics and energies
computed for them); the log's text is written after the loop
(``close_log``) and counted apart.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

import callgrind  # noqa: E402
from generator.describe import load_description  # noqa: E402
from generator.describe.overlay import plain_description  # noqa: E402
from generator.derive.model import NumericModel, derive_model  # noqa: E402
from generator.simulate.config import harness_config  # noqa: E402
from generator.simulate.runner import build_harness, run_scenario  # noqa: E402
from generator.simulate.scenario import Scenario, load_scenario  # noqa: E402

SCENARIO = ROOT / "scenarios" / "thesis" / "pid_long_free.yaml"


#: Steps of the short run whose counts are subtracted (start-up cancels).
SHORT_STEPS = 100
#: The S-function methods run every step: the kernels the harness's own work is measured against.
KERNEL_METHODS = ("mdlOutputs", "mdlUpdate", "mdlDerivatives")


def config_lines(scenario: Scenario, *, log: bool = True, steps: int | None = None) -> list[str]:
    """The scenario's harness configuration; ``log`` False keeps the first
    row only (log_every beyond the run); ``steps`` shortens the run."""
    lines = harness_config(scenario)
    total = steps if steps is not None else scenario.steps
    if not log:
        lines = [f"log_every {total + 1}" if line.startswith("log_every ") else line for line in lines]
    if steps is not None:
        lines = [f"t_end {steps * scenario.step!r}" if line.startswith("t_end ") else line for line in lines]
    return lines


def _profile(binary: Path, lines: list[str], folder: Path, name: str) -> dict[str, int]:
    config = folder / f"{name}.cfg"
    config.write_text("\n".join(lines) + "\n")
    return callgrind.inclusive_by_function([str(binary), str(config), str(folder / f"{name}.csv")])


def instructions_per_step(binary: Path, scenario: Scenario, *, log: bool) -> dict[str, float]:
    """Instructions per step (callgrind): the kernels, the loop's own (the
    rest of ``main`` but the log's text) and the log's text."""
    with tempfile.TemporaryDirectory() as tmp:
        long = _profile(binary, config_lines(scenario, log=log), Path(tmp), "long")
        short = _profile(binary, config_lines(scenario, log=log, steps=SHORT_STEPS), Path(tmp), "short")
    steps = scenario.steps - SHORT_STEPS

    def per_step(names: tuple[str, ...]) -> float:
        return sum(long.get(n, 0) - short.get(n, 0) for n in names) / steps

    kernels, main, text = per_step(KERNEL_METHODS), per_step(("main",)), per_step(("close_log",))
    return {"kernels": kernels, "loop": main - kernels - text, "text": text, "total": main}


def steps_per_second(binary: Path, scenario: Scenario, *, log: bool, repeats: int = 5) -> float:
    """Steps per second of the harness's own clock (its loop and the log's
    text), the best of ``repeats`` runs."""
    best = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        config = Path(tmp) / "harness.cfg"
        config.write_text("\n".join(config_lines(scenario, log=log)) + "\n")
        for _ in range(repeats):
            result = subprocess.run([str(binary), str(config), str(Path(tmp) / "log.csv")], capture_output=True,
                                    text=True, check=False)
            summary = json.loads(result.stdout)
            best = max(best, summary["steps"] / summary["wall_s"])
    return best


def report_harness(scenario: Scenario) -> None:
    """The harness's speed and overhead on one scenario, logging on and off."""
    binary = build_harness(plain_description(scenario.robot))
    print(f"harness, {scenario.name} ({scenario.steps} steps of {scenario.step:g} s, "
          f"log every {scenario.solver.log_every}):")
    for log in (True, False):
        rate = steps_per_second(binary, scenario, log=log)
        line = f"  log {'on ' if log else 'off'}: {rate:10.4g} steps/s, real-time factor {rate * scenario.step:8.1f}"
        if callgrind.available():
            n = instructions_per_step(binary, scenario, log=log)
            line += (f"; instructions/step: kernels {n['kernels']:.0f}, loop {n['loop']:.0f}"
                     f" ({n['loop'] / n['kernels']:.1%} of the kernels), log text {n['text']:.0f}"
                     f" (loop + text {(n['loop'] + n['text']) / n['kernels']:.1%})")
        print(line)


Q0 = np.array([0.8816353119, -0.7627530318, 1.4144029123])  # IK of the scenario's start


def python_model():
    """The thesis arm's lambdified model and the scenario's PID gains."""
    numeric = NumericModel(derive_model(load_description(ROOT / "robots" / "enp3dof.yaml")))
    gains = load_scenario(SCENARIO).gains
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
    report_harness(scenario)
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
