# Draw 8 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (-0.17279114014058525, 0.19807799824122307) m,
# heading 0.08291413445530882 rad, corner angle 1.4981230591352666 rad, arc radius scale 1.1253516597475857, speed 0.20225131990416173 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_08
duration: 40
initial_pose: [-0.4727911401405852, -0.0019220017587769367, 0.08291413445530882]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.20225131990416173
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 1.4981230591352666 }
    - { type: arc, duration: 10, turn_rate: -0.27916541699458164 }
    - { type: corner, angle: 1.4981230591352666 }
    - { type: arc, duration: 10, turn_rate: 0.13958270849729082 }
    - { type: corner, angle: 1.4981230591352666 }
    - { type: arc, duration: 10, turn_rate: -0.13958270849729082 }
    - { type: corner, angle: 1.4981230591352666 }
    - { type: straight, duration: 5 }
