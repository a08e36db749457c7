articula: 1
figure:
  links:
    - name: base
      meshes: [{shape: sphere, radius: 0.1, color: [1.5, 0.5, 0]}]
