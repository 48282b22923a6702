beams: 37
range-noise: 0.02
odom-alpha: [0.1, 0.02, 0.1, 0.02]
seed: 5
