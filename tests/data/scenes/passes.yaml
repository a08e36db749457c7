# The scene of tests/cli/passes_test.cpp: a camera at (0, 0, 1) looking along +x at a board whose
# front face is square to the view at x = 2.9 (planar depth 2.9 m wherever it shows), a ball
# centred on its link's origin in front of it, and a turning paddle. Frames 0-9.
articula: 1
units: {angle: deg}
camera: {position: [0, 0, 1], target: [5, 0, 1], up: [0, 0, 1], fov: 40}
figure:
  links:
    - name: board
      meshes: [{shape: box, size: [0.2, 1.6, 1.2], origin: [3, 0, 1], color: "#4c566a"}]
    - name: ball
      joint: {type: fixed, outer_frame: {origin: [2.5, 0.3, 1.2]}}
      meshes: [{shape: sphere, radius: 0.1, color: "#d08770"}]
    - name: paddle
      parent: board
      joint: {type: revolute, axis: [1, 0, 0], outer_frame: {origin: [2.6, -0.4, 0.8]}}
      meshes: [{shape: box, size: [0.05, 0.3, 0.08], origin: [0, 0.1, 0], color: "#a3be8c"}]
animation:
  fps: 10
  duration: 1
  channels:
    - {joint: paddle, interpolation: linear, keys: [[0, 0], [1, 90]]}
