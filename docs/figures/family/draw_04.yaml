# Draw 4 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.17150315708397307, 0.13532862400521306) m,
# heading 0.00025075560877130254 rad, corner angle 1.462761449606265 rad, arc radius scale 1.3258248553835084, speed 0.2277255439859442 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_04
duration: 40
initial_pose: [-0.12849684291602692, -0.06467137599478695, 0.00025075560877130254]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.2277255439859442
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.462761449606265 }
    - { type: arc, duration: 10, turn_rate: -0.2369538209238848 }
    - { type: corner, angle: 1.462761449606265 }
    - { type: arc, duration: 10, turn_rate: 0.1184769104619424 }
    - { type: corner, angle: 1.462761449606265 }
    - { type: arc, duration: 10, turn_rate: -0.1184769104619424 }
    - { type: corner, angle: 1.462761449606265 }
    - { type: straight, duration: 5 }
