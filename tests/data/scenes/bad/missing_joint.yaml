articula: 1
figure:
  links:
    - name: base
    - name: arm
      meshes: [{shape: sphere, radius: 0.1}]
