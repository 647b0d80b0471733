# Draw 16 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (-0.11327351884351473, 0.08362508198463775) m,
# heading -0.397161032832143 rad, corner angle 1.6993129771776507 rad, arc radius scale 0.781262218067084, speed 0.24409196561705399 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_16
duration: 40
initial_pose: [-0.4132735188435147, -0.11637491801536226, -0.397161032832143]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.24409196561705399
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.6993129771776507 }
    - { type: arc, duration: 10, turn_rate: -0.4021175708921888 }
    - { type: corner, angle: 1.6993129771776507 }
    - { type: arc, duration: 10, turn_rate: 0.2010587854460944 }
    - { type: corner, angle: 1.6993129771776507 }
    - { type: arc, duration: 10, turn_rate: -0.2010587854460944 }
    - { type: corner, angle: 1.6993129771776507 }
    - { type: straight, duration: 5 }
