articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: upper_arm
      joint: {name: shoulder_pan_joint, type: revolute, axis: [0, 0, 1]}
animation:
  keyframes:
    - {t: 0, pose: {shoulder_pan_jiont: 10}}
