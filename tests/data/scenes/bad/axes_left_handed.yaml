articula: 1
figure:
  root: {axes: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}
  links:
    - name: base
