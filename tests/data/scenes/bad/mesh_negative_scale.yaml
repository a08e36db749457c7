articula: 1
figure:
  links:
    - name: base
      meshes: [{shape: box, size: [1, 1, 1]}, {file: meshes/box.stl, scale: [1, -1, 1]}]
