articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: palm
      joint: {name: palm_mount, type: fixed}
    - name: finger
      joint: {type: prismatic, axis: [0, 1, 0], mimic: {joint: palm_mount}}
