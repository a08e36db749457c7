articula: 1
figure:
  dh_convention: standard
  links:
    - name: base
    - name: arm
      joint: {type: revolute, dh: {a: .inf, alpha: 0, d: 0, theta: 0}}
