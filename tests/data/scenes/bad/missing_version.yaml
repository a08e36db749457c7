figure:
  links:
    - name: base
