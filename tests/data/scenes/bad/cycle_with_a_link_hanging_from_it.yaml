articula: 1
figure:
  links:
    - name: base
    - {name: hand, parent: upper, joint: {type: fixed}}
    - {name: upper, parent: lower, joint: {type: fixed}}
    - {name: lower, parent: upper, joint: {type: fixed}}
