articula: 1
units: {angle: rads}
figure:
  links:
    - name: base
