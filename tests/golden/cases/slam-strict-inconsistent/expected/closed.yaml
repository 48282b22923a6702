image: closed.pgm
mode: trinary
resolution: 0.1
origin: [-12.496166974, -25.396916659, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
