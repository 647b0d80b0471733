duration: 5
initial_pose: [0, 0, 0]
trajectory: { type: samples, file: corpus/samples_csv/circle.csv }
