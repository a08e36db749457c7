articula: 1
figure:
  links:
    - name: base
      meshes: [{origin: [0, 0, 0.1], color: [1, 0, 0]}]
