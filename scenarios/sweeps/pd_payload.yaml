# Robustness study (sweep, see scenarios/README.md): PD with the model-based
# gains on the thesis arm's long imposed line in 1 s, picking up a payload
# at the tool at t = 0.3 s that the controller's model does not know. The
# sweeps vary omega and the payload's mass, or draw the plant's inertial
# parameters (python -m generator sweep ... --samples N).
name: sweep_pd_payload
title: PD, long imposed line in 1 s, payload from t = 0.3 s
robot: ../../robots/enp3dof.yaml
trajectory: {kind: line, start: [0.2, 0.4, 0.7], goal: [-0.5, 0.1, 0.7], duration: 1.0, delta: 0.1, sample_time: 1.0e-3}
controller: {kind: pd, omega: 50, sample_time: 1.0e-3, saturation: false}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 1.2
perturbations:
  - {kind: payload, time: 0.3, mass: 0.4}
