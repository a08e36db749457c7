articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
camera:
  position: [2, 0, 1]
  target: [0, 0, 0]
  keys:
    - {t: 0, fov: 40}
    - {t: 1e-300, fov: 50}
