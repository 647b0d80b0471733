# Draw 7 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.12167343085343746, -0.027863732237056155) m,
# heading 0.42831616603424283 rad, corner angle 1.8285233441031226 rad, arc radius scale 1.2785107613696205, speed 0.1937811801744498 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_07
duration: 40
initial_pose: [-0.17832656914656253, -0.22786373223705617, 0.42831616603424283]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.1937811801744498
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.8285233441031226 }
    - { type: arc, duration: 10, turn_rate: -0.24572281661707118 }
    - { type: corner, angle: 1.8285233441031226 }
    - { type: arc, duration: 10, turn_rate: 0.12286140830853559 }
    - { type: corner, angle: 1.8285233441031226 }
    - { type: arc, duration: 10, turn_rate: -0.12286140830853559 }
    - { type: corner, angle: 1.8285233441031226 }
    - { type: straight, duration: 5 }
