articula: 1
figure:
  links:
    - name: base
      meshes: [{shape: cube, size: [1, 1, 1]}]
