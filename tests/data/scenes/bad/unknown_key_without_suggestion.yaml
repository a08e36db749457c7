articula: 1
figure:
  links:
    - name: base
      mass: 4.5
