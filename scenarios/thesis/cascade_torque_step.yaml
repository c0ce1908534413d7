# Thesis IV.8.7.2, Figure 4.39: cascade regulation (outer digital PID in
# Tustin form at 1 ms with the Table 4.4 gains, inner current PI Kp = 1,
# Ki = 1000 at 0.1 ms), PWM at 10 kHz and 18 V, current limited to 1.5 A,
# under a uniform 7 N m joint torque perturbation from t = 2 s.
#
# Finding: with the current limited to 1.5 A the drives deliver at most
# Gr Kt 1.5 A = 65.5 * 0.0458 * 1.5 = 4.50 N m per joint (the thesis says
# 4.72 N m), less than the 7 N m perturbation: after t = 2 s no controller
# can hold the arm, and this run shows it drifting away. The thesis' result
# (Fig. 4.39) implies the perturbation acts elsewhere (on the control
# signal, Fig. 4.36) or a larger current; which one is an open question.
# Event-stepped PWM: the step resolves the mechanics, not the carrier (each
# step is split at the carrier's exact switching instants); ode4 at the
# inner current loop's 1.0e-4 s agrees with Radau on the switched ODE to 1e-7 rad, 1e-6 A
# (tests/test_pwm_events.py; the old ode1 2e-7..4e-6 s step sampled the carrier).
name: cascade_torque_step
title: Cascade under a 7 N m torque step at t = 2 s
figure: Fig. 4.39
robot: ../../robots/enp3dof.yaml
trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 3.0, delta: 0.25, sample_time: 1.0e-3}
controller: {kind: cascade, omega: 50, sample_time: 1.0e-3, inner_sample_time: 1.0e-4, kp_i: 1.0, ki_i: 1000.0}
drive: {mode: voltage, pwm: {frequency: 10000, voltage: 18, stepping: events}}
solver: {method: ode4, step: 1.0e-4}
duration: 3.5
log_every: 4  # the old log interval
# The arm is meant to drift away here (the finding above): it turns by up to
# 10.7 rad from its path by t = 3.5 s, beyond the 0.5 rad default bound, so
# the bound is set above that to keep the whole drift in the log.
max_tracking_error: 20.0
perturbations:
  - {kind: torque, start: 2.0, value: 7.0}
