# The singularity of f2 at |e_theta| = pi/2: the robot starts 1 m beside the line's start,
# facing away along -x, so the carrot is exactly abeam of it (e_theta = -pi/2 at t = 0).
name: abeam
duration: 20.0                      # [s]
initial_pose: [0.5, -1.0, 3.141592653589793]  # [m, m, rad]
controller: { dt: 0.05, rho: 0.05, k_l: -0.5, k_theta: -2.0, max_wheel_speed: 30.0 }
trajectory: { type: line, start: [0.5, 0.0], velocity: [0.25, 0.0] }
