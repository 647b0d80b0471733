# Draw 13 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.03339103384502323, -0.1685257292662251) m,
# heading 0.4555631693359278 rad, corner angle 1.7955379629993762 rad, arc radius scale 1.2160836441805611, speed 0.21479853445968056 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_13
duration: 40
initial_pose: [-0.26660896615497676, -0.3685257292662251, 0.4555631693359278]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.21479853445968056
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.7955379629993762 }
    - { type: arc, duration: 10, turn_rate: -0.2583368889651259 }
    - { type: corner, angle: 1.7955379629993762 }
    - { type: arc, duration: 10, turn_rate: 0.12916844448256296 }
    - { type: corner, angle: 1.7955379629993762 }
    - { type: arc, duration: 10, turn_rate: -0.12916844448256296 }
    - { type: corner, angle: 1.7955379629993762 }
    - { type: straight, duration: 5 }
