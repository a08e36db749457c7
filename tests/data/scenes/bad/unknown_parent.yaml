articula: 1
figure:
  links:
    - name: base
    - name: forearm
      joint: {type: fixed}
    - name: hand
      parent: forarm
      joint: {type: fixed}
