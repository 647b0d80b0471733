duration: 4
initial_pose: [0, 0, 0]
robot: { calibration: { wheel_radius_scale: 1.02 } }
trajectory:
  type: mixed
  speed: 0.3
  segments:
    - { type: straight, duration: 1 }
    - { type: corner, angle: 1.5 }
    - { type: arc, duration: 2, turn_rate: 0.3 }
