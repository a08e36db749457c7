articula: 1
figure:
  links:
    - name: base
    - name: arm
      joint: {type: fixed}
animation:
  channels:
    - {joint: arm, keys: [[0, 0], [1, 45]]}
