articula: 1
figure:
  links:
    - name: base
camera: {projection: orthografic, height: 2}
