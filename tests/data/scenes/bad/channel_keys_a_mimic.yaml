articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: left_finger
      joint: {name: finger_joint, type: prismatic, axis: [0, 1, 0]}
    - name: right_finger
      parent: base
      joint: {type: prismatic, axis: [0, -1, 0], mimic: {joint: finger_joint}}
animation:
  channels:
    - {joint: right_finger, keys: [[0, 0], [1, 0.02]]}
