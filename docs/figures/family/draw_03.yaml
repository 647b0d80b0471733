# Draw 3 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.026205064553546376, 0.14004089835268835) m,
# heading 0.5505906284247347 rad, corner angle 1.264524212889342 rad, arc radius scale 1.2044922498662207, speed 0.1744776880770138 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_03
duration: 40
initial_pose: [-0.2737949354464536, -0.05995910164731166, 0.5505906284247347]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.1744776880770138
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.264524212889342 }
    - { type: arc, duration: 10, turn_rate: -0.26082298611209165 }
    - { type: corner, angle: 1.264524212889342 }
    - { type: arc, duration: 10, turn_rate: 0.13041149305604582 }
    - { type: corner, angle: 1.264524212889342 }
    - { type: arc, duration: 10, turn_rate: -0.13041149305604582 }
    - { type: corner, angle: 1.264524212889342 }
    - { type: straight, duration: 5 }
