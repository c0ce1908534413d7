# A SCARA arm (RRPR) in the standard (Paul) DH convention, after the SCARA
# example of M. W. Spong, S. Hutchinson, M. Vidyasagar, "Robot Modeling and
# Control", 2006, Example 3.3.2 (alpha_2 = pi, prismatic joint 3 moving down).
# Dimensions and masses are those of a typical 0.6 m reach SCARA (illustrative
# values, not a particular product). Links 1 and 2 are bars along x_i
# (Iyy = Izz = m a^2/12, a small Ixx for their width), the quill (link 3) a
# rod along z_3, the tool flange a small cylinder.
name: scara
title: SCARA RRPR arm (Spong, Hutchinson, Vidyasagar 2006, Ex. 3.3.2)
dh_convention: standard
references:
  - "M. W. Spong, S. Hutchinson, M. Vidyasagar, Robot Modeling and Control, Wiley 2006, Example 3.3.2 (SCARA)"
parameters:
  d1: {value: 0.4, unit: m, doc: "height of joint 2's plane"}
  a1: {value: 0.325, unit: m}
  a2: {value: 0.275, unit: m}
  d4: {value: 0.05, unit: m, doc: "flange offset below the quill"}
  m1: {value: 6.0, unit: kg}
  m2: {value: 4.0, unit: kg}
  m3: {value: 1.0, unit: kg}
  m4: {value: 0.5, unit: kg}
  g0: {value: 9.81, unit: m/s^2}
gravity: [0, 0, -g0]
task_space: [x, y, z, rz]
joints:
  - type: revolute
    dh: {a: a1, alpha: 0, d: d1, theta: q}
    limits: {position: [-2.5, 2.5], velocity: 6.0, effort: 60}
    inertial: {mass: m1, com: [-a1/2, 0, 0], inertia: {xx: 0.002, yy: m1*a1**2/12, zz: m1*a1**2/12}}
    friction: {viscous: 0.3, coulomb: [0.8, 0.9]}
  - type: revolute
    dh: {a: a2, alpha: pi, d: 0, theta: q}
    limits: {position: [-2.5, 2.5], velocity: 6.0, effort: 30}
    inertial: {mass: m2, com: [-a2/2, 0, 0], inertia: {xx: 0.001, yy: m2*a2**2/12, zz: m2*a2**2/12}}
    friction: {viscous: 0.2, coulomb: 0.5}
  - type: prismatic
    dh: {a: 0, alpha: 0, d: q, theta: 0}
    limits: {position: [0.0, 0.3], velocity: 1.0, effort: 200}
    inertial: {mass: m3, com: [0, 0, -0.1], inertia: {xx: 0.0034, yy: 0.0034, zz: 0.0002}}
    friction: {viscous: 5.0, coulomb: 2.0}
  - type: revolute
    dh: {a: 0, alpha: 0, d: d4, theta: q}
    limits: {position: [-6.28, 6.28], velocity: 10.0, effort: 5}
    inertial: {mass: m4, com: [0, 0, -0.02], inertia: {xx: 0.0003, yy: 0.0003, zz: 0.0002}}
    friction: {viscous: 0.01, coulomb: 0.05}
