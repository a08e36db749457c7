# Every kind of camera on one small arm (tests/golden/cameras_test.cpp): a fixed one, one keyed
# in position and field of view, an orbit over the clip, one riding on the tool with a marker on
# its axis, and the automatic one.
articula: 1
units: {length: m, angle: deg}
figure:
  links:
    - name: base
      meshes: [{shape: box, size: [0.3, 0.3, 0.1], origin: [0, 0, 0.05], color: "#4c566a"}]
    - name: turn
      joint: {type: revolute, axis: [0, 0, 1], outer_frame: {origin: [0, 0, 0.1]}}
      meshes: [{shape: cylinder, radius: 0.06, from: [0, 0, 0], to: [0, 0, 0.4], color: "#5e81ac"}]
    - name: arm
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0, 0.4]}}
      meshes: [{shape: capsule, radius: 0.04, from: [0, 0, 0], to: [0.4, 0, 0], color: "#d8dee9"}]
    - name: tool
      joint: {type: fixed, outer_frame: {origin: [0.4, 0, 0], rpy: [0, 90, 0]}}
      meshes: [{shape: cylinder, radius: 0.03, from: [0, 0, 0], to: [0, 0, 0.05], color: "#bf616a"}]
    - name: marker
      joint: {type: fixed, outer_frame: {origin: [0, 0, 0.3]}}
      meshes: [{shape: sphere, radius: 0.02, color: "#ebcb8b"}]
animation:
  fps: 10
  duration: 2
  keyframes:
    - {t: 0, pose: {turn: 0, arm: 0}}
    - {t: 1, pose: {turn: 60, arm: -30}}
    - {t: 2, pose: {turn: 120, arm: 20}}
cameras:
  still: {position: [1.6, -1.2, 1.0], target: [0.1, 0, 0.4], fov: 40}
  dolly:
    interpolation: linear
    keys:
      - {t: 0, position: [1.6, -1.2, 1.0], fov: 40, target: [0.1, 0, 0.4]}
      - {t: 1, position: [1.0, -0.8, 0.7], fov: 30, target: [0.2, 0, 0.4]}
      - {t: 2, position: [1.6, -1.2, 1.0], fov: 45, target: [0.1, 0, 0.4]}
  turntable: {orbit: {target: [0, 0, 0.4], distance: 2, elevation: 25, azimuth: [0, 360]}}
  wrist: {link: tool, origin: [0, 0, 0.06], fov: 60}
  automatic: auto
