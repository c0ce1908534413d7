# Imposed circular arc (an extension of the thesis' imposed straight lines,
# I.4.2 "a circle, a sinusoid, a straight line"): half a turn of radius
# 0.1 m about a vertical axis through (0.25, 0.3, 0.8), in 3 s with 0.25 s
# blends, under computed torque scheme 1.
name: ctc_circle
title: Computed torque, imposed circular arc, 3 s
figure: I.4.2
robot: ../../robots/enp3dof.yaml
trajectory: {kind: circle, center: [0.25, 0.3, 0.8], axis: [0, 0, 1], start: [0.35, 0.3, 0.8], sweep: 3.141592653589793, duration: 3.0, delta: 0.25, sample_time: 1.0e-3}
controller: {kind: ctc, omega: 50, sample_time: 1.0e-3}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 3.5
