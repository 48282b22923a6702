image: map.pgm
mode: trinary
resolution: 0.1
origin: [-7.691469612, -5.994347033, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
