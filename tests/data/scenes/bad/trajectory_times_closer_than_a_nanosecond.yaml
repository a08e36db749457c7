articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
    - name: upper_arm
      joint: {name: shoulder_joint, type: revolute, axis: [0, 0, 1], limits: [-90, 90]}
    - name: finger
      joint: {name: finger_joint, type: prismatic, axis: [0, 1, 0]}
    - name: other_finger
      parent: upper_arm
      joint: {type: prismatic, axis: [0, -1, 0], mimic: {joint: finger_joint}}
animation:
  trajectory: trajectories/times_closer_than_a_nanosecond.csv

