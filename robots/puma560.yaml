# Unimation PUMA 560, 6 DOF, modified (Craig) DH convention.
# Kinematic and inertial parameters: B. Armstrong, O. Khatib, J. Burdick,
# "The explicit dynamic model and inertial parameters of the PUMA 560 arm",
# Proc. IEEE ICRA 1986, pp. 510-518, as tabulated in the Robotics Toolbox
# for MATLAB model mdl_puma560akb (P. Corke). Rotor inertias and gear ratios
# are AKB's (the toolbox lists negative ratios for joints 1 and 3: that is
# only the motor's direction, we keep magnitudes). AKB gives no friction; the
# motor-referenced viscous (B) and Coulomb (Tc+, Tc-) values are those of
# P. Corke and B. Armstrong-Helouvry, "A search for consensus among model
# parameters reported for the PUMA 560 robot", ICRA 1994, pp. 1608-1613.
# Coulomb levels are converted to the joint side (|G| Tc); viscous damping
# stays on the motor side (rotor_damping, reflected as G^2 B).
#
# One change from the published table: AKB give link 1 only Izz = 0.35
# (Ixx = Iyy = 0), which violates the triangle inequality. Link 1 turns only
# about z_1, so Ixx and Iyy never enter the dynamics; we set both to 0.175
# (physical needs Ixx + Iyy >= Izz = 0.35).
name: puma560
title: Unimation PUMA 560 (Armstrong, Khatib, Burdick 1986)
dh_convention: modified
units: {length: m, angle: rad, mass: kg}
references:
  - "B. Armstrong, O. Khatib, J. Burdick, The explicit dynamic model and inertial parameters of the PUMA 560 arm, IEEE ICRA 1986, pp. 510-518"
  - "P. Corke, B. Armstrong-Helouvry, A search for consensus among model parameters reported for the PUMA 560 robot, IEEE ICRA 1994, pp. 1608-1613"
parameters:
  d2: {value: 0.2435, unit: m}
  d3: {value: -0.0934, unit: m}
  a2: {value: 0.4318, unit: m}
  a3: {value: -0.0203, unit: m}
  d4: {value: 0.4331, unit: m}
  m2: {value: 17.4, unit: kg}
  m3: {value: 4.8, unit: kg}
  m4: {value: 0.82, unit: kg}
  m5: {value: 0.34, unit: kg}
  m6: {value: 0.09, unit: kg}
  g0: {value: 9.81, unit: m/s^2}
gravity: [0, 0, -g0]
joints:
  - type: revolute
    dh: {a: 0, alpha: 0, d: 0, theta: q}
    limits: {position: [-2.7925, 2.7925]}
    inertial: {mass: 0, com: [0, 0, 0], inertia: {xx: 0.175, yy: 0.175, zz: 0.35}}
    friction: {coulomb: [62.6111*0.395, 62.6111*0.435]}
    drive: {rotor_inertia: 291e-6, gear_ratio: 62.6111, rotor_damping: 1.48e-3}
  - type: revolute
    dh: {a: 0, alpha: -pi/2, d: d2, theta: q}
    limits: {position: [-3.9270, 0.7854]}
    inertial: {mass: m2, com: [0.068, 0.006, -0.016], inertia: {xx: 0.13, yy: 0.524, zz: 0.539}}
    friction: {coulomb: [107.815*0.126, 107.815*0.071]}
    drive: {rotor_inertia: 409e-6, gear_ratio: 107.815, rotor_damping: 0.817e-3}
  - type: revolute
    dh: {a: a2, alpha: 0, d: d3, theta: q}
    limits: {position: [-0.7854, 3.9270]}
    inertial: {mass: m3, com: [0, -0.070, 0.014], inertia: {xx: 0.066, yy: 0.0125, zz: 0.066}}
    friction: {coulomb: [53.7063*0.132, 53.7063*0.105]}
    drive: {rotor_inertia: 299e-6, gear_ratio: 53.7063, rotor_damping: 1.38e-3}
  - type: revolute
    dh: {a: a3, alpha: pi/2, d: d4, theta: q}
    limits: {position: [-1.9199, 2.9671]}
    inertial: {mass: m4, com: [0, 0, -0.019], inertia: {xx: 1.8e-3, yy: 1.8e-3, zz: 1.3e-3}}
    friction: {coulomb: [76.0364*11.2e-3, 76.0364*16.9e-3]}
    drive: {rotor_inertia: 35e-6, gear_ratio: 76.0364, rotor_damping: 71.2e-6}
  - type: revolute
    dh: {a: 0, alpha: -pi/2, d: 0, theta: q}
    limits: {position: [-1.7453, 1.7453]}
    inertial: {mass: m5, com: [0, 0, 0], inertia: {xx: 0.3e-3, yy: 0.3e-3, zz: 0.4e-3}}
    friction: {coulomb: [71.923*9.26e-3, 71.923*14.5e-3]}
    drive: {rotor_inertia: 35e-6, gear_ratio: 71.923, rotor_damping: 82.6e-6}
  - type: revolute
    dh: {a: 0, alpha: pi/2, d: 0, theta: q}
    limits: {position: [-4.6426, 4.6426]}
    inertial: {mass: m6, com: [0, 0, 0.032], inertia: {xx: 0.15e-3, yy: 0.15e-3, zz: 0.04e-3}}
    friction: {coulomb: [76.686*3.96e-3, 76.686*10.5e-3]}
    drive: {rotor_inertia: 35e-6, gear_ratio: 76.686, rotor_damping: 36.7e-6}
