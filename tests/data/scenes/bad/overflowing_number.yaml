articula: 1
figure:
  root: {origin: [0, 0, 1e999]}
  links:
    - name: base
