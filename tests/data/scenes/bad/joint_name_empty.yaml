articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: upper_arm
      joint: {name: "", type: revolute, axis: [0, 0, 1]}
