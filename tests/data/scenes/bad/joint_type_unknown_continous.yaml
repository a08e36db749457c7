articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: wheel
      joint: {type: continous, axis: [0, 1, 0]}
