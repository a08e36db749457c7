articula: 1
figure:
  links:
    - name: base
      meshes: [{file: meshes/empty.stl, shape: box}]
