# Thesis IV.9.10 with the long free trajectory of Fig. 4.14 / 4.21: a 0.4 kg
# mass is grasped at the tool at t = 1 s (the plant changes; the controller's
# model does not). Compared: PID, computed torque with the nominal model,
# adaptive computed torque; the no-payload reference is thesis/ctc_long_free.
# This one: adaptive computed torque (Slotine-Li): the payload's mass at the tool is estimated online.
name: adaptive_payload_free
title: adaptive computed torque, 0.4 kg grasped at t = 1 s, long free trajectory
figure: IV.9.10
robot: ../../robots/enp3dof.yaml
trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 3.0, delta: 0.25, sample_time: 1.0e-3}
controller: {kind: adaptive, omega: 50, sample_time: 1.0e-3, saturation: false}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 3.5
perturbations:
  - {kind: payload, time: 1.0, mass: 0.4}
