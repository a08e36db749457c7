articula: 1
figure:
  links:
    - name: base
    - name: arm
      joint: {type: revolute, axis: [0, 0, 1], limits: [90, -90]}
units: {angle: deg}  # last, so that the lines above keep their numbers
