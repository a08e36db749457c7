articula: 1
figure:
  dh_convention: standart
  links:
    - name: base
    - name: arm
      joint: {type: revolute, dh: {a: 0, alpha: 0, d: 0.1, theta: 0}}
