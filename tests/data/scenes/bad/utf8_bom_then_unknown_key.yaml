articla: 1
figure:
  links: [{name: base}]
