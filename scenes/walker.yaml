# A walking figure in the lecture's paired joint coordinates: a tree (pelvis -> torso -> head and
# arms, pelvis -> legs). Each joint gives the parent's outer frame (in the parent's body frame),
# the child's inner frame (in the child's body frame) and the axis u in the outer frame. Body
# frames sit at each segment's centre. x is forward, y left, z up; a positive angle about y
# swings a hanging limb backwards.
articula: 1
units: {length: m, angle: deg}
figure:
  root: {origin: [0, 0, 1.0]}
  links:
    - name: pelvis
      meshes: [{shape: box, size: [0.18, 0.3, 0.12], color: "#5e81ac"}]
    - name: torso
      parent: pelvis
      joint: {type: revolute, axis: [0, 0, 1], outer_frame: {origin: [0, 0, 0.06]}, inner_frame: {origin: [0, 0, -0.26]}, limits: [-45, 45]}
      meshes: [{file: ../assets/figure_torso.dae, origin: [0, 0, -0.26], rpy: [0, 0, 90]}]
    - name: head
      parent: torso
      joint: {type: revolute, axis: [0, 0, 1], outer_frame: {origin: [0, 0, 0.26]}, inner_frame: {origin: [0, 0, -0.14]}}
      meshes: [{shape: cylinder, radius: 0.04, from: [0, 0, -0.14], to: [0, 0, -0.06], color: "#eceff4"},
               {shape: sphere, radius: 0.11, color: "#eceff4"},
               {shape: box, size: [0.04, 0.14, 0.04], origin: [0.1, 0, 0.02], color: "#2e3440"}]
    - name: left_upper_arm
      parent: torso
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0.245, 0.19]}, inner_frame: {origin: [0, 0, 0.14]}, limits: [-90, 90]}
      meshes: [{file: ../assets/figure_limb.ply, origin: [0, 0, 0.14], scale: [1.1, 1.1, 0.933], color: "#a3be8c"}]
    - name: left_forearm
      parent: left_upper_arm
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0, -0.14]}, inner_frame: {origin: [0, 0, 0.13]}, limits: [-140, 0]}
      meshes: [{shape: capsule, radius: 0.042, from: [0, 0, 0.13], to: [0, 0, -0.12], color: "#a3be8c"},
               {shape: sphere, radius: 0.05, origin: [0, 0, -0.17], color: "#eceff4"}]
    - name: left_thigh
      parent: pelvis
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0.100, -0.06]}, inner_frame: {origin: [0, 0, 0.21]}, limits: [-100, 60]}
      meshes: [{file: ../assets/figure_limb.ply, origin: [0, 0, 0.21], scale: [1.5, 1.5, 1.4], color: "#a3be8c"}]
    - name: left_shin
      parent: left_thigh
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0, -0.21]}, inner_frame: {origin: [0, 0, 0.21]}, limits: [0, 140]}
      meshes: [{file: ../assets/figure_limb.ply, origin: [0, 0, 0.21], scale: [1.3, 1.3, 1.4], color: "#a3be8c"}]
    - name: left_foot
      parent: left_shin
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0, -0.21]}, inner_frame: {origin: [-0.05, 0, 0.06]}, limits: [-45, 45]}
      meshes: [{file: ../assets/figure_foot.fbx, origin: [-0.05, 0, 0.06]}]
    - name: right_upper_arm
      parent: torso
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, -0.245, 0.19]}, inner_frame: {origin: [0, 0, 0.14]}, limits: [-90, 90]}
      meshes: [{file: ../assets/figure_limb.ply, origin: [0, 0, 0.14], scale: [1.1, 1.1, 0.933], color: "#d08770"}]
    - name: right_forearm
      parent: right_upper_arm
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0, -0.14]}, inner_frame: {origin: [0, 0, 0.13]}, limits: [-140, 0]}
      meshes: [{shape: capsule, radius: 0.042, from: [0, 0, 0.13], to: [0, 0, -0.12], color: "#d08770"},
               {shape: sphere, radius: 0.05, origin: [0, 0, -0.17], color: "#eceff4"}]
    - name: right_thigh
      parent: pelvis
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, -0.100, -0.06]}, inner_frame: {origin: [0, 0, 0.21]}, limits: [-100, 60]}
      meshes: [{file: ../assets/figure_limb.ply, origin: [0, 0, 0.21], scale: [1.5, 1.5, 1.4], color: "#d08770"}]
    - name: right_shin
      parent: right_thigh
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0, -0.21]}, inner_frame: {origin: [0, 0, 0.21]}, limits: [0, 140]}
      meshes: [{file: ../assets/figure_limb.ply, origin: [0, 0, 0.21], scale: [1.3, 1.3, 1.4], color: "#d08770"}]
    - name: right_foot
      parent: right_shin
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0, -0.21]}, inner_frame: {origin: [-0.05, 0, 0.06]}, limits: [-45, 45]}
      meshes: [{file: ../assets/figure_foot.fbx, origin: [-0.05, 0, 0.06]}]
animation:
  fps: 30
  duration: 2.4
  loop: false
  extrapolation: cycle
  interpolation: catmull-rom
  channels:
    - {root: position.x, interpolation: linear, extrapolation: cycle-offset, keys: [[0, -0.6], [1.2, 0.6]]}
    - {root: position.z, keys: [[0, 0.975], [0.3, 0.995], [0.6, 0.975], [0.9, 0.995], [1.2, 0.975]]}
    - {joint: torso, keys: [[0, -8], [0.6, 8], [1.2, -8]]}
    - {joint: head, keys: [[0, 6], [0.6, -6], [1.2, 6]]}
    - {joint: left_thigh, keys: [[0, -25], [0.3, -5], [0.6, 20], [0.9, 0], [1.2, -25]]}
    - {joint: left_shin, interpolation: monotone, keys: [[0, 5], [0.3, 10], [0.6, 20], [0.8, 60], [1, 25], [1.2, 5]]}
    - {joint: left_foot, keys: [[0, -5], [0.3, 5], [0.6, 15], [0.8, -10], [1.2, -5]]}
    - {joint: left_upper_arm, keys: [[0, 20], [0.6, -20], [1.2, 20]]}
    - {joint: left_forearm, keys: [[0, -25], [0.6, -35], [1.2, -25]]}
    - {joint: right_thigh, keys: [[0, 20], [0.3, 0], [0.6, -25], [0.9, -5], [1.2, 20]]}
    - {joint: right_shin, interpolation: monotone, keys: [[0, 20], [0.2, 60], [0.4, 25], [0.6, 5], [0.9, 10], [1.2, 20]]}
    - {joint: right_foot, keys: [[0, 15], [0.2, -10], [0.6, -5], [0.9, 5], [1.2, 15]]}
    - {joint: right_upper_arm, keys: [[0, -20], [0.6, 20], [1.2, -20]]}
    - {joint: right_forearm, keys: [[0, -35], [0.6, -25], [1.2, -35]]}
# The camera walks along: framed around the root, carried with it (docs/scene-format.md, "Camera").
# `--camera wide` is the automatic camera that frames the whole walk instead.
cameras:
  alongside: {follow: true}
  wide: auto
