# Via points (I.4.1: "intermediate points as temporary end points"): a
# joint-space path through four configurations with continuous velocity and
# acceleration (quintic segments), PID with the model-based gains.
name: pid_via_points
title: PID through joint-space via points
figure: I.4.1
robot: ../../robots/enp3dof.yaml
trajectory:
  kind: via
  times: [0.0, 1.0, 2.0, 3.0]
  points: [[0.88, -0.76, 1.41], [1.5, -0.5, 1.0], [2.2, -0.9, 1.2], [3.0, -1.1, 0.9]]
  sample_time: 1.0e-3
controller: {kind: pid, omega: 50, sample_time: 1.0e-3}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 3.5
