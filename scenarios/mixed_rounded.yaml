# The mixed trajectory of Fig. 6 (scenarios/mixed.yaml) made feasible: each instant 90-degree
# corner becomes a turn of T = 0.7 s centred on the corner's time, so that the carrot passes
# each corner at the same time. During [t_c - T/2, t_c + T/2) the turn rate is the sharp
# path's plus w_c = (pi/2) / T = 2.244 rad/s; outside those windows the heading is the sharp
# path's exactly. The corner's own radius is v / w_c = 0.111 m.
#
# Why T = 0.7 s. At the comparison's wheel-speed limit omega_max = 10 rad/s (r = 0.1 m) the rim
# can go r omega_max - v = 0.75 m/s faster than cruising at v = 0.25 m/s. The turn may use half
# of that headroom, the other half being left to the feedback: (b/2) w <= 0.375 m/s with the
# track b = 0.3 m, so |w| <= 2.5 rad/s, a radius of at least v / 2.5 = 0.1 m. Where a corner
# meets a left arc (+0.157 rad/s) the total is w_c + 0.157, so w_c <= 2.343 rad/s and
# T >= (pi/2) / 2.343 = 0.670 s; 0.7 s is that rounded up. No acceleration limits are set
# (controller.limits), so the wheel speed may step at a window's ends.
#
# Each rounding shortens the path through the corner, which moves everything after it by
# 0.034 m (a chord instead of two legs); tests/trajectory/mixed_rounded_test.cpp bounds it.
name: mixed_rounded
duration: 40.0                  # [s]
initial_pose: [-0.3, -0.2, 0.0]  # [m, m, rad]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10.0, max_wheel_speed: 10.0, derivative_form: exact }
trajectory:
  type: mixed
  start: [0.0, 0.0]             # [m]
  heading: 0.0                  # [rad], east
  speed: 0.25                   # [m/s]
  segments:
    - { type: straight, duration: 4.65 }                               #  0-4.65 s, east
    - { type: arc, duration: 0.35, turn_rate: 2.243994752564138 }      # t = 5 corner: 0 + w_c
    - { type: arc, duration: 0.35, turn_rate: 1.9298354872051586 }     #   then -0.314 + w_c
    - { type: arc, duration: 9.3, turn_rate: -0.3141592653589793 }     # right arc, R = 0.8 m
    - { type: arc, duration: 0.35, turn_rate: 1.9298354872051586 }     # t = 15 corner: -0.314 + w_c
    - { type: arc, duration: 0.35, turn_rate: 2.4010743852436276 }      #   then 0.157 + w_c
    - { type: arc, duration: 9.3, turn_rate: 0.15707963267948966 }     # left arc, R = 1.6 m
    - { type: arc, duration: 0.35, turn_rate: 2.4010743852436276 }      # t = 25 corner: 0.157 + w_c
    - { type: arc, duration: 0.35, turn_rate: 2.0869151198846483 }     #   then -0.157 + w_c
    - { type: arc, duration: 9.3, turn_rate: -0.15707963267948966 }    # right arc, R = 1.6 m
    - { type: arc, duration: 0.35, turn_rate: 2.0869151198846483 }     # t = 35 corner: -0.157 + w_c
    - { type: arc, duration: 0.35, turn_rate: 2.243994752564138 }      #   then 0 + w_c
    - { type: straight, duration: 4.65 }                               # 35.35-40 s
