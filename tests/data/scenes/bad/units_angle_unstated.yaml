articula: 1
figure:
  links:
    - name: base
    - name: arm
      joint: {type: revolute, axis: [0, 0, 1], outer_frame: {origin: [0, 0, 0.1], rpy: [0, 90, 0]}}
