# Draw 14 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.03785205709268419, 0.18298348542532905) m,
# heading 0.15618581162595868 rad, corner angle 1.7831153150519121 rad, arc radius scale 0.9181999723745702, speed 0.31781230663080257 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_14
duration: 40
initial_pose: [-0.2621479429073158, -0.01701651457467096, 0.15618581162595868]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.31781230663080257
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.7831153150519121 }
    - { type: arc, duration: 10, turn_rate: -0.3421468904497214 }
    - { type: corner, angle: 1.7831153150519121 }
    - { type: arc, duration: 10, turn_rate: 0.1710734452248607 }
    - { type: corner, angle: 1.7831153150519121 }
    - { type: arc, duration: 10, turn_rate: -0.1710734452248607 }
    - { type: corner, angle: 1.7831153150519121 }
    - { type: straight, duration: 5 }
