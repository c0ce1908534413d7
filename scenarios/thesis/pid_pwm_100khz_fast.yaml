# Thesis Fig. 4.35 (IV.7): PID with saturation and a PWM voltage at 100000 Hz and
# 18 V, long free trajectory in 0.7 s (delta 0.125 s); controller sample time
# 1.0e-5 s.
# Event-stepped PWM: the step resolves the mechanics, not the carrier (each
# step is split at the carrier's exact switching instants); ode4 at the
# controller's 1.0e-5 s agrees with Radau on the switched ODE to 1e-7 rad, 1e-6 A
# (tests/test_pwm_events.py; the old ode1 2e-7..4e-6 s step sampled the carrier).
name: pid_pwm_100khz_fast
title: PID, PWM 100 kHz at 18 V, long free trajectory, 0.7 s
figure: Fig. 4.35
robot: ../../robots/enp3dof.yaml
trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 0.7, delta: 0.125, sample_time: 1.0e-3}
controller: {kind: pid, omega: 50, sample_time: 1.0e-5, saturation: true}
drive: {mode: voltage, pwm: {frequency: 100000, voltage: 18, stepping: events}}
solver: {method: ode4, step: 1.0e-5}
duration: 1.0
log_every: 10  # the old log interval
