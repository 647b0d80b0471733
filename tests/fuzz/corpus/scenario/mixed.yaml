# Paper Fig. 6: a trajectory that mixes smooth arcs with sharp corners at t = 5, 15, 25 and
# 35 s, K = diag(-0.1, -10). The paper does not publish its shape; this one is ours (see the
# README). The carrot moves at 0.25 m/s throughout; each corner turns its direction by 90 deg
# at once, and the arcs between them have radii of 0.8 m and 1.6 m.
name: mixed
duration: 40.0                  # [s]
initial_pose: [-0.3, -0.2, 0.0]  # [m, m, rad]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10.0, max_wheel_speed: 30.0, derivative_form: exact }
trajectory:
  type: mixed
  start: [0.0, 0.0]             # [m]
  heading: 0.0                  # [rad], east
  speed: 0.25                   # [m/s]
  segments:
    - { type: straight, duration: 5.0 }                    #  0-5 s, east
    - { type: corner, angle: 1.5707963267948966 }          #  t = 5: left 90 deg
    - { type: arc, duration: 10.0, turn_rate: -0.3141592653589793 }  #  5-15 s: right half circle, R = 0.8 m
    - { type: corner, angle: 1.5707963267948966 }          # t = 15: left 90 deg
    - { type: arc, duration: 10.0, turn_rate: 0.15707963267948966 }  # 15-25 s: left quarter circle, R = 1.6 m
    - { type: corner, angle: 1.5707963267948966 }          # t = 25: left 90 deg
    - { type: arc, duration: 10.0, turn_rate: -0.15707963267948966 } # 25-35 s: right quarter circle, R = 1.6 m
    - { type: corner, angle: 1.5707963267948966 }          # t = 35: left 90 deg
    - { type: straight, duration: 5.0 }                    # 35-40 s
