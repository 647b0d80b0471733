# Internal dynamics: the carrot drives east for 10 s, reverses at once and drives back west.
# The robot starts right behind it, a little off the line: while the carrot pulls, the robot
# falls in line behind it like a trailer on a hitch of length d; once the carrot reverses it
# pushes, and the robot, now in front, swings round.
name: reversing
duration: 25.0                      # [s]
initial_pose: [-0.1, 0.02, 0.0]     # [m, m, rad]
controller: { dt: 0.05, rho: 0.05, k_l: -0.5, k_theta: -10.0, max_wheel_speed: 30.0 }
trajectory:
  type: mixed
  start: [0.0, 0.0]
  heading: 0.0
  speed: 0.25                       # [m/s]
  segments:
    - { type: straight, duration: 10.0 }
    - { type: corner, angle: 3.141592653589793 }
    - { type: straight, duration: 15.0 }
