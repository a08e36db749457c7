articula: 1
figure:
  links:
    - name: base
    - name: ""
      joint: {type: fixed}
