# Draw 1 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.041504530303341225, -0.171708259726984) m,
# heading 0.500253340712603 rad, corner angle 1.0978880289440491 rad, arc radius scale 0.9661078471385854, speed 0.2985130629655307 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_01
duration: 40
initial_pose: [-0.25849546969665876, -0.371708259726984, 0.500253340712603]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.2985130629655307
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.0978880289440491 }
    - { type: arc, duration: 10, turn_rate: -0.32518032669898606 }
    - { type: corner, angle: 1.0978880289440491 }
    - { type: arc, duration: 10, turn_rate: 0.16259016334949303 }
    - { type: corner, angle: 1.0978880289440491 }
    - { type: arc, duration: 10, turn_rate: -0.16259016334949303 }
    - { type: corner, angle: 1.0978880289440491 }
    - { type: straight, duration: 5 }
