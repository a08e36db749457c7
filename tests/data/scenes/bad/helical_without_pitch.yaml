articula: 1
figure:
  links:
    - name: base
    - name: lead_screw_nut
      joint: {type: helical, axis: [0, 0, 1]}
