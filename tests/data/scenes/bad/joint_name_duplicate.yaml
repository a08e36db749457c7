articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: upper_arm
      joint: {name: shoulder, type: revolute, axis: [0, 0, 1]}
    - name: shoulder
      joint: {type: revolute, axis: [0, 1, 0]}
