# Cascade regulation's purpose (IV.8.6, Fig. 4.36): a perturbation that
# enters inside the inner loop, here a 3 V supply perturbation on every
# motor from t = 1.5 s to 2.5 s, is compensated by the fast current loop
# before it reaches the joints. Long free trajectory, PWM 10 kHz at 18 V,
# current limited to 1.5 A (thesis values). Compare pid with cascade_voltage_pulse.
# Event-stepped PWM: the step resolves the mechanics, not the carrier (each
# step is split at the carrier's exact switching instants); ode4 at the
# carrier's 1.0e-4 s agrees with Radau on the switched ODE to 1e-7 rad, 1e-6 A
# (tests/test_pwm_events.py; the old ode1 2e-7..4e-6 s step sampled the carrier).
name: pid_voltage_pulse
title: Single PID under a 3 V motor-voltage pulse
figure: Fig. 4.36
robot: ../../robots/enp3dof.yaml
trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 3.0, delta: 0.25, sample_time: 1.0e-3}
controller: {kind: pid, omega: 50, sample_time: 1.0e-3}
drive: {mode: voltage, pwm: {frequency: 10000, voltage: 18, stepping: events}}
solver: {method: ode4, step: 1.0e-4}
duration: 3.5
log_every: 1  # the old log interval
perturbations:
  - {kind: voltage, start: 1.5, end: 2.5, value: 3.0}
