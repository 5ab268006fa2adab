#!/usr/bin/env python3
"""The small-mass study: the largest stable step with and without the DCA
for every shape function, as the last particle (row) moves past a node.

Two cases, each with its last particle a distance delta past a cell
boundary:
 - bar: the paper's Example 2 (prm/vibrating_bar_1d.prm: 81 particles at
   x_p = (delta / h + n / 2) h, h = 0.0125 cm, fixed at x = 0, the last
   particle at 0.5 + delta; CFL-1 step h / c = 5.59e-8 s);
 - block: prm/small_mass_time_scale.prm (a free 2D elastic block of 20 x
   20 particles, h = 0.1, c_p = 1.160, the CFL-1 step h / c_p = 0.0862)
   with its right-hand row at x = 1 + delta
   (doc/verification/time_scale_block.py writes the particle file).
Which
node gets a small mass depends on the functions' support: the next node
(x = 1.1 in the block) for the linear ones (delta small), the node at x = 1.2 for the
cubic B-splines (delta small: its support starts at x = 1.0), for the
quadratic B-splines (delta just above h / 2: its support starts at 1.05)
and for uGIMP and CPDI (delta just above 3 h / 4: the particle domains,
h / 4 wide on each side, reach its hat at 1.1). The offsets below include each
function's critical ones.

Usage: small_mass_study.py DCMPM [OUTPUT_DIRECTORY]
       small_mass_study.py small_mass_study.csv [OUTPUT_DIRECTORY]
(the second form prints the table and draws the figure from a CSV file the
first wrote; the figure needs matplotlib, Debian's python3-matplotlib for
/usr/bin/python3)
Takes about 10 minutes with a Release build; the steps are bisected to
3 %.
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

FUNCTIONS = ["linear", "gimp", "cpdi", "quadratic b-spline", "cubic b-spline"]
OFFSETS = [0.001, 0.01, 0.1, 0.5, 0.51, 0.76]
PRM = os.path.join(here, "..", "..", "prm")


def write_bar(offset, filename, h=0.0125):
    with open(filename, "w") as out:
        out.write("# 81 particles at (%g + n / 2) h\n" % offset)
        for n in range(81):
            out.write("%.15g\n" % ((offset + n / 2) * h))


# name: (case file, particle file writer, CFL-1 step, entries): the bar
# for half its period (an unstable step blows up within far fewer steps).
CASES = {
    "bar": ("vibrating_bar_1d.prm", write_bar, 0.0125 / (1e11 / 2) ** 0.5,
            ["Simulation/End time=5e-6"]),
    "block": ("small_mass_time_scale.prm", time_scale_block.write_block,
              0.1 / 1.160, []),
}


def stable_steps(dcmpm, case, functions, offset, work):
    prm, writer, _, entries = CASES[case]
    particles = os.path.join(work, "%s_%g.txt" % (case, offset))
    writer(offset, particles)
    case = os.path.join(PRM, prm)
    out = subprocess.run(
        [dcmpm, "--find-stable-step", case,
         "--set", "Algorithm/Shape functions=" + functions,
         "--set", "Body 0/Particle file=" + particles,
         "--set", "Output/Directory=" + os.path.join(work, "run"),
         "--set", "Output/Progress=false",
         "--set", "Stable step finder/Relative tolerance=0.03"]
        + [a for e in entries for a in ("--set", e)],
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
    target = sys.argv[2] if len(sys.argv) > 2 else here
    if sys.argv[1].endswith(".csv"):
        with open(sys.argv[1]) as f:
            rows = [(r[0], r[1], float(r[2]), float(r[3]), float(r[4]))
                    for r in list(csv.reader(f))[1:]]
        report(rows, target)
        return
    dcmpm = os.path.abspath(sys.argv[1])
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for case in CASES:
            cfl_one = CASES[case][2]
            for functions in FUNCTIONS:
                for offset in OFFSETS:
                    with_dca, without = stable_steps(dcmpm, case, functions,
                                                     offset, work)
                    rows.append((case, functions, offset, with_dca / cfl_one,
                                 without / cfl_one))
                    print("%-5s %-20s delta/h %-6g  dt / (h / c): with DCA "
                          "%.3f, without %.3f, ratio %.2f"
                          % (case, functions, offset, with_dca / cfl_one,
                             without / cfl_one, with_dca / without),
                          flush=True)
    with open(os.path.join(target, "small_mass_study.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["case", "shape_functions", "delta_over_h",
                    "dt_with_dca_over_cfl_one", "dt_without_dca_over_cfl_one"])
        w.writerows(rows)
    report(rows, target)


def report(rows, target):
    print("\n| case | shape functions | delta / h | largest stable dt / "
          "(h / c), with DCA | without DCA | with / without |")
    print("|---|---|---|---|---|---|")
    for case, functions, offset, with_dca, without in rows:
        print("| %s | %s | %g | %.3f | %.3f | %.2f |"
              % (case, functions, offset, with_dca, without,
                 with_dca / without))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, case in zip(axes, CASES):
        for k, functions in enumerate(FUNCTIONS):
            data = [r for r in rows if r[0] == case and r[1] == functions]
            x = range(len(data))
            colour = "C%d" % k
            ax.plot(x, [r[3] for r in data], "o-", color=colour,
                    label=functions + ", DCA")
            ax.plot(x, [r[4] for r in data], "s--", color=colour,
                    label=functions + ", none")
        ax.set_xticks(range(len(OFFSETS)))
        ax.set_xticklabels(["%g" % o for o in OFFSETS])
        ax.set_yscale("log")
        ax.set_title(case)
        ax.set_xlabel("delta / h (the last particle past a cell boundary)")
        ax.set_ylabel("largest stable dt / (h / c)")
    axes[0].legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(target, "small_mass_study.png"), dpi=110)


if __name__ == "__main__":
    main()
