# A two-link arm with no meshes at all: the automatic camera frames its link origins.
articula: 1
units: {length: m, angle: deg}
figure:
  links:
    - name: base
    - name: arm
      joint: {type: revolute, axis: [0, 0, 1], outer_frame: {origin: [0, 0, 0.5]}}
    - name: tip
      joint: {type: fixed, outer_frame: {origin: [1, 0, 0]}}
animation:
  interpolation: linear
  keyframes:
    - {t: 0, pose: {arm: 0}}
    - {t: 1, pose: {arm: 90}}
