# Thesis IV.9.10: PID with a 0.4 kg mass added at the end of link 3 at
# t = 1 s (the plant changes, the controller's model does not), long
# imposed straight-line trajectory.
name: pid_payload
title: PID with a 0.4 kg payload at the tool from t = 1 s
figure: IV.9.10
robot: ../../robots/enp3dof.yaml
trajectory: {kind: line, start: [0.2, 0.4, 0.7], goal: [-0.5, 0.1, 0.7], duration: 3.0, delta: 0.25, sample_time: 1.0e-3}
controller: {kind: pid, omega: 50, sample_time: 1.0e-3}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 3.5
perturbations:
  - {kind: payload, time: 1.0, mass: 0.4}
