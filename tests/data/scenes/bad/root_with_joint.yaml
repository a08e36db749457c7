articula: 1
figure:
  links:
    - name: base
      joint: {type: revolute, axis: [0, 0, 1]}
