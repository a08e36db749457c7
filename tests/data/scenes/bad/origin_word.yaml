articula: 1
figure:
  root: {origin: [0, zero, 1]}
  links:
    - name: base
