articula: 1
figure:
  links:
    - name: base
      meshes: [{shape: sphere, radius: 0.1, color: "#12345g"}]
