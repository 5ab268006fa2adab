#!/usr/bin/env python3
"""The small-mass study: the largest stable step with and without the DCA
for every shape function, as the last particle row moves past a node.

The case is prm/small_mass_time_scale.prm (a free 2D elastic block of 20 x
20 particles, h = 0.1, c_p = 1.160, the CFL-1 step h / c_p = 0.0862) with
its right-hand row a distance delta past the cell boundary x = 1
(doc/verification/time_scale_block.py writes the particle file). Which
node gets a small mass depends on the functions' support: the node at
x = 1.1 for the linear ones (delta small), the node at x = 1.2 for the
cubic B-splines (delta small: its support starts at x = 1.0), for the
quadratic B-splines (delta just above h / 2: its support starts at 1.05)
and for uGIMP (delta just above 3 h / 4: the particle domains, h / 4 wide
on each side, reach its hat at 1.1). The offsets below include each
function's critical ones.

Usage: small_mass_study.py DCMPM [OUTPUT_DIRECTORY]
Writes small_mass_study.csv and small_mass_study.png there (default: this
script's directory) and prints the table of doc/shape_functions.md.
"""
import csv
import os
import re
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "verification"))
import time_scale_block  # noqa: E402

FUNCTIONS = ["linear", "gimp", "quadratic b-spline", "cubic b-spline"]
OFFSETS = [0.001, 0.01, 0.1, 0.5, 0.501, 0.51, 0.751, 0.76]
CFL_ONE = 0.1 / 1.160


def stable_steps(dcmpm, functions, offset, work):
    particles = os.path.join(work, "block_%g.txt" % offset)
    time_scale_block.write_block(offset, particles)
    case = os.path.join(here, "..", "..", "prm", "small_mass_time_scale.prm")
    out = subprocess.run(
        [dcmpm, "--find-stable-step", case,
         "--set", "Algorithm/Shape functions=" + functions,
         "--set", "Body 0/Particle file=" + particles,
         "--set", "Output/Directory=" + os.path.join(work, "run"),
         "--set", "Output/Progress=false"],
        capture_output=True, text=True, check=True).stdout
    steps = {}
    for line in out.splitlines():
        m = re.match(r"\|\s*(distribution coefficients|none)\s*\|\s*([0-9.e+-]+)", line)
        if m:
            steps[m.group(1)] = float(m.group(2))
    return steps["distribution coefficients"], steps["none"]


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    dcmpm = os.path.abspath(sys.argv[1])
    target = sys.argv[2] if len(sys.argv) > 2 else here
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for functions in FUNCTIONS:
            for offset in OFFSETS:
                with_dca, without = stable_steps(dcmpm, functions, offset, work)
                rows.append((functions, offset, with_dca, without))
                print("%-20s delta/h %-6g  with DCA %.4g (CFL %.3f), without "
                      "%.4g (CFL %.3f), ratio %.2f"
                      % (functions, offset, with_dca, with_dca / CFL_ONE,
                         without, without / CFL_ONE, with_dca / without),
                      flush=True)
    with open(os.path.join(target, "small_mass_study.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["shape_functions", "delta_over_h", "dt_with_dca",
                    "dt_without_dca"])
        w.writerows(rows)
    print("\n| shape functions | delta / h | largest stable dt / (h / c_p), "
          "with DCA | without DCA | with / without |")
    print("|---|---|---|---|---|")
    for functions, offset, with_dca, without in rows:
        print("| %s | %g | %.3f | %.3f | %.2f |"
              % (functions, offset, with_dca / CFL_ONE, without / CFL_ONE,
                 with_dca / without))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, functions in enumerate(FUNCTIONS):
        data = [r for r in rows if r[0] == functions]
        x = range(len(data))
        colour = "C%d" % k
        ax.plot(x, [r[2] / CFL_ONE for r in data], "o-", color=colour,
                label=functions + ", DCA")
        ax.plot(x, [r[3] / CFL_ONE for r in data], "s--", color=colour,
                label=functions + ", none")
    ax.set_xticks(range(len(OFFSETS)))
    ax.set_xticklabels(["%g" % o for o in OFFSETS])
    ax.set_yscale("log")
    ax.set_xlabel("delta / h (the last row past the cell boundary x = 1)")
    ax.set_ylabel("largest stable dt / (h / c_p)")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(target, "small_mass_study.png"), dpi=110)


if __name__ == "__main__":
    main()
