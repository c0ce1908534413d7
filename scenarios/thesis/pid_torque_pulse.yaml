# Thesis Fig. 4.40 (IV.8.7.2): the single PID under a uniform 7 N m joint
# torque perturbation ({kind: torque, start: 1.5, end: 2.5, value: 7.0}), long free trajectory; compare with the
# cascade regulation of the same figure pair (next issue).
name: pid_torque_pulse
title: PID under a 7 N m torque perturbation
figure: Fig. 4.40
robot: ../../robots/enp3dof.yaml
trajectory: {kind: free, start: [0.2, 0.4, 0.7], goal: [-0.4, -0.1, 1.0], duration: 3.0, delta: 0.25, sample_time: 1.0e-3}
controller: {kind: pid, omega: 50, sample_time: 1.0e-3}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 3.5
perturbations:
  - {kind: torque, start: 1.5, end: 2.5, value: 7.0}
