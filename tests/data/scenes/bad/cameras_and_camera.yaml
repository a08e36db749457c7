articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: shoulder
      joint: {type: revolute, axis: [0, 0, 1], limits: [-90, 90]}
    - name: elbow
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0, 0.3]}}
animation: {duration: 2, keyframes: [{t: 0, pose: {shoulder: 0}}, {t: 2, pose: {shoulder: 90}}]}
camera: {position: [2, 0, 1]}
cameras: {front: {position: [2, 0, 1]}}
