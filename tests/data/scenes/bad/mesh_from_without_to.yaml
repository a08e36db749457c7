articula: 1
figure:
  links:
    - name: base
      meshes: [{shape: cylinder, radius: 0.05, from: [0, 0, 0]}]
