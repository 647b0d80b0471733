# Draw 9 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.081121265997318, -0.056908237400005085) m,
# heading 0.5169741431456917 rad, corner angle 1.3297218427924882 rad, arc radius scale 0.9988739009933338, speed 0.20405395916177163 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_09
duration: 40
initial_pose: [-0.21887873400268198, -0.2569082374000051, 0.5169741431456917]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.20405395916177163
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.3297218427924882 }
    - { type: arc, duration: 10, turn_rate: -0.31451343862980347 }
    - { type: corner, angle: 1.3297218427924882 }
    - { type: arc, duration: 10, turn_rate: 0.15725671931490173 }
    - { type: corner, angle: 1.3297218427924882 }
    - { type: arc, duration: 10, turn_rate: -0.15725671931490173 }
    - { type: corner, angle: 1.3297218427924882 }
    - { type: straight, duration: 5 }
