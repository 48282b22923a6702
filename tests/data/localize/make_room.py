#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes room.pgm/room.yaml: a 5 x 4 m room at 0.05 m with an L-shaped block, a box and a
pillar placed so that no two poses see the same walls (global localization has one answer)."""
W, H, RES = 100, 80, 0.05
grid = [[254] * W for _ in range(H)]  # grid[j][i], j from the bottom


def block(x0, y0, x1, y1):
    for j in range(int(round(y0 / RES)), int(round(y1 / RES))):
        for i in range(int(round(x0 / RES)), int(round(x1 / RES))):
            grid[j][i] = 0


block(0, 0, 5, 0.1)
block(0, 3.9, 5, 4)
block(0, 0, 0.1, 4)
block(4.9, 0, 5, 4)
block(1.2, 1.0, 2.2, 1.3)  # the L
block(1.2, 1.3, 1.5, 2.4)
block(3.3, 2.6, 3.9, 3.1)  # the box
block(3.6, 0.8, 3.8, 1.0)  # the pillar
with open("room.pgm", "wb") as f:
    f.write(b"P5\n%d %d\n255\n" % (W, H))
    f.write(bytes(v for row in reversed(grid) for v in row))
with open("room.yaml", "w") as f:
    f.write("image: room.pgm\nmode: trinary\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
