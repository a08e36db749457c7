articula: 1
units: {length: inch}
figure:
  links:
    - name: base
