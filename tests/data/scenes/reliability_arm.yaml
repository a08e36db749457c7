# A small valid scene for tests/cli/reliability_test.cpp and the command lines of the bad corpus
# (bad/*.args): built-in shapes only, 2 s at 30 fps, not looping: frames 0-60.
articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
      meshes: [{shape: box, size: [0.3, 0.3, 0.1], origin: [0, 0, 0.05], color: "#4c566a"}]
    - name: shoulder
      joint: {type: revolute, axis: [0, 0, 1], outer_frame: {origin: [0, 0, 0.1]}}
      meshes: [{shape: cylinder, radius: 0.05, from: [0, 0, 0], to: [0, 0, 0.4], color: "#5e81ac"}]
    - name: elbow
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0, 0.4]}, limits: [-120, 120]}
      meshes: [{shape: capsule, radius: 0.04, from: [0, 0, 0], to: [0.35, 0, 0], color: "#d08770"}]
animation:
  fps: 30
  duration: 2
  channels:
    - {joint: shoulder, interpolation: linear, keys: [[0, 0], [2, 180]]}
    - {joint: elbow, keys: [[0, -30], [1, 45], [2, -30]]}
