articula: 1
figure:
  links:
    - name: base
      meshes: [{file: meshes/buffer_outside.gltf}]
