image: inputs/door.pgm
origin: [0, 0, 0]
