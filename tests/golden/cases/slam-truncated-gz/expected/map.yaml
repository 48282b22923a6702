image: map.pgm
mode: trinary
resolution: 0.1
origin: [-8.078375654, -3.431405383, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
