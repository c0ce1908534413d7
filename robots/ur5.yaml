# written by: python -m generator import .venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf --tip tool0 --out robots/ur5.yaml
# origin joint form; edit freely, or re-run the command
name: ur5
title: "ur5 (imported from ur5_robot.urdf)"
references:
  - "imported from example-robot-data/robots/ur_description/urdf/ur5_robot.urdf, sha256 cede880fc2a987ef9dd23bbcda3e0ad1e7b1df8b58d638d100cfbff8ebc806cb"
parameters:
  shoulder_pan_z: {value: 0.089159, unit: m, doc: "joint shoulder_pan_joint origin z"}
  shoulder_m: {value: 3.7, unit: kg, doc: "mass of link shoulder_link"}
  shoulder_lift_y: {value: 0.13585, unit: m, doc: "joint shoulder_lift_joint origin y"}
  upper_arm_m: {value: 8.393, unit: kg, doc: "mass of link upper_arm_link"}
  elbow_y: {value: -0.1197, unit: m, doc: "joint elbow_joint origin y"}
  elbow_z: {value: 0.425, unit: m, doc: "joint elbow_joint origin z"}
  forearm_m: {value: 2.275, unit: kg, doc: "mass of link forearm_link"}
  wrist_1_z: {value: 0.39225, unit: m, doc: "joint wrist_1_joint origin z"}
  wrist_1_m: {value: 1.219, unit: kg, doc: "mass of link wrist_1_link"}
  wrist_2_y: {value: 0.093, unit: m, doc: "joint wrist_2_joint origin y"}
  wrist_2_m: {value: 1.219, unit: kg, doc: "mass of link wrist_2_link"}
  wrist_3_z: {value: 0.09465, unit: m, doc: "joint wrist_3_joint origin z"}
  wrist_3_m: {value: 0.1879, unit: kg, doc: "mass of link wrist_3_link"}
  tool_y: {value: 0.0823, unit: m, doc: "tool origin y"}
gravity: [0, 0, -9.81]
tool: {xyz: [0, tool_y, 0], rpy: [-pi/2, 0, 0]}
joints:
  - name: shoulder_pan_joint
    type: revolute
    origin: {xyz: [0, 0, shoulder_pan_z], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {position: [-6.28318530718, 6.28318530718], velocity: 3.15, effort: 150}
    inertial:
      mass: shoulder_m
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
      inertia: {xx: 0.010267495893, yy: 0.010267495893, zz: 0.00666, xy: 0, xz: 0, yz: 0}
  - name: shoulder_lift_joint
    type: revolute
    origin: {xyz: [0, shoulder_lift_y, 0], rpy: [0, pi/2, 0]}
    axis: [0, 1, 0]
    limits: {position: [-6.28318530718, 6.28318530718], velocity: 3.15, effort: 150}
    inertial:
      mass: upper_arm_m
      origin: {xyz: [0, 0, 0.28], rpy: [0, 0, 0]}
      inertia: {xx: 0.22689067591, yy: 0.22689067591, zz: 0.0151074, xy: 0, xz: 0, yz: 0}
  - name: elbow_joint
    type: revolute
    origin: {xyz: [0, elbow_y, elbow_z], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    limits: {position: [-3.14159265359, 3.14159265359], velocity: 3.15, effort: 150}
    inertial:
      mass: forearm_m
      origin: {xyz: [0, 0, 0.25], rpy: [0, 0, 0]}
      inertia: {xx: 0.049443313556, yy: 0.049443313556, zz: 0.004095, xy: 0, xz: 0, yz: 0}
  - name: wrist_1_joint
    type: revolute
    origin: {xyz: [0, 0, wrist_1_z], rpy: [0, pi/2, 0]}
    axis: [0, 1, 0]
    limits: {position: [-6.28318530718, 6.28318530718], velocity: 3.2, effort: 28}
    inertial:
      mass: wrist_1_m
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
      inertia: {xx: 0.111172755531, yy: 0.111172755531, zz: 0.21942, xy: 0, xz: 0, yz: 0}
  - name: wrist_2_joint
    type: revolute
    origin: {xyz: [0, wrist_2_y, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {position: [-6.28318530718, 6.28318530718], velocity: 3.2, effort: 28}
    inertial:
      mass: wrist_2_m
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
      inertia: {xx: 0.111172755531, yy: 0.111172755531, zz: 0.21942, xy: 0, xz: 0, yz: 0}
  - name: wrist_3_joint
    type: revolute
    origin: {xyz: [0, 0, wrist_3_z], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    limits: {position: [-6.28318530718, 6.28318530718], velocity: 3.2, effort: 28}
    inertial:
      mass: wrist_3_m
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
      inertia: {xx: 0.0171364731454, yy: 0.0171364731454, zz: 0.033822, xy: 0, xz: 0, yz: 0}
