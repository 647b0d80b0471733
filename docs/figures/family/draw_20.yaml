# Draw 20 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.15643994222134322, 0.115297039179235) m,
# heading -0.45839265492893516 rad, corner angle 1.1004611566017797 rad, arc radius scale 0.7654827430151033, speed 0.33395398315887004 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_20
duration: 40
initial_pose: [-0.14356005777865677, -0.084702960820765, -0.45839265492893516]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.33395398315887004
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.1004611566017797 }
    - { type: arc, duration: 10, turn_rate: -0.4104067246788094 }
    - { type: corner, angle: 1.1004611566017797 }
    - { type: arc, duration: 10, turn_rate: 0.2052033623394047 }
    - { type: corner, angle: 1.1004611566017797 }
    - { type: arc, duration: 10, turn_rate: -0.2052033623394047 }
    - { type: corner, angle: 1.1004611566017797 }
    - { type: straight, duration: 5 }
