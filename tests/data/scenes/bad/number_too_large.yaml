articula: 1
figure:
  dh_convention: standard
  links:
    - name: base
    - name: arm
      joint: {type: prismatic, dh: {a: 0, alpha: 0, d: 1e300, theta: 0}}
units: {angle: deg}  # last, so that the lines above keep their numbers
