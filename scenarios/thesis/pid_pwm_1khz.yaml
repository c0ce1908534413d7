# Thesis Fig. 4.33 (IV.7): PID with saturation, the voltage command as a PWM
# signal, switching frequency 1000 Hz, rating voltage 18 V, long free trajectory.
# The amplifier turns the torque command into a current (clipped at 1.5 A)
# and the voltage R i + Kb Gr dq; the PWM stage compares its duty cycle
# with a triangular carrier.
# Event-stepped PWM: the step resolves the mechanics, not the carrier (each
# step is split at the carrier's exact switching instants); ode4 at the
# controller's 1.0e-4 s agrees with Radau on the switched ODE to 1e-7 rad, 1e-6 A
# (tests/test_pwm_events.py; the old ode1 2e-7..4e-6 s step sampled the carrier).
name: pid_pwm_1khz
title: PID, PWM 1 kHz at 18 V, long free trajectory
figure: Fig. 4.33
robot: ../../robots/enp3dof.yaml
trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 3.0, delta: 0.25, sample_time: 1.0e-3}
controller: {kind: pid, omega: 50, sample_time: 1.0e-4, saturation: true}
drive: {mode: voltage, pwm: {frequency: 1000, voltage: 18, stepping: events}}
solver: {method: ode4, step: 1.0e-4}
duration: 3.5
log_every: 40  # the old log interval
