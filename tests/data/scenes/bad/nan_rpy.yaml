articula: 1
figure:
  root: {rpy: [0, .nan, 0]}
  links:
    - name: base
