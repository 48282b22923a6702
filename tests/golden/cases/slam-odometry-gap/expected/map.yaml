image: map.pgm
mode: trinary
resolution: 0.1
origin: [-8.597850921, -4.399526304, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
