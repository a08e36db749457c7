articula: 1
figure:
  links:
    - name: base
      meshes: [{file: meshes/nested_too_deep.gltf}]
