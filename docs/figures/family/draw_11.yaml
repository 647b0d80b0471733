# Draw 11 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.08266115748735903, -0.14072199184906067) m,
# heading 0.15588842452374996 rad, corner angle 1.8645974018944833 rad, arc radius scale 1.0719959364042035, speed 0.1864021851966312 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_11
duration: 40
initial_pose: [-0.21733884251264096, -0.3407219918490607, 0.15588842452374996]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.1864021851966312
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.8645974018944833 }
    - { type: arc, duration: 10, turn_rate: -0.29306012708664164 }
    - { type: corner, angle: 1.8645974018944833 }
    - { type: arc, duration: 10, turn_rate: 0.14653006354332082 }
    - { type: corner, angle: 1.8645974018944833 }
    - { type: arc, duration: 10, turn_rate: -0.14653006354332082 }
    - { type: corner, angle: 1.8645974018944833 }
    - { type: straight, duration: 5 }
