beams: 19
range-noise: -0.1
