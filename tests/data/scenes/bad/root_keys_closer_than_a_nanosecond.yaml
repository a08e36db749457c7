articula: 1
units: {length: m}
figure:
  links:
    - name: base
animation:
  channels:
    - {root: position.x, interpolation: natural, keys: [[0, 0], [2e-10, 1], [1, 0]]}
