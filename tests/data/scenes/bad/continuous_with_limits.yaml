articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: wheel
      joint: {type: continuous, axis: [0, 1, 0], limits: [-180, 180]}
