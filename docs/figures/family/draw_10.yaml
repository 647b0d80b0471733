# Draw 10 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.13591030529531029, 0.18074119529901095) m,
# heading 0.016322578725423087 rad, corner angle 1.32683129741551 rad, arc radius scale 0.7209828729304942, speed 0.29050521341409913 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_10
duration: 40
initial_pose: [-0.1640896947046897, -0.019258804700989063, 0.016322578725423087]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.29050521341409913
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.32683129741551 }
    - { type: arc, duration: 10, turn_rate: -0.4357374871916903 }
    - { type: corner, angle: 1.32683129741551 }
    - { type: arc, duration: 10, turn_rate: 0.21786874359584515 }
    - { type: corner, angle: 1.32683129741551 }
    - { type: arc, duration: 10, turn_rate: -0.21786874359584515 }
    - { type: corner, angle: 1.32683129741551 }
    - { type: straight, duration: 5 }
