articula: 1
figure:
  links:
    - name: base
    - name: arm
      joint: {type: revolute, outer_frame: {origin: [0, 0, 0.3]}}
