# Paper Fig. 5 (c): a sinusoid whose y velocity is constant, K = diag(-0.1, -2).
name: sinusoid
duration: 40.0                  # [s]
initial_pose: [-0.3, -0.3, 0.5]  # [m, m, rad]
robot: { wheel_radius: 0.1, track_width: 0.3 }
controller: { dt: 0.05, rho: 0.05, k_l: -0.1, k_theta: -2.0, max_wheel_speed: 30.0, derivative_form: exact }
trajectory:
  type: sinusoid
  origin: [0.0, 0.0]            # [m]
  amplitude: 1.0                # [m]
  angular_frequency: 0.3        # [rad/s]
  speed_y: 0.2                  # [m/s]
