articula: 1
figure:
  links:
    - name: base
    - {name: Oberarm, joint: {type: fixed}}
    - {name: Ellbögen, parent: Oberarn, joint: {type: fixed}}
