#!/usr/bin/env python3
"""ctest runs/geometry_regions: bodies filled from geometry.

  - 'Region = surface' with a sphere (r = 0.3) as an ASCII STL of 3 840
    triangles and a torus (R = 0.3, r = 0.12) as a binary STL: the
    particles' volume against the closed forms 4/3 pi r^3 and
    2 pi^2 R r^2, within half a sub-cell layer over the surface
    (A h / 2, A the surface's area, h the sub-cell size: the particle
    resolution), and the mass equal to density times that volume (1e-12);
    the sphere on 2 MPI processes gives the same volume (1e-12);
  - the sphere's particles are those of 'Region = sphere' with the same
    sampling but for those between the facets and the sphere (farther
    from the centre than the nearest facet plane);
  - 'Region = mesh group' on a Gmsh mesh of two physical groups (non-uniform
    cells): the group's particles fill its cells exactly (volume = the
    group's area, 1e-12), none lies in the other group;
  - refused with exit 2 and one line: an open surface (a triangle
    removed), a surface file that does not exist, 'Region = surface' in
    2D, and a mesh group without cells (the message lists the mesh's
    groups).
Usage: geometry_regions.py DCMPM
"""
import csv
import glob
import math
import os
import struct
import subprocess
import sys
import tempfile

failures = 0


def verdict(label, ok, detail=""):
    global failures
    print("%s: %s%s" % (label, "yes" if ok else "no", " (%s)" % detail if detail else ""))
    failures += 0 if ok else 1


def sphere_triangles(r, c, n_theta=40, n_phi=48):
    def point(i, j):
        t, p = math.pi * i / n_theta, 2 * math.pi * j / n_phi
        return (c[0] + r * math.sin(t) * math.cos(p),
                c[1] + r * math.sin(t) * math.sin(p), c[2] + r * math.cos(t))
    triangles = []
    for i in range(n_theta):
        for j in range(n_phi):
            a, b, d, e = point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)
            if i > 0:
                triangles.append((a, b, e))
            if i < n_theta - 1:
                triangles.append((b, d, e))
    return triangles


def torus_triangles(big, small, c, n_u=96, n_v=48):
    def point(i, j):
        u, v = 2 * math.pi * i / n_u, 2 * math.pi * j / n_v
        return (c[0] + (big + small * math.cos(v)) * math.cos(u),
                c[1] + (big + small * math.cos(v)) * math.sin(u),
                c[2] + small * math.sin(v))
    triangles = []
    for i in range(n_u):
        for j in range(n_v):
            a, b = point(i, j), point(i + 1, j)
            d, e = point(i + 1, j + 1), point(i, j + 1)
            triangles += [(a, b, d), (a, d, e)]
    return triangles


def write_ascii_stl(path, triangles):
    with open(path, "w") as f:
        f.write("solid body\n")
        for t in triangles:
            f.write(" facet normal 0 0 0\n  outer loop\n")
            for p in t:
                f.write("   vertex %.17g %.17g %.17g\n" % p)
            f.write("  endloop\n endfacet\n")
        f.write("endsolid body\n")


def write_binary_stl(path, triangles):
    with open(path, "wb") as f:
        f.write(b"dcmpm test torus".ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for t in triangles:
            f.write(struct.pack("<3f", 0, 0, 0))
            for p in t:
                f.write(struct.pack("<3f", *p))
            f.write(b"\0\0")


def plane_distance(triangle, point):
    a, b, c = triangle
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    return abs(sum(n[k] * (point[k] - a[k]) for k in range(3))) / math.hypot(*n)


CASE_3D = """set Dimension = 3
subsection Simulation
  set End time = 1
  set Time step = 1e-3
  set Maximum number of steps = 1
end
subsection Mesh
  set Box lower corner = 0, 0, 0
  set Box upper corner = 1, 1, 1
  set Subdivisions = 16
end
subsection Body 0
  set Density = 2500
  set Particles per cell per direction = 3
%s
end
subsection Output
  set Directory = results
  set Write particle table = true
  set Write grid = false
  set Progress = false
end
"""

CASE_GROUP = """set Dimension = 2
subsection Simulation
  set End time = 1
  set Time step = 1e-4
  set Maximum number of steps = 1
end
subsection Mesh
  set Type = gmsh
  set Gmsh file = groups.msh
end
subsection Body 0
  set Density = 1800
  set Region = mesh group
  set Mesh group = %d
end
subsection Output
  set Directory = results
  set Write particle table = true
  set Write grid = false
  set Progress = false
end
"""


def run(work, text, name="case.prm", processes=1):
    with open(os.path.join(work, name), "w") as f:
        f.write(text)
    command = [os.path.abspath(sys.argv[1]), name, "--overwrite"]
    if processes > 1:
        command = ["mpirun", "-np", str(processes)] + command
    return subprocess.run(command, cwd=work, capture_output=True, text=True)


def particles(work):
    rows = []
    for path in sorted(glob.glob(os.path.join(work, "results", "particles-00000*.csv"))):
        with open(path) as f:
            rows += list(csv.DictReader(f))
    return rows


def refused(label, result, words):
    lines = result.stderr.strip().splitlines()
    verdict(label, result.returncode == 2 and len(lines) == 1 and words in lines[0],
            "exit %d: %s" % (result.returncode, result.stderr.strip()))


def write_group_mesh(path):
    """A 4 x 2 quadrilateral mesh of [0, 2] x [0, 1] with moved inner nodes;
    the left two columns are physical group 1, the right two group 2.
    Returns the area of group 2."""
    xs = [0, 0.45, 1.1, 1.5, 2]
    ys = [0, 0.55, 1]
    nodes = {}
    for j, y in enumerate(ys):
        for i, x in enumerate(xs):
            shift = 0.07 if (0 < i < 4 and j == 1) else 0
            nodes[(i, j)] = (len(nodes) + 1, x + shift, y)
    cells, area2 = [], 0.0
    for j in range(2):
        for i in range(4):
            corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
            group = 1 if i < 2 else 2
            cells.append((group, [nodes[k][0] for k in corners]))
            if group == 2:
                p = [nodes[k][1:] for k in corners]
                area2 += 0.5 * abs(sum(p[k][0] * p[(k + 1) % 4][1] - p[(k + 1) % 4][0] * p[k][1]
                                       for k in range(4)))
    with open(path, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n" % len(nodes))
        for number, x, y in sorted(nodes.values()):
            f.write("%d %.17g %.17g 0\n" % (number, x, y))
        f.write("$EndNodes\n$Elements\n%d\n" % len(cells))
        for k, (group, corners) in enumerate(cells):
            f.write("%d 3 2 %d %d %s\n" % (k + 1, group, group, " ".join(map(str, corners))))
        f.write("$EndElements\n")
    return area2


def main():
    h = 1 / 48  # sub-cell size: 16 cells, 3 particles per direction
    with tempfile.TemporaryDirectory() as work:
        r, center = 0.3, (0.5, 0.5, 0.5)
        sphere = sphere_triangles(r, center)
        write_ascii_stl(os.path.join(work, "sphere.stl"), sphere)
        big, small = 0.3, 0.12
        torus = torus_triangles(big, small, center)
        write_binary_stl(os.path.join(work, "torus.stl"), torus)

        result = run(work, CASE_3D % "  set Region = surface\n  set Surface file = sphere.stl")
        verdict("the sphere STL fills", result.returncode == 0, result.stderr.strip())
        rows = particles(work)
        volume = sum(float(p["volume"]) for p in rows)
        mass = sum(float(p["mass"]) for p in rows)
        exact = 4 / 3 * math.pi * r ** 3
        area = 4 * math.pi * r ** 2
        verdict("sphere: volume %.6f against 4/3 pi r^3 = %.6f (%.2f %%), within A h / 2 = %.4f"
                % (volume, exact, 100 * (volume / exact - 1), area * h / 2),
                abs(volume - exact) <= area * h / 2)
        verdict("sphere: mass = density times volume (1e-12)",
                abs(mass - 2500 * volume) <= 1e-12 * mass)
        result = run(work, CASE_3D % "  set Region = surface\n  set Surface file = sphere.stl",
                     processes=2)
        parallel = sum(float(p["volume"]) for p in particles(work))
        verdict("sphere on 2 processes: the same volume (1e-12)",
                result.returncode == 0 and abs(parallel - volume) <= 1e-12 * volume,
                result.stderr.strip())
        surface_ids = {(round(float(p["x"]), 9), round(float(p["y"]), 9), round(float(p["z"]), 9))
                       for p in rows}
        result = run(work, CASE_3D % ("  set Region = sphere\n  set Center = 0.5, 0.5, 0.5\n"
                                      "  set Radius = %.17g" % r))
        sphere_ids = {(round(float(p["x"]), 9), round(float(p["y"]), 9), round(float(p["z"]), 9))
                      for p in particles(work)}
        extra = surface_ids - sphere_ids
        missing = sphere_ids - surface_ids
        # the facets' planes come no nearer the centre than r_in
        r_in = min(plane_distance(t, center) for t in sphere)
        between = all(math.dist(x, center) >= r_in for x in missing)
        verdict("the same particles as Region = sphere but %d, all between the facets "
                "and the sphere (%.6f < |x - c| <= %.2f)" % (len(missing), r_in, r),
                not extra and between)

        result = run(work, CASE_3D % "  set Region = surface\n  set Surface file = torus.stl")
        verdict("the torus binary STL fills", result.returncode == 0, result.stderr.strip())
        rows = particles(work)
        volume = sum(float(p["volume"]) for p in rows)
        exact = 2 * math.pi ** 2 * big * small ** 2
        area = 4 * math.pi ** 2 * big * small
        verdict("torus: volume %.6f against 2 pi^2 R r^2 = %.6f (%.2f %%), within A h / 2 = %.4f"
                % (volume, exact, 100 * (volume / exact - 1), area * h / 2),
                abs(volume - exact) <= area * h / 2)
        inside = all((math.hypot(float(p["x"]) - 0.5, float(p["y"]) - 0.5) - big) ** 2
                     + (float(p["z"]) - 0.5) ** 2 <= small ** 2 * 1.0001 for p in rows)
        verdict("torus: every particle inside the torus (none in its hole)", inside)

        write_ascii_stl(os.path.join(work, "open.stl"), sphere[:-1])
        refused("an open surface", run(work, CASE_3D % "  set Region = surface\n  set Surface file = open.stl"),
                "is not closed (3 border edges)")
        refused("a missing surface file",
                run(work, CASE_3D % "  set Region = surface\n  set Surface file = missing.stl"),
                "cannot read the surface file <")
        case_2d = CASE_GROUP.replace("set Region = mesh group\n  set Mesh group = %d",
                                     "set Region = surface\n  set Surface file = sphere.stl")
        refused("Region = surface in 2D", run(work, case_2d),
                "Region = surface fills a closed surface in 3D")

        area2 = write_group_mesh(os.path.join(work, "groups.msh"))
        result = run(work, CASE_GROUP % 2)
        verdict("the mesh group fills", result.returncode == 0, result.stderr.strip())
        rows = particles(work)
        volume = sum(float(p["volume"]) for p in rows)
        verdict("mesh group 2: volume %.15f = the group's area %.15f (1e-12)" % (volume, area2),
                abs(volume - area2) <= 1e-12 * area2)
        verdict("mesh group 2: no particle in group 1 (x < 1.1 + 0.07)",
                all(float(p["x"]) > 1.1 - 1e-12 for p in rows) and len(rows) == 4 * 4)
        refused("an empty mesh group", run(work, CASE_GROUP % 7),
                "Mesh group = 7: no cell of the mesh is in that physical group (the mesh's groups: 1, 2)")
    sys.exit(failures)


if __name__ == "__main__":
    main()
