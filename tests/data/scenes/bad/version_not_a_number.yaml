articula: one
figure:
  links:
    - name: base
