"""A validated scenario as the harness' configuration (``sfunctions/harness.c``).

The configuration is one ``key values...`` line per setting; numbers are
written with ``repr`` so that the harness reads back the very doubles the
scenario holds. This is the only place that knows the harness' keys.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from ..derive.dynamics.regressor import LINK_PARAMETERS
from ..identify.fourier import MAX_HARMONICS
from .scenario import MAX_VIA_POINTS, Scenario, Trajectory

#: Harness codes of the solver and drive names.
SOLVER_CODES = {"ode1": 1, "ode2": 2, "ode4": 4}
DRIVE_CODES = {"torque": 0, "current": 1, "voltage": 2}
_EVENT_KEYS = {"torque": "torque_event", "voltage": "voltage_event"}


def _numbers(values: Iterable[float]) -> str:
    return " ".join(repr(float(v)) for v in values)


def _estimate_table(first: Iterable[float], per_estimate: int = 1) -> str:
    """A table of the adaptive and RLS blocks, sized for their most estimates
    (MAX_ADAPT, one per standard parameter of the last link): ``first`` (the
    single estimate the scenarios use), padded with zeros."""
    values = list(first)
    return _numbers(values + [0.0] * (per_estimate * len(LINK_PARAMETERS) - len(values)))


def _finite(value: float) -> float:
    """A joint limit for the harness, which reads finite numbers only."""
    return max(-1e300, min(1e300, float(value)))


def _trajectory_lines(t: Trajectory, n: int) -> list[str]:
    lines = []
    if t.via is not None:
        padding = MAX_VIA_POINTS - len(t.via.times)
        flat = [x for q in t.via.points for x in q] + [0.0] * padding * n
        lines += [f"via_count {len(t.via.times)}", f"via_times {_numbers(list(t.via.times) + [0.0] * padding)}",
                  f"via_points {_numbers(flat)}"]
    if t.fourier is not None:
        f = t.fourier

        def table(coefficients: np.ndarray) -> str:  # each joint's row padded to MAX_HARMONICS
            padded = np.zeros((n, MAX_HARMONICS))
            padded[:, :f.harmonics] = coefficients
            return _numbers(padded.ravel())

        lines += [f"fourier {f.period!r} {f.harmonics}", f"fourier_q0 {_numbers(f.q0)}",
                  f"fourier_a {table(f.a)}", f"fourier_b {table(f.b)}"]
    if t.circle is not None:
        lines += [f"center {_numbers(t.circle.center)}", f"axis {_numbers(t.circle.axis)}",
                  f"sweep {t.circle.sweep!r}"]
    return lines + [f"trajectory {t.block}", f"start {_numbers(t.start)}", f"goal {_numbers(t.goal)}",
                    f"tf {t.duration!r}", f"delta {t.delta!r}", f"branch {t.branch}",
                    f"traj_ts {t.sample_time!r}", f"q_start {_numbers(t.q_start)}"]


def harness_config(scenario: Scenario) -> list[str]:
    """The harness configuration lines of a scenario (without the log path)."""
    s, c = scenario.solver, scenario.controller
    limits = scenario.limits
    joints = scenario.robot.joints
    lines = [f"dt {s.step!r}", f"t_end {scenario.duration!r}", f"solver {SOLVER_CODES[s.method]}",
             f"log_every {s.log_every}", f"max_steps {limits.max_steps}",
             f"q_lower {_numbers(_finite(j.limits.lower) for j in joints)}",
             f"q_upper {_numbers(_finite(j.limits.upper) for j in joints)}",
             f"stop_at_limits {1 if limits.stop_at_joint_limits else 0}"]
    lines += _trajectory_lines(scenario.trajectory, scenario.robot.dof)
    lines += [f"q0 {_numbers(scenario.initial.q)}", f"dq0 {_numbers(scenario.initial.dq)}",
              f"plant_p {_numbers(scenario.plant_parameters)}", f"ctrl_p {_numbers(scenario.controller_parameters)}"]
    if c.kind == "none":
        lines.append("controller none")
    else:
        lines += [f"controller {c.kind}", f"kp {_numbers(c.kp)}", f"ki {_numbers(c.ki)}", f"kd {_numbers(c.kd)}"]
    if c.derivative_form is not None:
        lines.append(f"dpid_form {1 if c.derivative_form == 'tustin' else 0}")
    if c.task is not None:
        lines.append(f"ctc_task {c.task.manipulability_threshold!r} {c.task.lambda_max!r} {c.task.kd_null!r}")
    if c.orientation is not None:
        lines.append(f"orientation {_numbers(c.orientation)}")
    if c.adaptation is not None:
        a = c.adaptation
        lines += ["adaptive 1", f"adaptive_basis {_estimate_table(a.basis, len(LINK_PARAMETERS))}",
                  f"adaptive_gamma {_estimate_table([a.gain])}", f"adaptive_theta0 {_estimate_table([a.initial])}",
                  f"adaptive_min {_estimate_table([0.0])}", f"adaptive_max {_estimate_table([a.upper])}"]
    if scenario.estimator is not None:
        e = scenario.estimator
        source = 1 if e.torque == "current" else 0
        lines += [f"rls 1 {e.forgetting!r} {e.covariance!r} {e.covariance!r} {e.filter_a!r} {source}",
                  f"rls_basis {_estimate_table(e.basis, len(LINK_PARAMETERS))}",
                  f"rls_theta0 {_estimate_table([e.initial])}"]
    if c.cascade is not None:
        k = c.cascade
        lines.append(f"cascade {k.gain!r} {k.kp_i!r} {k.ki_i!r} {k.inner_sample_time!r}")
    lines += [f"umax {_numbers(c.u_max)}", f"predictive {1 if c.predictive else 0}", f"filter_a {c.filter_a!r}",
              f"ctrl_ts {c.sample_time!r}"]
    d = scenario.drive
    if d.current_limit is not None:
        lines.append(f"current_limit {d.current_limit!r}")
    lines.append(f"drive {DRIVE_CODES[d.mode]}")
    if d.pwm is not None:
        lines.append(f"pwm {d.pwm.frequency!r} {d.pwm.voltage!r}")
        if d.pwm.stepping == "events" and d.pwm.frequency > 0:
            lines.append("pwm_events 1")
    if scenario.encoder is not None:
        lines.append(f"encoder {scenario.encoder.counts!r} {scenario.encoder.gear!r}")
    if scenario.sensor is not None:
        k = scenario.sensor
        lines.append(f"sensor {k.noise!r} {k.quantum!r} {k.seed}")
    if scenario.plant_friction is not None:
        f = scenario.plant_friction
        lines.append(f"plant_friction {_numbers((*f.viscous, *f.coulomb))}")
    for e in scenario.joint_events:
        lines.append(f"{_EVENT_KEYS[e.kind]} {e.start!r} {e.end!r} {e.joint} {e.value!r}")
    lines += [f"param_event {e.time!r} {e.index} {e.value!r}" for e in scenario.parameter_events]
    if scenario.max_tracking_error is not None:
        lines.append(f"max_tracking_error {scenario.max_tracking_error!r}")
    return lines
