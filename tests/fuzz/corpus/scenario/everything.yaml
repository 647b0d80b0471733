duration: 8
initial_pose: [0.1, 0.2, 0.3]
controller: { type: pure_pursuit, max_wheel_speed: 10, pure_pursuit: { lookahead: 0.2 }, kanayama: { k_y: 5 } }
trajectory: { type: spiral, scale: 0.5, growth: 0.04, angular_speed: 0.3 }
physics: { dt: 0.001, max_speed: 5, feedback: odometry }
sensors: { latency: 2, encoder_resolution: 1024, encoder_noise: 0.001, seed: 3 }
render: { fps: 10, camera: chase }
metrics: { transient: 2 }
