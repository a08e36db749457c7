articula: 1
figure:
  links: []
