articula: 1
figure:
  links:
    - name: base
      parent: arm
    - name: arm
      joint: {type: fixed}
