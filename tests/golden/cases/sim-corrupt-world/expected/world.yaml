image: world.pgm
mode: trinary
resolution: 0.1
origin: [-8.099734, -3.4320327, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
