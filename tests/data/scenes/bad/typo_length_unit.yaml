articula: 1
units: {length: mn}
figure:
  links:
    - name: base
