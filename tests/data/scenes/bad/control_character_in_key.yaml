articula: 1
figure:
  links:
    - name: base
      "na\e[31mme": arm
