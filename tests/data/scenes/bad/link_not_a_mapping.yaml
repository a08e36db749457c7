articula: 1
figure:
  links:
    - base
