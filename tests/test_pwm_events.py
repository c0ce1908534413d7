"""The event-stepped PWM bridge (``drive.pwm.stepping: events``).

The harness holds the duty over each solver step and splits the step at the
instants where the triangular carrier crosses it, so the motor sees the
bridge's voltage exactly at its switching instants and the step need not
resolve the carrier. Checked here:

* the logged voltage of every step is the exact mean of the switched supply
  over the step, from the test's own closed form of the carrier's on-time;
* the closed loop (PID at the thesis gains) agrees with an oracle nobody
  here wrote: SciPy's Radau (rtol 1e-10, atol 1e-12) integrating the same
  switched electromechanical ODE segment by segment between the switching
  instants, with the rigid body from Pinocchio's CRBA and RNEA
  (``tests/pinocchio_oracle.py``, no generator code) and the motor
  equations written below; the duty of each step is the amplifier's, from
  the logged command and speed;
* the event-stepped run agrees with the old carrier-resolving fine-step
  harness (sampled bridge at 2e-7 s) to the sampled bridge's own error.

Drive constants: Table 4.2, as in ``robots/enp3dof.yaml`` (Kt = Kb, Ra, La,
Gr), written here, not read from the generator.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from scipy.integrate import solve_ivp

from generator.simulate.runner import read_log, run_scenario
from generator.simulate.scenario import load_scenario
from tests.pinocchio_oracle import build_pinocchio_model, joint_viscous

ROOT = Path(__file__).resolve().parents[1]
ROBOT = ROOT / "robots" / "enp3dof.yaml"
KT, RA, LA, GR, I_MAX, V_RATED = 0.0458, 2.49, 2.63e-3, 65.5, 1.5, 18.0


def pwm_scenario(tmp_path: Path, name: str, *, frequency: float, step: float, stepping: str, ctrl_ts: float,
                 duration: float, log_every: int = 1, method: str = "ode1", extra: str = ""):
    """The thesis' long free PID run (Fig. 4.31 to 4.35) through a PWM bridge, cut short."""
    body = f"""name: {name}
robot: {ROBOT}
trajectory: {{kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 0.7, delta: 0.125, sample_time: 1.0e-3}}
controller: {{kind: pid, omega: 50, sample_time: {ctrl_ts}, saturation: true}}
drive: {{mode: voltage, pwm: {{frequency: {frequency}, voltage: {V_RATED}, stepping: {stepping}}}}}
solver: {{method: {method}, step: {step}}}
duration: {duration}
log_every: {log_every}
{extra}"""
    path = tmp_path / f"{name}.yaml"
    path.write_text(body)
    result = run_scenario(load_scenario(path), tmp_path / name, plots=False)
    assert result.returncode == 0, result.message
    return read_log(result.log)


def step_duty(log, k):
    """The amplifier's signed duty at logged step k: (Ra i + Kb Gr dq) / V, i
    the torque command's current within the limit, |duty| at most 1."""
    u = np.array([log[f"u{j}"][k] for j in (1, 2, 3)])
    dq = np.array([log[f"dq{j}"][k] for j in (1, 2, 3)])
    volts = RA * np.clip(u / (GR * KT), -I_MAX, I_MAX) + KT * GR * dq
    return np.sign(volts) * np.minimum(np.abs(volts) / V_RATED, 1.0)


def on_time(t, d, f):
    """Time in [0, t] during which duty d exceeds the triangular carrier of
    frequency f (on around the carrier's valleys at whole periods): whole
    periods give d / f each, the last partial period the on-parts of
    [0, d/2) and (1 - d/2, 1) of its phase."""
    periods = np.floor(t * f)
    phase = t * f - periods
    return (periods * d + np.minimum(phase, d / 2) + np.maximum(0.0, phase - (1.0 - d / 2))) / f


def crossings(t0, t1, d, f):
    """The carrier's crossings of duty d strictly inside (t0, t1), by its rising
    edge 2 (tau f - k) = d and falling edge 2 - 2 (tau f - k) = d."""
    if not 0.0 < d < 1.0:
        return []
    ks = np.arange(np.floor(t0 * f), np.floor(t1 * f) + 1)
    found = np.concatenate([(ks + d / 2) / f, (ks + 1 - d / 2) / f])
    return sorted(x for x in found if t0 < x < t1)


class SwitchedArm:
    """The oracle's plant: Pinocchio's rigid body (armature Gr^2 Jm, viscous
    Gr^2 Bm) driven by three DC motors, L di/dt = v - R i - Kb Gr dq,
    tau = Gr Kt i."""

    def __init__(self):
        self.model = build_pinocchio_model(ROBOT)
        self.data = self.model.createData()
        self.viscous = joint_viscous(ROBOT)

    def rhs(self, _t, x, v):
        q, dq, amps = x[:3], x[3:6], x[6:]
        mass = pin.crba(self.model, self.data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        bias = pin.nonLinearEffects(self.model, self.data, q, dq)
        ddq = np.linalg.solve(mass, GR * KT * amps - self.viscous * dq - bias)
        return np.concatenate([dq, ddq, (v - RA * amps - KT * GR * dq) / LA])

    def run(self, log, f, steps):
        """The state at every logged step 0..steps, each step's duty from the log,
        integrated between the switching instants of all joints."""
        t = log["t"]
        x = np.concatenate([[log[f"{c}{j}"][0] for j in (1, 2, 3)] for c in ("q", "dq", "i")])
        out = [x]
        for k in range(steps):
            duty = step_duty(log, k)
            edges = sorted({t[k], t[k + 1], *(c for j in range(3) for c in crossings(t[k], t[k + 1], abs(duty[j]), f))})
            for a, b in zip(edges[:-1], edges[1:]):
                middle = 0.5 * (a + b)
                on = np.abs(duty) > _carrier(middle, f)
                v = np.where(on | (np.abs(duty) >= 1.0), np.sign(duty) * V_RATED, 0.0)
                x = solve_ivp(self.rhs, (a, b), x, method="Radau", rtol=1e-10, atol=1e-12, args=(v,)).y[:, -1]
            out.append(x)
        return np.array(out)


def _carrier(t, f):
    phase = t * f - np.floor(t * f)
    return np.where(phase < 0.5, 2 * phase, 2 - 2 * phase)


def logged_state(log, steps):
    return np.stack([log[f"{c}{j}"][:steps + 1] for c in ("q", "dq", "i") for j in (1, 2, 3)], axis=1)


# ------------------------------------------------ the switching instants


def step_means_error(log, f, dt):
    """The largest |logged v - sign x 18 V x on-time of the step / dt| over the
    rows with a step after them, and the share of switching duties."""
    t = log["t"][:-1, None]
    duty = np.stack([step_duty(log, k) for k in range(t.size)])
    d = np.abs(duty)
    expected = np.sign(duty) * V_RATED * (on_time(t + dt, d, f) - on_time(t, d, f)) / dt
    logged = np.stack([log[f"v{j}"][:-1] for j in (1, 2, 3)], axis=1)
    return float(np.max(np.abs(logged - expected))), float(np.mean((d > 0) & (d < 1))), expected, duty


# The log's u and v have 12 significant digits: a row's voltage and the duty
# the test rebuilds from u and dq are each good to about 5e-12 of 18 V.
LOG_RESOLUTION = 1e-11 * V_RATED


def test_logged_voltage_is_the_exact_mean_of_the_switched_supply(tmp_path):
    """At 10 kHz with a 1e-4 s step (one carrier period a step, thesis duty
    range, signs both ways), each row's voltage is sign x 18 V x the on-time
    of its step / dt to the log's resolution: the instants are exact, not
    resolved by the step; over the step (one whole period) it is duty x 18 V."""
    f, dt = 1.0e4, 1.0e-4
    log = pwm_scenario(tmp_path, "exact", frequency=f, step=dt, stepping="events", ctrl_ts=1.0e-4,
                       duration=0.3)
    worst, switching, expected, duty = step_means_error(log, f, dt)
    assert worst <= LOG_RESOLUTION, worst
    np.testing.assert_allclose(expected, duty * V_RATED, rtol=0, atol=1e-12 * V_RATED)  # whole periods
    assert switching > 0.9 and np.any(duty < 0) and np.any(duty > 0)


def test_a_step_spanning_part_of_a_period_is_split_exactly(tmp_path):
    """At 5 kHz with a 1e-4 s step, each step is half a period (the rising or
    falling half of the carrier): the row holds that half's on-time, still
    exact; at 3 kHz (a step is 0.3 of a period, its phase drifting) too."""
    for f in (5.0e3, 3.0e3):
        log = pwm_scenario(tmp_path, f"part_{int(f)}", frequency=f, step=1.0e-4, stepping="events",
                           ctrl_ts=1.0e-4, duration=0.05)
        worst, switching, _, _ = step_means_error(log, f, 1.0e-4)
        assert worst <= LOG_RESOLUTION and switching > 0.9, (f, worst, switching)


# ------------------------------------------------------------ the oracle


@pytest.fixture(scope="module")
def oracle():
    return SwitchedArm()


# Measured worst errors (q rad, dq rad/s, i A): ode1 first order (100 kHz at
# 1e-5 s over 4 ms: 3.8e-7, 2.2e-5, 1.2e-3; 5 kHz at 1e-4 s over 20 ms: 1.1e-5,
# 6.7e-4, 3.7e-2; at 1e-5 s 6.2e-7, 4.8e-5, 2.4e-3), ode2 second order, ode4 at
# the controller's step 1e-11, 1e-8, 3e-7 (5 kHz) and 1e-11, 4e-13, 5e-10
# (100 kHz): the switching is exact, only the smooth dynamics' error is left.
@pytest.mark.parametrize(("frequency", "method", "step", "duration", "tol"), [
    (1.0e5, "ode1", 1.0e-5, 0.004, (1e-6, 5e-5, 3e-3)),
    (1.0e5, "ode4", 1.0e-5, 0.004, (1e-10, 1e-10, 1e-8)),
    (5.0e3, "ode1", 1.0e-4, 0.02, (3e-5, 2e-3, 0.08)),
    (5.0e3, "ode4", 1.0e-4, 0.02, (1e-10, 1e-7, 2e-6)),
])
def test_closed_loop_matches_radau_on_the_switched_ode(tmp_path, oracle, frequency, method, step, duration, tol):
    """The harness' PID run (event-stepped, controller at the step) against
    Radau on the same switched ODE with the harness' duties: q (rad), dq
    (rad/s), i (A) within tol over the run (the method's own error)."""
    log = pwm_scenario(tmp_path, f"oracle_{int(frequency)}_{method}", frequency=frequency, step=step,
                       stepping="events", ctrl_ts=step, duration=duration, method=method)
    steps = log["t"].size - 1
    reference = oracle.run(log, frequency, steps)
    error = np.abs(logged_state(log, steps) - reference)
    worst = [float(error[:, 3 * c:3 * c + 3].max()) for c in range(3)]
    assert worst[0] < tol[0] and worst[1] < tol[1] and worst[2] < tol[2], worst
    assert np.max(np.abs(reference[:, 6:])) > 0.1  # the currents are not idle


# measured: 5.1e-4 rad, 4.0e-2 rad/s, 0.115 A (the sampled on-time is up to 1/50 period, 0.36 V, off)
TOL_FINE = (1e-3, 0.08, 0.25)


def test_event_stepping_agrees_with_the_old_fine_step_harness(tmp_path):
    """100 kHz over 20 ms, closed loop: the event-stepped run at the
    controller's 1e-5 s step against the sampled bridge at 2e-7 s (1/50 of the
    carrier period, the scenario's old step). The sampled bridge's on-time is
    a whole number of its steps, up to 1/50 of the period off, so the two
    agree to that resolution, not better."""
    events = pwm_scenario(tmp_path, "ev", frequency=1.0e5, step=1.0e-5, stepping="events", ctrl_ts=1.0e-5,
                          duration=0.02, log_every=10, method="ode4")
    sampled = pwm_scenario(tmp_path, "fine", frequency=1.0e5, step=2.0e-7, stepping="sampled", ctrl_ts=1.0e-5,
                           duration=0.02, log_every=500)
    np.testing.assert_allclose(events["t"], sampled["t"], atol=1e-12)
    worst = [max(float(np.max(np.abs(events[f"{c}{j}"] - sampled[f"{c}{j}"]))) for j in (1, 2, 3))
             for c in ("q", "dq", "i")]
    print("event-stepped vs fine-step sampled, worst |difference| of q, dq, i:", worst)
    assert worst[0] < TOL_FINE[0] and worst[1] < TOL_FINE[1] and worst[2] < TOL_FINE[2], worst
