articula: 1
figure:
  links:
    - name: base
      meshes: [{shape: sphere, radius: 0}]
