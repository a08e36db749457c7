# Seven pendulums with the same keys, each interpolated another way: step, linear, catmull-rom,
# natural, monotone, bezier and tcb side by side. `articula curves` on this scene draws the
# lecture's key-framing figures; the render shows what each curve does to a motion.
articula: 1
units: {length: m, angle: deg}
figure:
  links:
    - name: beam
      meshes:
        - {shape: box, size: [0.08, 1.5, 0.08], origin: [0, 0, 1.0], color: "#4c566a"}
        - {shape: cylinder, radius: 0.03, from: [0, -0.72, 0], to: [0, -0.72, 1.0], color: "#4c566a"}
        - {shape: cylinder, radius: 0.03, from: [0, 0.72, 0], to: [0, 0.72, 1.0], color: "#4c566a"}
    - name: step
      parent: beam
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, -0.60, 0.96]}, inner_frame: {origin: [0, 0, 0.3]}, limits: [-80, 80]}
      meshes:
        - {shape: capsule, radius: 0.02, from: [0, 0, 0.3], to: [0, 0, -0.25], color: "#d8dee9"}
        - {shape: sphere, radius: 0.06, origin: [0, 0, -0.3], color: "#bf616a"}
    - name: linear
      parent: beam
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, -0.40, 0.96]}, inner_frame: {origin: [0, 0, 0.3]}, limits: [-80, 80]}
      meshes:
        - {shape: capsule, radius: 0.02, from: [0, 0, 0.3], to: [0, 0, -0.25], color: "#d8dee9"}
        - {shape: sphere, radius: 0.06, origin: [0, 0, -0.3], color: "#d08770"}
    - name: catmull_rom
      parent: beam
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, -0.20, 0.96]}, inner_frame: {origin: [0, 0, 0.3]}, limits: [-80, 80]}
      meshes:
        - {shape: capsule, radius: 0.02, from: [0, 0, 0.3], to: [0, 0, -0.25], color: "#d8dee9"}
        - {shape: sphere, radius: 0.06, origin: [0, 0, -0.3], color: "#ebcb8b"}
    - name: natural
      parent: beam
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0.00, 0.96]}, inner_frame: {origin: [0, 0, 0.3]}, limits: [-80, 80]}
      meshes:
        - {shape: capsule, radius: 0.02, from: [0, 0, 0.3], to: [0, 0, -0.25], color: "#d8dee9"}
        - {shape: sphere, radius: 0.06, origin: [0, 0, -0.3], color: "#a3be8c"}
    - name: monotone
      parent: beam
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0.20, 0.96]}, inner_frame: {origin: [0, 0, 0.3]}, limits: [-80, 80]}
      meshes:
        - {shape: capsule, radius: 0.02, from: [0, 0, 0.3], to: [0, 0, -0.25], color: "#d8dee9"}
        - {shape: sphere, radius: 0.06, origin: [0, 0, -0.3], color: "#88c0d0"}
    - name: bezier
      parent: beam
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0.40, 0.96]}, inner_frame: {origin: [0, 0, 0.3]}, limits: [-80, 80]}
      meshes:
        - {shape: capsule, radius: 0.02, from: [0, 0, 0.3], to: [0, 0, -0.25], color: "#d8dee9"}
        - {shape: sphere, radius: 0.06, origin: [0, 0, -0.3], color: "#5e81ac"}
    - name: tcb
      parent: beam
      joint: {type: revolute, axis: [0, 1, 0], outer_frame: {origin: [0, 0.60, 0.96]}, inner_frame: {origin: [0, 0, 0.3]}, limits: [-80, 80]}
      meshes:
        - {shape: capsule, radius: 0.02, from: [0, 0, 0.3], to: [0, 0, -0.25], color: "#d8dee9"}
        - {shape: sphere, radius: 0.06, origin: [0, 0, -0.3], color: "#b48ead"}
animation:
  fps: 30
  duration: 3
  loop: true
  extrapolation: cycle
  channels:
    - {joint: step, interpolation: step, keys: [[0, 0], [0.5, 60], [1.0, 55], [2.0, -40], [2.5, -45], [3.0, 0]]}
    - {joint: linear, interpolation: linear, keys: [[0, 0], [0.5, 60], [1.0, 55], [2.0, -40], [2.5, -45], [3.0, 0]]}
    - {joint: catmull_rom, interpolation: catmull-rom, keys: [[0, 0], [0.5, 60], [1.0, 55], [2.0, -40], [2.5, -45], [3.0, 0]]}
    - {joint: natural, interpolation: natural, keys: [[0, 0], [0.5, 60], [1.0, 55], [2.0, -40], [2.5, -45], [3.0, 0]]}
    - {joint: monotone, interpolation: monotone, keys: [[0, 0], [0.5, 60], [1.0, 55], [2.0, -40], [2.5, -45], [3.0, 0]]}
    - joint: bezier
      interpolation: bezier
      keys:
        - {t: 0, v: 0, out: [0.25, 40]}
        - {t: 0.5, v: 60, in: [-0.2, 0], out: [0.2, 0]}
        - {t: 1.0, v: 55}
        - {t: 2.0, v: -40, in: [-0.4, 0], out: [0.2, 0]}
        - {t: 2.5, v: -45}
        - {t: 3.0, v: 0, in: [-0.25, -40]}
    - joint: tcb
      interpolation: tcb
      keys:
        - [0, 0]
        - {t: 0.5, v: 60, tension: 0.5}
        - {t: 1.0, v: 55, continuity: -0.5}
        - {t: 2.0, v: -40, bias: 0.5}
        - {t: 2.5, v: -45, tension: -0.3}
        - [3.0, 0]
    - root: rotation.phi_z
      interpolation: linear
      keys: [[0, -20], [1.5, 20], [3, -20]]
