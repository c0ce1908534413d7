# Thesis Fig. 4.32 (IV.7): PID with saturation, the voltage command as a PWM
# signal, switching frequency 5000 Hz, rating voltage 18 V, long free trajectory.
# The amplifier turns the torque command into a current (clipped at 1.5 A)
# and the voltage R i + Kb Gr dq; the PWM stage compares its duty cycle
# with a triangular carrier. Solver step 1/(50 f) resolves the carrier.
name: pid_pwm_5khz
title: PID, PWM 5 kHz at 18 V, long free trajectory
figure: Fig. 4.32
robot: ../../robots/enp3dof.yaml
trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 3.0, delta: 0.25, sample_time: 1.0e-3}
controller: {kind: pid, omega: 50, sample_time: 1.0e-4, saturation: true}
drive: {mode: voltage, pwm: {frequency: 5000, voltage: 18}}
solver: {method: ode1, step: 4.0e-6}
duration: 3.5
log_every: 200
