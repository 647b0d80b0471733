# Draw 17 of 20 of the reproduction report's family of paths (docs/reproduction.md,
# "How far the verdicts carry"; seed 20261213), at the Fig. 6 gains. Drawn: start offset (-0.08910428737502835, -0.17198567216507632) m,
# heading -0.219965907355069 rad, corner angle 2.040232963522145 rad, arc radius scale 0.9105557923976952, speed 0.24900446380003666 m/s.
# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.
name: family_17
duration: 40
initial_pose: [-0.38910428737502833, -0.37198567216507633, -0.219965907355069]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -10, max_wheel_speed: 30, derivative_form: exact }
trajectory:
  type: mixed
  start: [0, 0]
  heading: 0
  speed: 0.24900446380003666
  segments:
    - { type: straight, duration: 5 }
    - { type: corner, angle: 2.040232963522145 }
    - { type: arc, duration: 10, turn_rate: -0.34501923768089854 }
    - { type: corner, angle: 2.040232963522145 }
    - { type: arc, duration: 10, turn_rate: 0.17250961884044927 }
    - { type: corner, angle: 2.040232963522145 }
    - { type: arc, duration: 10, turn_rate: -0.17250961884044927 }
    - { type: corner, angle: 2.040232963522145 }
    - { type: straight, duration: 5 }
