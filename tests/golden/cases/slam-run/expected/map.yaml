image: map.pgm
mode: trinary
resolution: 0.1
origin: [-8.472642615, -4.488873186, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
