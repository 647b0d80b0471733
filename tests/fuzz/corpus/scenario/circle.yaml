# Paper Fig. 5 (b): a circle at constant speed (0.3 m/s), K = diag(-0.1, -2).
# The robot starts inside the circle, 0.58 m from the carrot and 0.54 rad off its bearing.
name: circle
duration: 40.0                  # [s]
initial_pose: [1.5, -0.3, 0.0]  # [m, m, rad]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -2.0, max_wheel_speed: 30.0, derivative_form: exact }
trajectory: { type: circle, center: [0, 0], radius: 2.0, angular_speed: 0.15 }
