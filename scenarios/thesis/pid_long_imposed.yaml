# Thesis Fig. 4.15: PID with the model-based gains of IV.7 corrected (Table 4.4);
# long imposed straight-line trajectory in 3 s.
# Fixed-step ode1 at 0.1 ms (thesis Table 2.1), controller and trajectory at 1 ms.
name: pid_long_imposed
title: PID, long imposed straight-line trajectory, 3 s
figure: Fig. 4.15
robot: ../../robots/enp3dof.yaml
trajectory: {kind: line, start: [0.2, 0.4, 0.7], goal: [-0.5, 0.1, 0.7], duration: 3.0, delta: 0.25, sample_time: 1.0e-3}
controller: {kind: pid, omega: 50, sample_time: 1.0e-3, saturation: false}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 3.5
