# Draw 15 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (-0.032426387565934245, 0.1431575311863239) m,
# heading -0.0859913469650837 rad, corner angle 2.0629957947422533 rad, arc radius scale 0.9363411212924273, speed 0.15473048668995823 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_15
duration: 40
initial_pose: [-0.33242638756593423, -0.056842468813676106, -0.0859913469650837]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.15473048668995823
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 2.0629957947422533 }
    - { type: arc, duration: 10, turn_rate: -0.3355179626473595 }
    - { type: corner, angle: 2.0629957947422533 }
    - { type: arc, duration: 10, turn_rate: 0.16775898132367975 }
    - { type: corner, angle: 2.0629957947422533 }
    - { type: arc, duration: 10, turn_rate: -0.16775898132367975 }
    - { type: corner, angle: 2.0629957947422533 }
    - { type: straight, duration: 5 }
