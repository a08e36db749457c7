articula: 1
figure:
  links:
    - name: base
    - name: shoulder
      joint: {type: revolute, axis: [0, 0, 1], limits: [-90, 90]}
    - name: elbow
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0, 0.3]}}
animation:
  channels:
    - joint: shoulder
      keys:
        - [0, 0]
        - [1, 45]
        - [1, 30]
units: {angle: deg}  # last, so that the lines above keep their numbers
