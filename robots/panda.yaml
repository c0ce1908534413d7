# written by: python -m generator import .venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots/panda_description/urdf/panda.urdf --tip panda_link8 --out robots/panda.yaml
# origin joint form; edit freely, or re-run the command
name: panda
title: "panda (imported from panda.urdf)"
references:
  - "imported from example-robot-data/robots/panda_description/urdf/panda.urdf, sha256 63792d2679f22c4e41cda2c4d9d903644e628970ad0656b9eec8485113941555"
parameters:
  joint1_z: {value: 0.333, unit: m, doc: "joint panda_joint1 origin z"}
  link1_m: {value: 4.970684, unit: kg, doc: "mass of link panda_link1"}
  link2_m: {value: 0.646926, unit: kg, doc: "mass of link panda_link2"}
  joint3_y: {value: -0.316, unit: m, doc: "joint panda_joint3 origin y"}
  link3_m: {value: 3.228604, unit: kg, doc: "mass of link panda_link3"}
  joint4_x: {value: 0.0825, unit: m, doc: "joint panda_joint4 origin x"}
  link4_m: {value: 3.587895, unit: kg, doc: "mass of link panda_link4"}
  joint5_x: {value: -0.0825, unit: m, doc: "joint panda_joint5 origin x"}
  joint5_y: {value: 0.384, unit: m, doc: "joint panda_joint5 origin y"}
  link5_m: {value: 1.225946, unit: kg, doc: "mass of link panda_link5"}
  link6_m: {value: 1.666555, unit: kg, doc: "mass of link panda_link6"}
  joint7_x: {value: 0.088, unit: m, doc: "joint panda_joint7 origin x"}
  link7_m: {value: 1.465522, unit: kg, doc: "mass of link panda_link7 (lumped)"}
  tool_z: {value: 0.107, unit: m, doc: "tool origin z"}
gravity: [0, 0, -9.81]
tool: {xyz: [0, 0, tool_z], rpy: [0, 0, 0]}
joints:
  - name: panda_joint1
    type: revolute
    origin: {xyz: [0, 0, joint1_z], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {position: [-2.8973, 2.8973], velocity: 2.175, effort: 87}
    inertial:
      mass: link1_m
      origin: {xyz: [0.003875, 0.002081, -0.04762], rpy: [0, 0, 0]}
      inertia: {xx: 0.70337, yy: 0.70661, zz: 0.009117, xy: -0.000139, xz: 0.006772, yz: 0.019169}
    friction: {viscous: 0.003, coulomb: 0}
  - name: panda_joint2
    type: revolute
    origin: {xyz: [0, 0, 0], rpy: [-pi/2, 0, 0]}
    axis: [0, 0, 1]
    limits: {position: [-1.7628, 1.7628], velocity: 2.175, effort: 87}
    inertial:
      mass: link2_m
      origin: {xyz: [-0.003141, -0.02872, 0.003495], rpy: [0, 0, 0]}
      inertia: {xx: 0.007962, yy: 0.02811, zz: 0.025995, xy: -0.003925, xz: 0.010254, yz: 0.000704}
    friction: {viscous: 0.003, coulomb: 0}
  - name: panda_joint3
    type: revolute
    origin: {xyz: [0, joint3_y, 0], rpy: [pi/2, 0, 0]}
    axis: [0, 0, 1]
    limits: {position: [-2.8973, 2.8973], velocity: 2.175, effort: 87}
    inertial:
      mass: link3_m
      origin: {xyz: [0.027518, 0.039252, -0.066502], rpy: [0, 0, 0]}
      inertia: {xx: 0.037242, yy: 0.036155, zz: 0.01083, xy: -0.004761, xz: -0.011396, yz: -0.012805}
    friction: {viscous: 0.003, coulomb: 0}
  - name: panda_joint4
    type: revolute
    origin: {xyz: [joint4_x, 0, 0], rpy: [pi/2, 0, 0]}
    axis: [0, 0, 1]
    limits: {position: [-3.0718, -0.0698], velocity: 2.175, effort: 87}
    inertial:
      mass: link4_m
      origin: {xyz: [-0.05317, 0.104419, 0.027454], rpy: [0, 0, 0]}
      inertia: {xx: 0.025853, yy: 0.019552, zz: 0.028323, xy: 0.007796, xz: -0.001332, yz: 0.008641}
    friction: {viscous: 0.003, coulomb: 0}
  - name: panda_joint5
    type: revolute
    origin: {xyz: [joint5_x, joint5_y, 0], rpy: [-pi/2, 0, 0]}
    axis: [0, 0, 1]
    limits: {position: [-2.8973, 2.8973], velocity: 2.61, effort: 12}
    inertial:
      mass: link5_m
      origin: {xyz: [-0.011953, 0.041065, -0.038437], rpy: [0, 0, 0]}
      inertia: {xx: 0.035549, yy: 0.029474, zz: 0.008627, xy: -0.002117, xz: -0.004037, yz: 0.000229}
    friction: {viscous: 0.003, coulomb: 0}
  - name: panda_joint6
    type: revolute
    origin: {xyz: [0, 0, 0], rpy: [pi/2, 0, 0]}
    axis: [0, 0, 1]
    limits: {position: [-0.0175, 3.7525], velocity: 2.61, effort: 12}
    inertial:
      mass: link6_m
      origin: {xyz: [0.060149, -0.014117, -0.010517], rpy: [0, 0, 0]}
      inertia: {xx: 0.001964, yy: 0.004354, zz: 0.005433, xy: 0.000109, xz: -0.001158, yz: 0.000341}
    friction: {viscous: 0.003, coulomb: 0}
  - name: panda_joint7
    type: revolute
    origin: {xyz: [joint7_x, 0, 0], rpy: [pi/2, 0, 0]}
    axis: [0, 0, 1]
    limits: {position: [-2.8973, 2.8973], velocity: 2.61, effort: 12}
    inertial:
      mass: link7_m
      origin: {xyz: [0.001756101492395339, 0.001388201581867619, 0.0991564429834557], rpy: [0, 0, 0]}
      inertia: {xx: 0.01639604160286676, yy: 0.01397340252488091, zz: 0.006675308242358673, xy: 0.0003949639647318427, xz: -0.0007101156156540997, yz: -0.0010538087685085856}
    friction: {viscous: 0.003, coulomb: 0}
