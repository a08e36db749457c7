articula: 1
figure:
  links:
    - name: base
      meshes: [{file: meshes/collada_array_without_count.dae}]
