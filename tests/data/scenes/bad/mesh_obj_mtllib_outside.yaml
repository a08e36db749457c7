articula: 1
figure:
  links:
    - name: base
      meshes: [{file: meshes/mtllib_outside.obj}]
