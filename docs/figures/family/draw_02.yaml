# Draw 2 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (0.012130336502101352, 0.194506225176649) m,
# heading 0.08739046330526534 rad, corner angle 1.1476685420027046 rad, arc radius scale 0.7626038378205574, speed 0.3300742201962936 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_02
duration: 40
initial_pose: [-0.28786966349789866, -0.005493774823351005, 0.08739046330526534]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.3300742201962936
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.1476685420027046 }
    - { type: arc, duration: 10, turn_rate: -0.41195605080721054 }
    - { type: corner, angle: 1.1476685420027046 }
    - { type: arc, duration: 10, turn_rate: 0.20597802540360527 }
    - { type: corner, angle: 1.1476685420027046 }
    - { type: arc, duration: 10, turn_rate: -0.20597802540360527 }
    - { type: corner, angle: 1.1476685420027046 }
    - { type: straight, duration: 5 }
