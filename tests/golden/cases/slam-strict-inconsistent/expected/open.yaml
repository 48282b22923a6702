image: open.pgm
mode: trinary
resolution: 0.1
origin: [-12.8, -25.3, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
