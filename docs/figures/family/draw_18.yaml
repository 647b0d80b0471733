# Draw 18 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (-0.0017538228970591097, -0.057060147575683035) m,
# heading 0.2382916053389328 rad, corner angle 1.7242462353524286 rad, arc radius scale 1.305048446408546, speed 0.26478682871182396 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_18
duration: 40
initial_pose: [-0.3017538228970591, -0.2570601475756831, 0.2382916053389328]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.26478682871182396
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.7242462353524286 }
    - { type: arc, duration: 10, turn_rate: -0.24072613259954923 }
    - { type: corner, angle: 1.7242462353524286 }
    - { type: arc, duration: 10, turn_rate: 0.12036306629977461 }
    - { type: corner, angle: 1.7242462353524286 }
    - { type: arc, duration: 10, turn_rate: -0.12036306629977461 }
    - { type: corner, angle: 1.7242462353524286 }
    - { type: straight, duration: 5 }
