image: map.pgm
mode: trinary
resolution: 0.1
origin: [-8.588540567, -4.49515599, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
