# Draw 6 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.19259627455967615, 0.161242769678349) m,
# heading -0.21172858116515553 rad, corner angle 1.4921568044026952 rad, arc radius scale 1.350666111406805, speed 0.2951900671078471 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_06
duration: 40
initial_pose: [-0.10740372544032384, -0.038757230321651015, -0.21172858116515553]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.2951900671078471
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.4921568044026952 }
    - { type: arc, duration: 10, turn_rate: -0.2325958004763756 }
    - { type: corner, angle: 1.4921568044026952 }
    - { type: arc, duration: 10, turn_rate: 0.1162979002381878 }
    - { type: corner, angle: 1.4921568044026952 }
    - { type: arc, duration: 10, turn_rate: -0.1162979002381878 }
    - { type: corner, angle: 1.4921568044026952 }
    - { type: straight, duration: 5 }
