# Identification of the thesis arm (issue 13), step 3: computed torque on the
# same "true" plant along the validation trajectory, with the robot file's
# nominal model (as it stands) or with the identified one:
#   python -m generator sim scenarios/identification/enp3dof_ctc_check.yaml --out runs/nominal
#   python -m generator sim scenarios/identification/enp3dof_ctc_check.yaml --params identified/params.yaml --out runs/identified
# The overlay replaces the controller's model; the plant keeps the
# plant_parameters below, and its friction, which the robot file cannot hold.
name: enp3dof_ctc_check
title: Computed torque on the true plant (run it with --params of the identified model)
robot: ../../robots/enp3dof.yaml
trajectory: {kind: via, times: [0.0, 2.0, 2.5, 4.5], points: [[0.5, 1.4, 1.4], [-0.6, 0.4, -0.5], [-0.6, 0.4, -0.5], [0.5, 1.4, 1.4]], sample_time: 1.0e-3}
controller: {kind: ctc, omega: 50, sample_time: 1.0e-3, saturation: false}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 5.0
log_every: 10
encoder: {counts: 4096, gear: 65.5}
sensor: {current_noise: 0.005, current_quantum: 0.001, seed: 2}
plant_friction: {viscous: [0.04, 0.06, 0.02], coulomb: [0.12, 0.15, 0.06]}
plant_parameters:
  m1: 2.29184      # 1.1459 x 2.0
  m2: 1.56471      # 1.1421 x 1.37
  m3: 0.477874     # 1.1244 x 0.425
  lg1: 0.22524     # 0.9046 x 0.249
  lg2: 0.122555    # 0.8309 x 0.1475
  lg3: 0.165002    # 1.1786 x 0.14
  h: 0.0313655     # 1.0455 x 0.03
  I1: 0.0331107    # 0.8011 x 0.041334
  I2: 0.0115664    # 1.1642 x 0.009935354166666667
  I3: 0.00331512   # 1.1939 x 0.002776666666666667
  Jm: 6.49308e-06  # 0.9145 x 7.1e-06
  Bm: 3.93913e-06  # 1.1255 x 3.5e-06
