articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: upper_arm
      joint: {name: shoulder_pan_joint, type: revolute, axis: [0, 0, 1]}
animation:
  channels:
    - {joint: upper_arm, keys: [[0, 0], [1, 45]]}
