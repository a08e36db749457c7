# Unimation PUMA 560 from Craig's modified-DH table (Introduction to Robotics). Row i gives
# alpha_{i-1}, a_{i-1}, d_i, theta_i; the joint variable is added to theta. In the modified
# convention a link's frame sits on its own joint axis, so each link carries the segment that
# reaches out to the next joint: along its x by a_i, then along the next axis by d_{i+1}.
articula: 1
units: {length: m, angle: deg}
figure:
  dh_convention: modified
  links:
    - name: base
      meshes:
        - {file: ../assets/arm_base.stl, scale: 0.001, origin: [0, 0, -0.672]}
        - {shape: cylinder, radius: 0.075, from: [0, 0, -0.58], to: [0, 0, -0.16], color: "#e5e9f0"}
    - name: link1
      joint: {type: revolute, dh: {alpha: 0, a: 0, d: 0, theta: 0}, limits: [-160, 160]}
      meshes:
        - {shape: cylinder, radius: 0.1, from: [0, 0, -0.16], to: [0, 0, 0.05], color: "#e5e9f0"}
        - {shape: cylinder, radius: 0.095, from: [0, -0.05, 0], to: [0, 0.2, 0], color: "#d08770"}
    - name: link2
      joint: {type: revolute, dh: {alpha: -90, a: 0, d: 0, theta: 0}, limits: [-45, 225]}
      meshes:
        - {file: ../assets/arm_upper.obj, origin: [0, 0, 0.2], scale: [1.2337, 1, 1]}
        - {shape: cylinder, radius: 0.085, from: [0, 0, 0.15], to: [0, 0, 0.25], color: "#e5e9f0"}
        - {shape: cylinder, radius: 0.07, from: [0.4318, 0, 0.13], to: [0.4318, 0, 0.26], color: "#d08770"}
    - name: link3
      joint: {type: revolute, dh: {alpha: 0, a: 0.4318, d: 0.14909, theta: 0}, limits: [-225, 45]}
      meshes:
        - {file: ../assets/arm_forearm.gltf, origin: [0.02032, 0, 0], rpy: [0, 0, 90], scale: [1.4436, 1, 1]}
    - name: link4
      joint: {type: revolute, dh: {alpha: -90, a: 0.02032, d: 0.43307, theta: 0}, limits: [-110, 170]}
      meshes:
        - {shape: cylinder, radius: 0.04, from: [0, 0, -0.07], to: [0, 0, 0.0], color: "#d08770"}
    - name: link5
      joint: {type: revolute, dh: {alpha: 90, a: 0, d: 0, theta: 0}, limits: [-100, 100]}
      meshes:
        - {shape: sphere, radius: 0.04, color: "#e5e9f0"}
    - name: link6
      joint: {type: revolute, dh: {alpha: -90, a: 0, d: 0, theta: 0}, limits: [-266, 266]}
      meshes:
        - {file: ../assets/arm_wrist.glb, origin: [0, 0, 0]}
        - {file: ../assets/arm_finger.stl, scale: 0.001, origin: [0.022, 0, 0.066]}
        - {file: ../assets/arm_finger.stl, scale: 0.001, origin: [-0.022, 0, 0.066], rpy: [0, 0, 180]}
  end_effector: {link: link6}
animation:
  fps: 30
  duration: 3
  interpolation: monotone
  keyframes:
    - {t: 0, pose: {link1: 0,   link2: 0,   link3: 0,   link4: 0,  link5: 0,   link6: 0}}
    - {t: 1, pose: {link1: 45,  link2: -30, link3: -30, link4: 40, link5: 45,  link6: 90}}
    - {t: 2, pose: {link1: -30, link2: -20, link3: 10,  link4: -40, link5: -30, link6: -90}}
    - {t: 3, pose: {link1: 0,   link2: 0,   link3: 0,   link4: 0,  link5: 0,   link6: 0}}
