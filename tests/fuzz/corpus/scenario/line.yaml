# Paper Fig. 5 (a): a straight line at constant velocity, K = diag(-0.1, -2).
# The robot starts 0.5 m beside the line, facing along it.
name: line
duration: 40.0                  # [s]
initial_pose: [0.0, -0.5, 0.0]  # [m, m, rad]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -2.0, max_wheel_speed: 30.0, derivative_form: exact }
trajectory:
  type: line
  start: [0.5, 0.0]             # [m]
  velocity: [0.25, 0.1]         # [m/s]
