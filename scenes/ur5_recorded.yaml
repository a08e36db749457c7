# The UR5 of ur5.yaml with its ROS joint names, playing back a recorded trajectory
# (ur5_recorded.json, the JSON form of trajectory_msgs/JointTrajectory: radians and seconds,
# whatever the units below). The wrist's last joint is key-framed on top of the recording.
articula: 1
units: {length: m, angle: deg}
figure:
  dh_convention: standard
  links:
    - name: base
      meshes:
        - {file: ../assets/arm_base.stl, scale: 0.001, origin: [0, 0, -0.1]}   # a plinth from assets/
        - {shape: cylinder, radius: 0.075, from: [0, 0, 0.0], to: [0, 0, 0.06], color: "#3b4252"}
        - {shape: cylinder, radius: 0.06, from: [0, 0, 0.0], to: [0, 0, 0.12], color: "#9aa5b1"}
    - name: shoulder_pan
      joint: {name: shoulder_pan_joint, type: revolute, dh: {theta: 0, d: 0.089159, a: 0, alpha: 90}, limits: [-360, 360]}
      meshes:
        - {shape: cylinder, radius: 0.06, from: [0, 0, -0.07], to: [0, 0, 0.14], color: "#5e81ac"}
    - name: shoulder_lift
      joint: {name: shoulder_lift_joint, type: revolute, dh: {theta: 0, d: 0, a: -0.425, alpha: 0}, limits: [-360, 360]}
      meshes:
        - {shape: cylinder, radius: 0.045, from: [0.425, 0, 0.135], to: [0, 0, 0.135], color: "#d8dee9"}
        - {shape: cylinder, radius: 0.055, from: [0, 0, 0.04], to: [0, 0, 0.17], color: "#5e81ac"}
    - name: elbow
      joint: {name: elbow_joint, type: revolute, dh: {theta: 0, d: 0, a: -0.39225, alpha: 0}, limits: [-360, 360]}
      meshes:
        - {shape: cylinder, radius: 0.035, from: [0.39225, 0, 0.025], to: [0, 0, 0.025], color: "#d8dee9"}
        - {shape: cylinder, radius: 0.045, from: [0, 0, -0.01], to: [0, 0, 0.11], color: "#5e81ac"}
    - name: wrist_1
      joint: {name: wrist_1_joint, type: revolute, dh: {theta: 0, d: 0.10915, a: 0, alpha: 90}, limits: [-360, 360]}
      meshes:
        - {shape: cylinder, radius: 0.045, from: [0, 0, -0.05], to: [0, 0, 0.06], color: "#5e81ac"}
    - name: wrist_2
      joint: {name: wrist_2_joint, type: revolute, dh: {theta: 0, d: 0.09465, a: 0, alpha: -90}, limits: [-360, 360]}
      meshes:
        - {shape: cylinder, radius: 0.045, from: [0, 0, -0.05], to: [0, 0, 0.05], color: "#5e81ac"}
    - name: wrist_3
      joint: {name: wrist_3_joint, type: revolute, dh: {theta: 0, d: 0.0823, a: 0, alpha: 0}, limits: [-360, 360]}
      meshes:
        - {shape: cylinder, radius: 0.04, from: [0, 0, -0.03], to: [0, 0, 0.0], color: "#bf616a"}
  end_effector: {link: wrist_3}
animation:
  fps: 30
  trajectory: ur5_recorded.json     # linear between samples; {file: F, interpolation: KIND} for another
  channels:
    - {joint: wrist_3_joint, interpolation: linear, keys: [[0, 0], [4, 360]]}
