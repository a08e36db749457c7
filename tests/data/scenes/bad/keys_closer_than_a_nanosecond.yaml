articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: arm
      joint: {type: revolute, axis: [0, 0, 1]}
animation:
  channels:
    - {joint: arm, keys: [[0, 0], [1e-300, 1], [1, 0]]}
