# Thesis IV.9.10 with the long free trajectory of Fig. 4.14 / 4.21: a 0.4 kg
# mass is grasped at the tool at t = 1 s (the plant changes; the controller's
# model does not). Compared: PID, computed torque with the nominal model,
# adaptive computed torque; the no-payload reference is thesis/ctc_long_free.
# This one: PID (Table 4.4 gains): the payload's weight is rejected by the integral action only.
name: pid_payload_free
title: PID, 0.4 kg grasped at t = 1 s, long free trajectory
figure: IV.9.10
robot: ../../robots/enp3dof.yaml
trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 3.0, delta: 0.25, sample_time: 1.0e-3}
controller: {kind: pid, omega: 50, sample_time: 1.0e-3, saturation: false}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 3.5
perturbations:
  - {kind: payload, time: 1.0, mass: 0.4}
