# Identification of the thesis arm (issue 13), step 1: run the exciting
# trajectory on a plant whose parameters are not the robot file's.
#
# The "true" plant: every inertial parameter of robots/enp3dof.yaml scaled by
# a factor drawn uniformly in [0.8, 1.2] (numpy default_rng(13), in the order
# m1 m2 m3 lg1 lg2 lg3 h I1 I2 I3 Jm Bm; the factor is in each comment), and
# friction the model does not have (plant_friction). The PID's gains come
# from the nominal model, as they would on a new rig.
#
# Measured as a rig measures: a 4096-count encoder on each motor (65.5:1
# gear) and motor currents with 5 mA of Gaussian noise, quantised to 1 mA,
# both sampled at the controller's 1 kHz and logged at that rate (qm, im).
#   python -m generator sim scenarios/identification/enp3dof_excitation.yaml --out runs/excitation
#   python -m generator identify robots/enp3dof.yaml --log runs/excitation/enp3dof_excitation/log.csv ...
# The trajectory section was written by
#   python -m generator excitation robots/enp3dof.yaml --velocity 1.5 --acceleration 8 --harmonics 5 --period 10
name: enp3dof_excitation
title: Identification of the thesis arm, exciting trajectory (2 periods of 10 s)
robot: ../../robots/enp3dof.yaml
trajectory:
  kind: excitation
  period: 10.0
  q0: [0, 1.03872811419, 0.0639990404763]
  a:
    - [0.123091536338, -0.0752629115441, 0.560216053681, 0.0437406191725, -0.651785297648]
    - [0.300683445214, 0.930406790868, -0.285344460867, -0.421764304355, -0.523981470859]
    - [-0.338086362637, 0.325830054794, -0.336351973043, 0.416590990552, -0.0679827096658]
  b:
    - [-0.0512648420794, -0.369681910317, -0.391115027046, -0.351277662086, 0.673816878439]
    - [-0.401024494406, 0.510564648151, -0.17718584343, -0.136933643943, 0.091837460833]
    - [-0.994763054577, 0.0531214663068, 0.381065771009, -0.0406564999309, -0.0184102382678]
  sample_time: 1.0e-3
controller: {kind: pid, omega: 50, sample_time: 1.0e-3, saturation: false, filter_a: 300}
drive: {mode: torque}
solver: {method: ode1, step: 1.0e-4}
duration: 20.0
log_every: 10
encoder: {counts: 4096, gear: 65.5}
sensor: {current_noise: 0.005, current_quantum: 0.001, seed: 1}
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
