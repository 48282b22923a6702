image: map.pgm
mode: trinary
resolution: 0.1
origin: [-8.577572816, -4.491296795, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
