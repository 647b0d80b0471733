# Draw 5 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.020227440936550684, -0.06103873935426285) m,
# heading -0.08774250503274783 rad, corner angle 1.9312437953432995 rad, arc radius scale 0.9020353254365435, speed 0.2508749887018779 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_05
duration: 40
initial_pose: [-0.27977255906344933, -0.26103873935426286, -0.08774250503274783]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.2508749887018779
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.9312437953432995 }
    - { type: arc, duration: 10, turn_rate: -0.3482782286901466 }
    - { type: corner, angle: 1.9312437953432995 }
    - { type: arc, duration: 10, turn_rate: 0.1741391143450733 }
    - { type: corner, angle: 1.9312437953432995 }
    - { type: arc, duration: 10, turn_rate: -0.1741391143450733 }
    - { type: corner, angle: 1.9312437953432995 }
    - { type: straight, duration: 5 }
