# The UR5 imported from example-robot-data (robots/ur5.yaml): PID (model-based gains, IV.7)
# through joint-space via points, 1 kHz controller, ode1 at 0.1 ms.
name: ur5_pid_via_points
title: UR5, PID through joint-space via points
robot: ../../robots/ur5.yaml
trajectory:
  kind: via
  times: [0.0, 1.0, 2.0, 3.0]
  points: [[0.0, 1.0119, 1.5479, 1.3559, 0.5262, -0.551], [1.5136, 1.4283, 0.6713, -0.4014, -1.2853, -1.5648], [0.8097, -0.2478, -1.1888, -1.5707, -1.2139, -0.2861], [-1.0803, -1.5609, -1.3073, -0.4389, 0.6359, 1.4117]]
  sample_time: 1.0e-3
controller: {kind: pid, omega: 40, sample_time: 1.0e-3}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 3.5
