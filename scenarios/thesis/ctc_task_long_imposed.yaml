# Thesis Fig. 4.27: computed torque, scheme 2 (I-83..I-86): the servo acts on the
# tool position, Kp = 2500, Kd = 100 (IV.6), damped inverse near singular
# configurations; long imposed straight-line trajectory in 3 s.
name: ctc_task_long_imposed
title: Computed torque (task space), long imposed straight-line trajectory, 3 s
figure: Fig. 4.27
robot: ../../robots/enp3dof.yaml
trajectory: {kind: line, start: [0.2, 0.4, 0.7], goal: [-0.5, 0.1, 0.7], duration: 3.0, delta: 0.25, sample_time: 1.0e-3}
controller: {kind: ctc_task, omega: 50, sample_time: 1.0e-3}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 3.5
