articula: 1
figure:
  links:
    - name: base
      meshes: [{file: meshes/loop_a}]
