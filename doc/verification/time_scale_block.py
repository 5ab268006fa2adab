#!/usr/bin/env python3
"""Write the particle file of the time-scale case (verification case 6).

A 2D elastic block of 20 x 20 particles on the lattice of spacing h/2
(h = 0.1, the cell size of prm/small_mass_time_scale.prm), shifted in x so
that its right-hand row sits a distance delta past the cell boundary
x = 1: rows at x_k = 0.05 (k + 1) + delta, k = 0..19, and y_j = 0.025 +
0.05 j. The nodes on x = 1.1 then get a mass of about delta / h times that
of a full row, so their mass ratio is about delta / (2 h).

Usage: time_scale_block.py DELTA_OVER_DX FILE
"""
import sys


def write_block(delta_over_dx, filename, h=0.1):
    delta = delta_over_dx * h
    with open(filename, "w") as out:
        out.write("# x y volume: 20 x 20 block, right row %.6g h past x = 1\n"
                  % delta_over_dx)
        for j in range(20):
            for k in range(20):
                out.write("%.15g %.15g %.15g\n"
                          % (0.05 * (k + 1) + delta, 0.025 + 0.05 * j,
                             (h / 2) ** 2))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    write_block(float(sys.argv[1]), sys.argv[2])
