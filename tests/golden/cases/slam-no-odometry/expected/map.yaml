image: map.pgm
mode: trinary
resolution: 0.1
origin: [-7.689379061, -5.991427064, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
