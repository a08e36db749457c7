articula: 1
figure:
  links:
    - name: base
    - name: arm
      joint: {axis: [0, 0, 1]}
