articula: 1
figure:
  links:
    - name: base
    - name: shoulder
      joint: {type: revolute, axis: [0, 0, 1]}
animation:
  keyframes:
    - {t: 0, pose: {shoulder: 0}, interpolation: stepp}
    - {t: 1, pose: {shoulder: 45}}
units: {angle: deg}  # last, so that the lines above keep their numbers
