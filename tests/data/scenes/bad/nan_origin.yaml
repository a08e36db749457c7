articula: 1
figure:
  root: {origin: [0, .nan, 0]}
  links:
    - name: base
