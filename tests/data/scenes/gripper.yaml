# A small arm with named joints, a continuous wrist and a mimic finger, for the tests of joint
# names (pose --joints by name, mimics following their source) and recorded trajectories.
articula: 1
units: {length: m, angle: deg}
figure:
  links:
    - name: base
      meshes: [{shape: box, size: [0.2, 0.2, 0.05], origin: [0, 0, 0.025]}]
    - name: upper_arm
      joint: {name: shoulder_pan_joint, type: revolute, axis: [0, 0, 1], limits: [-90, 90], outer_frame: {origin: [0, 0, 0.05]}}
      meshes: [{shape: cylinder, radius: 0.03, from: [0, 0, 0], to: [0, 0, 0.3]}]
    - name: wrist
      joint: {name: wrist_joint, type: continuous, axis: [0, 0, 1], outer_frame: {origin: [0, 0, 0.3]}}
      meshes: [{shape: box, size: [0.1, 0.04, 0.02]}]
    - name: left_finger
      joint: {name: finger_joint, type: prismatic, axis: [0, 1, 0], limits: [0, 0.04]}
      meshes: [{shape: box, size: [0.01, 0.01, 0.06], origin: [0, 0, 0.03]}]
    - name: right_finger
      parent: wrist
      joint: {name: right_finger_joint, type: prismatic, axis: [0, -1, 0], mimic: {joint: finger_joint}}
      meshes: [{shape: box, size: [0.01, 0.01, 0.06], origin: [0, 0, 0.03]}]
animation:
  interpolation: linear
  keyframes:
    - {t: 0, pose: {shoulder_pan_joint: 0, wrist_joint: 0, finger_joint: 0}}
    - {t: 2, pose: {shoulder_pan_joint: 60, wrist_joint: 360, finger_joint: 0.04}}
