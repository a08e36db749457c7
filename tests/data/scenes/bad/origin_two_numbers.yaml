articula: 1
figure:
  root: {origin: [0, 1]}
  links:
    - name: base
