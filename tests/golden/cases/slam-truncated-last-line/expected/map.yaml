image: map.pgm
mode: trinary
resolution: 0.1
origin: [-8.58870101, -4.496274233, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
