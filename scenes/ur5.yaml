# Universal Robots UR5 (CB3) from its maker's standard-DH table (see docs/scene-format.md).
# Row i: theta_i (the joint variable is added), d_i, a_i, alpha_i. Lengths in metres, angles in degrees.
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
      joint: {type: revolute, dh: {theta: 0, d: 0.089159, a: 0, alpha: 90}, limits: [-360, 360]}
      meshes:
        - {shape: cylinder, radius: 0.06, from: [0, 0, -0.07], to: [0, 0, 0.14], color: "#5e81ac"}
    - name: shoulder_lift
      joint: {type: revolute, dh: {theta: 0, d: 0, a: -0.425, alpha: 0}, limits: [-360, 360]}
      meshes:
        - {shape: cylinder, radius: 0.045, from: [0.425, 0, 0.135], to: [0, 0, 0.135], color: "#d8dee9"}
        - {shape: cylinder, radius: 0.055, from: [0, 0, 0.04], to: [0, 0, 0.17], color: "#5e81ac"}
    - name: elbow
      joint: {type: revolute, dh: {theta: 0, d: 0, a: -0.39225, alpha: 0}, limits: [-360, 360]}
      meshes:
        - {shape: cylinder, radius: 0.035, from: [0.39225, 0, 0.025], to: [0, 0, 0.025], color: "#d8dee9"}
        - {shape: cylinder, radius: 0.045, from: [0, 0, -0.01], to: [0, 0, 0.11], color: "#5e81ac"}
    - name: wrist_1
      joint: {type: revolute, dh: {theta: 0, d: 0.10915, a: 0, alpha: 90}, limits: [-360, 360]}
      meshes:
        - {shape: cylinder, radius: 0.045, from: [0, 0, -0.05], to: [0, 0, 0.06], color: "#5e81ac"}
    - name: wrist_2
      joint: {type: revolute, dh: {theta: 0, d: 0.09465, a: 0, alpha: -90}, limits: [-360, 360]}
      meshes:
        - {shape: cylinder, radius: 0.045, from: [0, 0, -0.05], to: [0, 0, 0.05], color: "#5e81ac"}
    - name: wrist_3
      joint: {type: revolute, dh: {theta: 0, d: 0.0823, a: 0, alpha: 0}, limits: [-360, 360]}
      meshes:
        - {shape: cylinder, radius: 0.04, from: [0, 0, -0.03], to: [0, 0, 0.0], color: "#bf616a"}
  end_effector: {link: wrist_3}
animation:
  fps: 30
  duration: 4
  loop: true
  interpolation: catmull-rom
  extrapolation: cycle
  keyframes:
    - {t: 0, pose: {shoulder_pan: 0,   shoulder_lift: -90, elbow: 90,  wrist_1: -90, wrist_2: -90, wrist_3: 0}}
    - {t: 1, pose: {shoulder_pan: 60,  shoulder_lift: -60, elbow: 60,  wrist_1: -90, wrist_2: -90, wrist_3: 90}}
    - {t: 2, pose: {shoulder_pan: 90,  shoulder_lift: -100, elbow: 120, wrist_1: -110, wrist_2: -60, wrist_3: 180}}
    - {t: 3, pose: {shoulder_pan: 30,  shoulder_lift: -120, elbow: 100, wrist_1: -70, wrist_2: -90, wrist_3: 90}}
    - {t: 4, pose: {shoulder_pan: 0,   shoulder_lift: -90, elbow: 90,  wrist_1: -90, wrist_2: -90, wrist_3: 0}}
# Four views of the same clip: `articula render scenes/ur5.yaml` uses the first, `--camera wrist`
# another, `--camera all` each into out/ur5/<camera>/ (docs/scene-format.md, "Camera").
cameras:
  three_quarter: auto                                     # frames the arm over the whole clip
  turntable: {orbit: {azimuth: [-50, 310], elevation: 20}}  # once round while the arm moves
  dolly:                                                  # in and out again, keyed like the joints
    keys:
      - {t: 0, position: [2.0, -1.6, 1.2], target: [0.05, 0, 0.4], fov: 40}
      - {t: 2, position: [1.2, -0.9, 0.8], target: [0.0, 0.1, 0.3], fov: 38}
      - {t: 4, position: [2.0, -1.6, 1.2], target: [0.05, 0, 0.4], fov: 40}
  wrist: {link: wrist_3, origin: [0, 0.1, -0.12], rpy: [18, 0, 0], fov: 75}   # rides behind the flange, looking past it
