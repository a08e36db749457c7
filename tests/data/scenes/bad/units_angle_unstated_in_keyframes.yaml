articula: 1
units: {length: mm}
figure:
  links:
    - name: base
    - name: arm
      joint: {type: revolute, axis: [0, 0, 1]}
animation:
  keyframes:
    - {t: 0, pose: {arm: 0}}
    - {t: 1, pose: {arm: 1.57}}
