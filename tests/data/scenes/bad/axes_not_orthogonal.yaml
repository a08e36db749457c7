articula: 1
figure:
  links:
    - name: base
    - name: arm
      joint:
        type: revolute
        axis: [0, 0, 1]
        outer_frame: {axes: [[1, 0, 0], [0.6, 0.8, 0], [0, 0, 1]]}
