# Draw 19 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.1607616631319026, 0.13988967299856764) m,
# heading -0.2540276746397095 rad, corner angle 1.1204096100165077 rad, arc radius scale 0.9839856630969273, speed 0.2741042100878545 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_19
duration: 40
initial_pose: [-0.1392383368680974, -0.06011032700143237, -0.2540276746397095]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.2741042100878545
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.1204096100165077 }
    - { type: arc, duration: 10, turn_rate: -0.3192721978999334 }
    - { type: corner, angle: 1.1204096100165077 }
    - { type: arc, duration: 10, turn_rate: 0.1596360989499667 }
    - { type: corner, angle: 1.1204096100165077 }
    - { type: arc, duration: 10, turn_rate: -0.1596360989499667 }
    - { type: corner, angle: 1.1204096100165077 }
    - { type: straight, duration: 5 }
