duration: 10
initial_pose: [0, 0, 0]
trajectory: { type: line }
controller: &c { k_l: *c }
