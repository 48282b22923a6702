image: map.pgm
mode: trinary
resolution: 0.1
origin: [-8.57839532, -4.491893803, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
