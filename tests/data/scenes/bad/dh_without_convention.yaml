articula: 1
figure:
  links:
    - name: base
    - name: arm
      joint: {type: revolute, dh: {a: 0.3, alpha: 0, d: 0, theta: 0}}
