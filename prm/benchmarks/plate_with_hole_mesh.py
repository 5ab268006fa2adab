#!/usr/bin/env python3
"""Write a body-fitted mesh of the quarter plate with a hole of
plate_with_hole_gmsh_2d.prm in Gmsh's ASCII format 2.2 (read by deal.II's
GridIn::read_msh): the plate [0, 4] x [0, 2.5] m without the disk of
radius 0.5 m at the origin, as two blocks of quadrilaterals split along the
ray from the hole to the corner (4, 2.5), the cells graded geometrically
away from the hole. Boundary ids (physical tags of the boundary lines):
0 the symmetry face x = 0, 1 the loaded face x = 4, 2 the symmetry face
y = 0, 3 the free face y = 2.5, 4 the hole.

    plate_with_hole_mesh.py OUTPUT.msh [CELLS_AROUND [CELLS_OUT]]

CELLS_AROUND (default 24) cells along the quarter of the hole, CELLS_OUT
(default 16) from the hole to the plate's edge. The default writes
plate_with_hole_gmsh.msh of prm/benchmarks/.
"""
import math
import sys

A, WIDTH, HEIGHT = 0.5, 4.0, 2.5


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    around = int(sys.argv[2]) if len(sys.argv) > 2 else 24
    out = int(sys.argv[3]) if len(sys.argv) > 3 else 16
    corner = math.atan2(HEIGHT, WIDTH)
    # Cells around the hole in each block, in proportion to its angle.
    n_low = max(2, round(around * corner / (math.pi / 2)))
    n_high = around - n_low
    # Geometric grading from the hole: the first cell as deep as the cells
    # are wide at the hole, on the ray to the nearer edge (bisection for
    # the ratio r of width (r^out - 1) / (r - 1) = HEIGHT - A).
    width = A * (math.pi / 2) / around
    low, high = 1.0, 2.0
    for _ in range(100):
        ratio = (low + high) / 2
        if width * (ratio ** out - 1) / (ratio - 1) > HEIGHT - A:
            high = ratio
        else:
            low = ratio
    ratio = (low + high) / 2
    weights = [0.0]
    for k in range(out):
        weights.append(weights[-1] + ratio ** k)
    weights = [w / weights[-1] for w in weights]

    nodes, index = [], {}

    def node(key, x, y):
        if key not in index:
            index[key] = len(nodes) + 1
            nodes.append((x, y))
        return index[key]

    # Points along the hole (angle theta) and along the outer edge, j = 0
    # at theta = 0 to j = around at theta = pi / 2.
    def inner(j):
        theta = (corner * j / n_low if j <= n_low else
                 corner + (math.pi / 2 - corner) * (j - n_low) / n_high)
        return A * math.cos(theta), A * math.sin(theta)

    def outer(j):
        if j <= n_low:
            return WIDTH, HEIGHT * j / n_low
        return WIDTH * (1 - (j - n_low) / n_high), HEIGHT

    grid = {}
    for j in range(around + 1):
        (xi, yi), (xo, yo) = inner(j), outer(j)
        for i in range(out + 1):
            w = weights[i]
            grid[i, j] = node((i, j), xi + w * (xo - xi), yi + w * (yo - yi))
    quads = [(grid[i, j], grid[i + 1, j], grid[i + 1, j + 1], grid[i, j + 1])
             for j in range(around) for i in range(out)]
    lines = []
    for i in range(out):
        lines.append((2, grid[i, 0], grid[i + 1, 0]))            # y = 0
        lines.append((0, grid[i + 1, around], grid[i, around]))  # x = 0
    for j in range(around):
        lines.append((4, grid[0, j + 1], grid[0, j]))            # the hole
        lines.append((1 if j < n_low else 3, grid[out, j], grid[out, j + 1]))
    with open(sys.argv[1], "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n"
                % len(nodes))
        for k, (x, y) in enumerate(nodes):
            f.write("%d %.15g %.15g 0\n" % (k + 1, x, y))
        f.write("$EndNodes\n$Elements\n%d\n" % (len(lines) + len(quads)))
        k = 0
        for tag, a, b in lines:
            k += 1
            f.write("%d 1 2 %d %d %d %d\n" % (k, tag, tag, a, b))
        for q in quads:
            k += 1
            f.write("%d 3 2 10 10 %d %d %d %d\n" % ((k,) + q))
        f.write("$EndElements\n")


main()
