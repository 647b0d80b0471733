# Paper Fig. 5 (d): a spiral whose speed grows exponentially (0.15 m/s at the start,
# 0.75 m/s after 40 s), K = diag(-0.1, -2).
name: spiral
duration: 40.0                  # [s]
initial_pose: [0.2, -0.2, 0.3]  # [m, m, rad]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -2.0, max_wheel_speed: 30.0, derivative_form: exact }
trajectory:
  type: spiral
  scale: 0.5                    # [m], radius at t = 0
  growth: 0.04                  # [1/s]
  angular_speed: 0.3            # [rad/s]
