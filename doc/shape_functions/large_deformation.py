#!/usr/bin/env python3
"""The hanging bar (prm/benchmarks/hanging_bar_1d.prm) with linear, uGIMP,
CPDI and CPDI2 functions, against the closed form at rest.

A neo-Hookean bar (nu = 0: mu = E / 2, lambda = 0), L = 1 m,
rho_0 = 1000 kg/m^3, E = 8000 Pa, hung from x = 1 under gravity and damped
to rest: mu (lambda - 1 / lambda) = rho_0 g X, so the stretch at reference
height X is lambda(X) = (q + sqrt(q^2 + 4)) / 2, q = rho_0 g X / mu (2.81
at the top), and the displacement of the material at X is the integral of
lambda - 1 from X to L.

Usage: large_deformation.py DCMPM [OUTPUT_DIRECTORY]
Takes about 10 seconds with a Release build. Writes large_deformation.csv
and large_deformation.png there (default: this script's directory; the
figure needs matplotlib, Debian's python3-matplotlib for /usr/bin/python3)
and prints the table of doc/shape_functions.md.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import dcmpm as mpm_results  # noqa: E402  (python/dcmpm: the results reader)

here = os.path.dirname(os.path.abspath(__file__))
PRM = os.path.join(here, "..", "..", "prm", "benchmarks", "hanging_bar_1d.prm")
RHO, G, MU, L = 1000.0, 9.81, 4000.0, 1.0
A = RHO * G / MU


def stretch_integral(X):
    """The integral of lambda from 0 to X."""
    def part(q):
        r = math.sqrt(q * q + 4)
        return q / 2 * r + 2 * math.log(q + r)
    return (A * X * X / 2 + (part(A * X) - part(0)) / A) / 2


def displacement(X):
    return stretch_integral(L) - stretch_integral(X) - (L - X)


# (shape functions, cells in the bar)
RUNS = [("linear", 20), ("gimp", 20), ("cpdi", 20), ("cpdi", 40),
        ("cpdi2", 20), ("cpdi2", 40)]


def run(dcmpm, functions, cells, work):
    directory = os.path.join(work, "%s_%d" % (functions, cells))
    subprocess.run(
        [dcmpm, PRM,
         "--set", "Algorithm/Shape functions=" + functions,
         "--set", "Mesh/Subdivisions=%d" % (4 * cells),
         "--set", "Output/Directory=" + directory,
         "--set", "Output/Progress=false"],
        check=True, capture_output=True)
    rows = mpm_results.read_table(os.path.join(directory, "particles-00040.csv")).rows()
    n = 2 * cells
    return [((int(r["id"]) + 0.5) * L / n, float(r["x"]),
             float(r["stress_xx"])) for r in rows], n


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    dcmpm = os.path.abspath(sys.argv[1])
    target = sys.argv[2] if len(sys.argv) > 2 else here
    results = []
    with tempfile.TemporaryDirectory() as work:
        for functions, cells in RUNS:
            particles, n = run(dcmpm, functions, cells, work)
            results.append((functions, cells, n, particles))
    with open(os.path.join(target, "large_deformation.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["shape_functions", "cells_in_bar", "X", "x_at_rest",
                    "stress_xx", "x_closed_form", "stress_closed_form"])
        for functions, cells, n, particles in results:
            for X, x, s in sorted(particles):
                w.writerow([functions, cells, "%.6g" % X, "%.9g" % x,
                            "%.6g" % s, "%.9g" % (X - displacement(X)),
                            "%.6g" % (RHO * G * X)])
    print("| shape functions | cells in the bar (h) | particles left | "
          "largest displacement error / free end's %.3f m | largest stress "
          "error / (rho g L) |" % displacement(0))
    print("|---|---|---|---|---|")
    for functions, cells, n, particles in results:
        du = max(abs(X - x - displacement(X)) for X, x, _ in particles)
        ds = max(abs(s - RHO * G * X) for X, _, s in particles)
        print("| %s | %d (%g m) | %d of %d | %.3f | %.4f |"
              % (functions, cells, L / cells, len(particles), n,
                 du / displacement(0), ds / (RHO * G * L)))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    X = [k / 200 for k in range(201)]
    ax.plot(X, [x - displacement(x) for x in X], "k-", label="closed form")
    markers = {"linear": "s", "gimp": "^", "cpdi": "o", "cpdi2": "x"}
    for functions, cells, n, particles in results:
        ax.plot([p[0] for p in particles], [p[1] for p in particles],
                markers[functions], fillstyle="none",
                label="%s, %d cells (%d of %d particles left)"
                % (functions, cells, len(particles), n))
    ax.set_xlabel("reference height X (m)")
    ax.set_ylabel("position at rest x (m)")
    ax.set_title("hanging neo-Hookean bar, stretch 2.81 at the top")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(target, "large_deformation.png"), dpi=110)


if __name__ == "__main__":
    main()
