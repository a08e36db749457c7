# The Stanford arm (RRPRRR), standard DH after R. Paul, Stanford AIM-177 (1972), as modelled in
# Corke's Robotics Toolbox. Joint 3 is prismatic: its boom slides through the sleeve on link 2.
# For a prismatic joint the table's d is the constant part and the joint variable is added to it.
articula: 1
units: {length: m, angle: deg}
figure:
  dh_convention: standard
  links:
    - name: base
      meshes:
        - {shape: box, size: [0.4, 0.4, 0.06], origin: [0, 0, 0.03], color: "#4c566a"}
        - {shape: cylinder, radius: 0.08, from: [0, 0, 0.06], to: [0, 0, 0.36], color: "#d8dee9"}
    - name: waist
      joint: {type: revolute, dh: {theta: 0, d: 0.412, a: 0, alpha: -90}, limits: [-170, 170]}
      meshes:
        - {shape: cylinder, radius: 0.09, from: [0, 0.06, 0], to: [0, -0.05, 0], color: "#d8dee9"}
        - {shape: cylinder, radius: 0.07, from: [0, 0, -0.09], to: [0, 0, 0.2], color: "#ebcb8b"}
    - name: shoulder
      joint: {type: revolute, dh: {theta: 0, d: 0.154, a: 0, alpha: 90}, limits: [-170, 170]}
      meshes:
        - {shape: box, size: [0.14, 0.14, 0.42], origin: [0.0203, 0, 0.05], color: "#5e81ac"}
    - name: boom
      joint: {type: prismatic, dh: {theta: -90, d: 0, a: 0.0203, alpha: 0}, limits: [0.3048, 1.27]}
      meshes:
        - {shape: cylinder, radius: 0.04, from: [-0.0203, 0, -1.05], to: [-0.0203, 0, -0.03], color: "#e5e9f0"}
        - {shape: sphere, radius: 0.05, color: "#bf616a"}
    - name: wrist_roll
      joint: {type: revolute, dh: {theta: 0, d: 0, a: 0, alpha: -90}, limits: [-170, 170]}
      meshes:
        - {shape: cylinder, radius: 0.035, from: [0, 0, -0.05], to: [0, 0, 0.05], color: "#ebcb8b"}
    - name: wrist_pitch
      joint: {type: revolute, dh: {theta: 0, d: 0, a: 0, alpha: 90}, limits: [-90, 90]}
      meshes:
        - {shape: cylinder, radius: 0.03, from: [0, 0, 0.0], to: [0, 0, 0.1], color: "#d8dee9"}
    - name: flange
      joint: {type: revolute, dh: {theta: 0, d: 0.263, a: 0, alpha: 0}, limits: [-170, 170]}
      meshes:
        - {shape: cylinder, radius: 0.035, from: [0, 0, -0.16], to: [0, 0, -0.02], color: "#d8dee9"}
        - {shape: box, size: [0.02, 0.1, 0.05], origin: [0, 0, 0.0], color: "#bf616a"}
animation:
  fps: 30
  duration: 4
  channels:
    - joint: boom
      interpolation: bezier
      keys:
        - {t: 0, v: 0.4, out: [0.6, 0]}
        - {t: 2, v: 1.1, in: [-0.6, 0], out: [0.6, 0]}
        - {t: 4, v: 0.4, in: [-0.6, 0]}
    - joint: waist
      keys: [[0, -30], [2, 40], [4, -30]]
    - joint: shoulder
      interpolation: linear
      keys: [[0, 80], [1, 60], [3, 100], [4, 80]]
    - joint: wrist_pitch
      keys: [[0, 0], [2, 60], [4, 0]]
