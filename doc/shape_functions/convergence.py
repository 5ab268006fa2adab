#!/usr/bin/env python3
"""Mesh convergence of every shape function on the axially vibrating bar.

A bar 0 <= X <= L = 1, fixed at X = 0 and free at X = L, linear elastic
(E = 100, rho = 1, nu = 0: c = 10), started in its first mode with the
velocity v(X, 0) = v0 sin(pi X / 2L): the wave equation's solution is
u(X, t) = (v0 / omega) sin(pi X / 2L) sin(omega t), omega = pi c / 2L,
sigma = E du/dX. The amplitude v0 / omega = 0.002 L (strain 0.3 %, so the
small-strain solution is within about 0.2 % of the large-deformation one)
is larger than a cell on the finer meshes: particles cross cells, which is
where the linear functions' gradient jumps show (Bardenhagen and Kober
2004; Steffen, Kirby and Berzins 2008). The mesh is [0, 1.25] with 20 to
640 cells (h = L/16 to L/512), 2 particles per cell, fixed steps of 0.1 h
/ c, read at t = T/4 (largest displacement and stress). Errors: the
volume-weighted L2 norms of u_p - u(X_p, t) and sigma_p - sigma(X_p, t)
over the particles, relative to the exact fields' norms.

Usage: convergence.py DCMPM [OUTPUT_DIRECTORY]
Writes convergence.csv and convergence.png there (default: this script's
directory) and prints the table of doc/shape_functions.md (about two
minutes with a Release build).
"""
import csv
import math
import os
import subprocess
import sys
import tempfile
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import dcmpm as mpm_results  # noqa: E402  (python/dcmpm: the results reader)

FUNCTIONS = ["linear", "gimp", "cpdi", "quadratic b-spline", "cubic b-spline"]
CELLS = [20, 40, 80, 160, 320, 640]
E, RHO, L = 100.0, 1.0, 1.0
C = math.sqrt(E / RHO)
OMEGA = math.pi * C / (2 * L)
AMPLITUDE = 0.002 * L
V0 = AMPLITUDE * OMEGA
T_END = 0.25 * 2 * math.pi / OMEGA

CASE = """set Dimension = 1
subsection Simulation
  set End time = {end}
  set Time step mode = fixed
  set Time step = {dt}
end
subsection Mesh
  set Box lower corner = 0
  set Box upper corner = 1.25
  set Subdivisions = {cells}
end
subsection Algorithm
  set Shape functions = {functions}
end
subsection Boundary conditions
  set Velocity conditions = 0: fixed
end
subsection Body 0
  set Region = box
  set Box lower corner = 0
  set Box upper corner = 1
  set Particles per cell per direction = 2
  set Density = {rho}
  set Initial velocity = {v0} * sin(pi * x / 2)
  set Material = linear elastic
  subsection Linear elastic
    set Young's modulus = {E}
    set Poisson's ratio = 0
  end
end
subsection Output
  set Directory = {directory}
  set Output interval = {end}
  set Write particles = false
  set Write grid = false
  set Write particle table = true
  set Progress = false
end
"""


def read_table(filename):
    return {int(r["id"]): r for r in mpm_results.read_table(filename).rows()}


def errors(dcmpm, functions, cells, work):
    h = 1.25 / cells
    directory = os.path.join(work, "%s-%d" % (functions.replace(" ", "_"), cells))
    prm = directory + ".prm"
    with open(prm, "w") as f:
        f.write(CASE.format(end=T_END, dt=0.1 * h / C, cells=cells,
                            functions=functions, rho=RHO, v0=V0, E=E,
                            directory=directory))
    subprocess.run([dcmpm, prm], check=True, capture_output=True)
    tables = sorted(n for n in os.listdir(directory)
                    if n.startswith("particles-") and n.endswith(".csv"))
    start = read_table(os.path.join(directory, tables[0]))
    end = read_table(os.path.join(directory, tables[-1]))
    t = float(next(iter(end.values()))["time"])
    sums = [0.0, 0.0, 0.0, 0.0]
    for k, r in end.items():
        X = float(start[k]["x"])
        v = float(start[k]["volume"])
        u_exact = AMPLITUDE * math.sin(math.pi * X / (2 * L)) * math.sin(OMEGA * t)
        s_exact = (E * AMPLITUDE * math.pi / (2 * L) * math.cos(math.pi * X / (2 * L))
                   * math.sin(OMEGA * t))
        u = float(r["x"]) - X
        s = float(r["stress_xx"])
        sums[0] += v * (u - u_exact) ** 2
        sums[1] += v * u_exact ** 2
        sums[2] += v * (s - s_exact) ** 2
        sums[3] += v * s_exact ** 2
    return math.sqrt(sums[0] / sums[1]), math.sqrt(sums[2] / sums[3])


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    dcmpm = os.path.abspath(sys.argv[1])
    target = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(
        os.path.abspath(__file__))
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for functions in FUNCTIONS:
            for cells in CELLS:
                eu, es = errors(dcmpm, functions, cells, work)
                rows.append((functions, cells, 1.25 / cells, eu, es))
                print("%-20s %4d cells: displacement %.3e, stress %.3e"
                      % (functions, cells, eu, es), flush=True)
    with open(os.path.join(target, "convergence.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["shape_functions", "cells", "h", "displacement_error",
                    "stress_error"])
        w.writerows(rows)
    print("\n| shape functions | h | displacement error | order | stress "
          "error | order |")
    print("|---|---|---|---|---|---|")
    previous = None
    for functions, cells, h, eu, es in rows:
        if previous is None or previous[0] != functions:
            orders = ("", "")
        else:
            orders = ("%.2f" % math.log2(previous[3] / eu),
                      "%.2f" % math.log2(previous[4] / es))
        print("| %s | 1/%d | %.2e | %s | %.2e | %s |"
              % (functions, round(1 / h), eu, orders[0], es, orders[1]))
        previous = (functions, cells, h, eu, es)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for k, functions in enumerate(FUNCTIONS):
        data = [r for r in rows if r[0] == functions]
        axes[0].loglog([r[2] for r in data], [r[3] for r in data], "o-",
                       color="C%d" % k, label=functions)
        axes[1].loglog([r[2] for r in data], [r[4] for r in data], "o-",
                       color="C%d" % k, label=functions)
    for ax, what in zip(axes, ["displacement", "stress"]):
        hs = [1.25 / n for n in CELLS]
        ax.loglog(hs, [0.5 * (h / hs[0]) ** 2 * 1e-1 for h in hs], "k:",
                  label="second order")
        ax.set_xlabel("h")
        ax.set_ylabel("relative L2 error of the " + what)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(target, "convergence.png"), dpi=110)


if __name__ == "__main__":
    main()
