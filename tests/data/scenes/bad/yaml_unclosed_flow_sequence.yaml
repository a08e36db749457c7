articula: 1
figure:
  links: [{name: base}, {name: arm, joint: {type: fixed}}
