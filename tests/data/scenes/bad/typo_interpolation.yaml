articula: 1
figure:
  links:
    - name: base
    - name: shoulder
      joint: {type: revolute, axis: [0, 0, 1]}
animation:
  channels:
    - {joint: shoulder, interpolation: catmul-rom, keys: [[0, 0], [1, 45]]}
units: {angle: deg}  # last, so that the lines above keep their numbers
