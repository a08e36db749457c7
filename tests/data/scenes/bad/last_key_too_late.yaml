articula: 1
figure:
  links:
    - name: base
    - name: shoulder
      joint: {type: revolute, axis: [0, 0, 1]}
animation:
  fps: 30
  channels:
    - joint: shoulder
      keys: [[0, 0], [1, 45], [1e8, 0]]
units: {angle: deg}  # last, so that the lines above keep their numbers
