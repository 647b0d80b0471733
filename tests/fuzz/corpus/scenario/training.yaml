# The training trajectory on which `wmr_reproduce` tunes every controller of the comparison
# (docs/comparison.md) by one grid search. It is in no table: a shape of its own, with a
# 60-degree and a 120-degree corner, a tight arc (R = 0.6 m) and a wide one (R = 1.5 m), at
# 0.3 m/s, a little faster than the paper's mixed path.
name: training
duration: 40.0                   # [s]
initial_pose: [-0.2, 0.3, 0.5]   # [m, m, rad]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, max_wheel_speed: 10.0 }  # [rad/s]: 1 m/s, as in the comparison
trajectory:
  type: mixed
  start: [0.0, 0.0]              # [m]
  heading: 0.0                   # [rad], east
  speed: 0.3                     # [m/s]
  segments:
    - { type: straight, duration: 4.0 }                    #  0-4 s
    - { type: arc, duration: 8.0, turn_rate: 0.5 }          #  4-12 s: left, R = 0.6 m
    - { type: corner, angle: -1.0471975511965976 }         # t = 12: right 60 deg
    - { type: straight, duration: 6.0 }                    # 12-18 s
    - { type: arc, duration: 12.0, turn_rate: -0.2 }        # 18-30 s: right, R = 1.5 m
    - { type: corner, angle: 2.0943951023931953 }          # t = 30: left 120 deg
    - { type: straight, duration: 10.0 }                   # 30-40 s
