# The TurtleBot3 Burger, as ROBOTIS publish its URDF (models/turtlebot3_burger.urdf), on a
# 1 m circle at 0.15 m/s, K = diag(-1, -2). The URDF gives its wheel joints no torque
# limit; 1.4 N m is its Dynamixel XL430-W250's stall torque at 12 V, and 6.6 rad/s its top
# speed of 0.22 m/s on wheels of r = 0.033 m.
name: turtlebot3_circle
duration: 40.0                  # [s]
initial_pose: [1.1, -0.2, 1.5708]  # [m, m, rad]
robot: { model: models/turtlebot3_burger.urdf }
controller: { dt: 0.05, rho: 0.05, k_l: -1.0, k_theta: -2.0, max_wheel_speed: 6.6 }
physics: { wheel_effort: 1.4 }
trajectory: { type: circle, center: [0, 0], radius: 1.0, angular_speed: 0.15 }
