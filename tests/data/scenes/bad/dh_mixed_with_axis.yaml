articula: 1
figure:
  dh_convention: modified
  links:
    - name: base
    - name: arm
      joint: {type: revolute, dh: {a: 0.3, alpha: 0, d: 0, theta: 0}, axis: [0, 0, 1]}
