articula: 1
figure:
  links:
    - name: base
      meshes: [{shape: spere, radius: 0.1}]
