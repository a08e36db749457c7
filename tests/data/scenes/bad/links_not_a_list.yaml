articula: 1
figure:
  links: {name: base}
