# Thesis Fig. 4.35 (IV.7): PID with saturation and a PWM voltage at 100000 Hz and
# 18 V, long free trajectory in 0.7 s (delta 0.125 s); controller sample time
# 1.0e-5 s. Solver step 1/(50 f) resolves the carrier.
name: pid_pwm_100khz_fast
title: PID, PWM 100 kHz at 18 V, long free trajectory, 0.7 s
figure: Fig. 4.35
robot: ../../robots/enp3dof.yaml
trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 0.7, delta: 0.125, sample_time: 1.0e-3}
controller: {kind: pid, omega: 50, sample_time: 1.0e-5, saturation: true}
drive: {mode: voltage, pwm: {frequency: 100000, voltage: 18}}
solver: {method: ode1, step: 2e-07}
duration: 1.0
log_every: 500
