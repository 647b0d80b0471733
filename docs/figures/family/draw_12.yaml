# Draw 12 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (-0.12613516673787842, 0.04973581405944896) m,
# heading 0.360030765042611 rad, corner angle 1.8880883208719368 rad, arc radius scale 1.2297411165269634, speed 0.3403393729070909 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_12
duration: 40
initial_pose: [-0.42613516673787843, -0.15026418594055105, 0.360030765042611]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.3403393729070909
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.8880883208719368 }
    - { type: arc, duration: 10, turn_rate: -0.25546780630237714 }
    - { type: corner, angle: 1.8880883208719368 }
    - { type: arc, duration: 10, turn_rate: 0.12773390315118857 }
    - { type: corner, angle: 1.8880883208719368 }
    - { type: arc, duration: 10, turn_rate: -0.12773390315118857 }
    - { type: corner, angle: 1.8880883208719368 }
    - { type: straight, duration: 5 }
