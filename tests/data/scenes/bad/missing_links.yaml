articula: 1
figure:
  dh_convention: modified
