articula: 1
figure:
  links:
    - name: base
    - name: shoulder
      joint: {type: revolute, axis: [0, 0, 1]}
animation:
  channels:
    - joint: shoulder
      keys: [[0, 0], {t: 1, v: 45, interpolation: linaer}, [2, 0]]
units: {angle: deg}  # last, so that the lines above keep their numbers
