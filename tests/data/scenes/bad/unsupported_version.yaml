articula: 2
figure:
  links:
    - name: base
