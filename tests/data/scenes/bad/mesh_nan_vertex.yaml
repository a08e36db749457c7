articula: 1
figure:
  links:
    - name: base
      meshes: [{file: meshes/nan_vertex.obj}]
