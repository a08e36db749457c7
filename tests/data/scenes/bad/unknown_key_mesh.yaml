articula: 1
figure:
  links:
    - name: base
      meshes: [{shape: sphere, radius: 0.1, colour: [1, 0, 0]}]
