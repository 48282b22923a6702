image: map.pgm
mode: trinary
resolution: 0.1
origin: [-8.586952343, -4.495320259, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
