articula: 1
figure:
  root: {axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], rpy: [0, 0, 90]}
  links:
    - name: base
