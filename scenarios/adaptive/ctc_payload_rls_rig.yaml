# Thesis IV.9.10 with the long free trajectory of Fig. 4.14 / 4.21: a 0.4 kg
# mass is grasped at the tool at t = 1 s (the plant changes; the controller's
# model does not). This one: computed torque with the nominal model (as
# ctc_payload_free), and beside it the RLS estimator identifying the payload
# online, here as a rig measures: 4096-count motor encoders (q, differenced dq)
# and a noisy, quantised current sensor (tau = Kt Gr i).
name: ctc_payload_rls_rig
title: computed torque, 0.4 kg grasped at t = 1 s, RLS on a rig's encoder and current sensor
figure: IV.9.10
robot: ../../robots/enp3dof.yaml
trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 3.0, delta: 0.25, sample_time: 1.0e-3}
controller: {kind: ctc, omega: 50, sample_time: 1.0e-3, saturation: false}
estimator: {kind: rls, forgetting: 0.995, filter_a: 50, torque: current}
encoder: {counts: 4096, gear: 65.5}
sensor: {current_noise: 0.005, current_quantum: 0.001, seed: 3}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 3.5
perturbations:
  - {kind: payload, time: 1.0, mass: 0.4}
