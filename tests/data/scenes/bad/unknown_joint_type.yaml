articula: 1
figure:
  links:
    - name: base
    - name: arm
      joint: {type: revolut, axis: [0, 0, 1]}
