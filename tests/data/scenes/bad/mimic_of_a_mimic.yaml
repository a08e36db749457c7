articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: left_finger
      joint: {name: finger_joint, type: prismatic, axis: [0, 1, 0]}
    - name: right_finger
      parent: base
      joint: {name: right_joint, type: prismatic, axis: [0, -1, 0], mimic: {joint: finger_joint}}
    - name: third_finger
      parent: base
      joint: {type: prismatic, axis: [1, 0, 0], mimic: {joint: right_joint, multiplier: 2}}
