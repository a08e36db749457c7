articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: left_finger
      joint: {name: finger_joint, type: prismatic, axis: [0, 1, 0]}
    - name: knuckle
      parent: base
      joint: {type: revolute, axis: [0, 0, 1], mimic: {joint: finger_joint}}
