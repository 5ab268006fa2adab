#!/usr/bin/env python3
"""The granular column collapse against the experiments' scaling laws.

prm/granular_column_collapse.prm (Mohr-Coulomb sand, phi = 30 degrees, on a
bed with Coulomb friction 0.5, against a smooth back wall, the geostatic
K0 stress at the start) for the aspect ratios a = H0 / L0 = 0.5 to 8 with
L0 = 0.1 m on cells of L0 / 10 (2 x 2 particles per cell). For each a:
 - the run at CFL 0.5 with the distribution coefficients: the final
   deposit's profile, its runout (L_f - L0) / L0 (the front: the end of the
   first gap of a cell's width in the deposit, counted from the wall) and
   its height H_f / L0 at the wall (particle tops: centres + h / 4);
 - the same run without them at CFL 0.5 and 0.25: stopped as unstable
   (the spreading front's small-mass nodes), stalled (more than five times
   the steps of the run with them: the CFL step collapsed as particles at
   the front expanded) or finished.

Usage: column_collapse.py DCMPM [OUTPUT_DIRECTORY]
       column_collapse.py column_collapse.csv [OUTPUT_DIRECTORY]
(the second form prints the table and draws the figure from the CSV the
first wrote; the figure needs matplotlib, Debian's python3-matplotlib for
/usr/bin/python3). About 45 minutes with a Release build on one core.
Writes column_collapse.csv, column_collapse_profiles.csv and
column_collapse.png and prints the table of doc/materials.md.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import dcmpm as mpm_results  # noqa: E402  (python/dcmpm: the results reader)

here = os.path.dirname(os.path.abspath(__file__))
PRM = os.path.join(here, "..", "..", "prm", "granular_column_collapse.prm")
ASPECT_RATIOS = [0.5, 1, 2, 4, 6, 8]
L0 = 0.1
H = 0.01  # the cell size
G = 9.81


def lube(a):
    """Lube et al. 2005 (2D), as quoted by Lagree, Staron and Popinet 2011."""
    return 1.2 * a if a < 2.3 else 1.9 * a ** (2 / 3)


def lajeunesse(a):
    """Lajeunesse et al. 2005 (2D), as quoted by Lagree et al. 2011."""
    return 1.8 * a if a < 3 else 2.3 * a ** (2 / 3)


def case_entries(a, directory):
    height = a * L0
    width = L0 * (1.5 + 3.5 * max(lajeunesse(a), 1))
    nx, ny = round(width / H), round((height + 2 * H) / H)
    end = 0.4 + 5 * math.sqrt(height / G)
    return ["Mesh/Box upper corner=%g, %g" % (nx * H, ny * H),
            "Mesh/Subdivisions=%d, %d" % (nx, ny),
            "Body 0/Box upper corner=%g, %g" % (L0, height),
            "Initial stress/Constants=K0 = 0.5, rho = 1800, g = 9.81, H = %g"
            % height,
            "Simulation/End time=%g" % end,
            "Output/Directory=" + directory,
            "Output/Output interval=%g" % end,
            "Output/Write grid=false",
            "Output/Write particles=false",
            "Output/Progress=false"]


def run(dcmpm, a, work, extra):
    directory = os.path.join(work, "run")
    start = time.time()
    result = subprocess.run(
        [dcmpm, PRM, "--overwrite"]
        + [x for e in case_entries(a, directory) + extra for x in ("--set", e)],
        capture_output=True, text=True)
    return result, directory, time.time() - start


def finished(directory, a):
    """Whether the run reached its end time."""
    history = mpm_results.Results(directory).history
    end = 0.4 + 5 * math.sqrt(a * L0 / G)
    return float(history["time"][-1]) >= end * (1 - 1e-9)


def deposit(directory):
    """The final particle table's profile: top per cell column."""
    rows = mpm_results.Results(directory).particle_table().rows()
    top = {}
    for r in rows:
        column = int(float(r["x"]) / H)
        top[column] = max(top.get(column, 0.0), float(r["y"]) + H / 4)
    front = 0
    while front in top:
        front += 1
    return top, (front * H - L0) / L0, top.get(0, 0.0) / L0


def measure(dcmpm, work):
    rows, profiles = [], []
    for a in ASPECT_RATIOS:
        result, directory, wall = run(dcmpm, a, work, [])
        if result.returncode != 0:
            sys.exit("a = %g with the distribution coefficients failed:\n%s"
                     % (a, result.stderr))
        top, runout, height = deposit(directory)
        history = mpm_results.Results(directory).history.rows()
        steps = int(history[-1]["step"])
        smallest = min(float(r["smallest_mass_ratio"]) for r in history[1:])
        for column in sorted(top):
            profiles.append({"a": a, "x_over_L0": (column + 0.5) * H / L0,
                             "top_over_L0": top[column] / L0})
        # Without them, at CFL 0.5 and 0.25: stopped as unstable, stalled
        # (more than five times the steps of the run with them: the step
        # collapsed as particles at the front expanded), or finished.
        outcomes = {}
        for cfl in (0.5, 0.25):
            result, directory, _ = run(
                dcmpm, a, work,
                ["Algorithm/Small mass algorithm=none",
                 "Simulation/CFL number=%g" % cfl,
                 "Simulation/Maximum number of steps=%d" % (5 * steps)])
            if result.returncode != 0:
                outcomes[cfl] = "unstable"
            elif finished(directory, a):
                outcomes[cfl] = "finished"
            else:
                outcomes[cfl] = "stalled"
        rows.append({"a": a, "runout": runout, "height": height,
                     "lube": lube(a), "lajeunesse": lajeunesse(a),
                     "lube_height": a if a < 1 else a ** 0.4,
                     "steps": steps, "wall_s": round(wall, 1),
                     "smallest_mass_ratio": smallest,
                     "without_dca_cfl_0.5": outcomes[0.5],
                     "without_dca_cfl_0.25": outcomes[0.25]})
        print(rows[-1], flush=True)
    return rows, profiles


def table(rows):
    print("| a | runout (L_f - L0) / L0 | Lube 2005 | Lajeunesse 2005 | "
          "H_f / L0 | Lube's height | steps (DCA, CFL 0.5) | smallest m_i / "
          "m_neighbour | without the DCA, CFL 0.5 | CFL 0.25 |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %g | %.2f | %.2f | %.2f | %.2f | %.2f | %s | %.1e | %s | %s |"
              % (float(r["a"]), float(r["runout"]), float(r["lube"]),
                 float(r["lajeunesse"]), float(r["height"]),
                 float(r["lube_height"]), r["steps"],
                 float(r["smallest_mass_ratio"]), r["without_dca_cfl_0.5"],
                 r["without_dca_cfl_0.25"]))


def figure(rows, profiles, output):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
    for a in ASPECT_RATIOS:
        p = [q for q in profiles if float(q["a"]) == a]
        left.plot([float(q["x_over_L0"]) for q in p],
                  [float(q["top_over_L0"]) for q in p], label="a = %g" % a)
    left.set_xlabel("x / L0")
    left.set_ylabel("deposit height / L0")
    left.set_title("final deposits (dcmpm, Mohr-Coulomb, DCA)")
    left.legend()
    a = [float(r["a"]) for r in rows]
    fine = [0.4 + 0.05 * i for i in range(160)]
    right.loglog(a, [float(r["runout"]) for r in rows], "o", label="dcmpm")
    right.loglog(fine, [lube(x) for x in fine], "-",
                 label="Lube et al. 2005 (fit)")
    right.loglog(fine, [lajeunesse(x) for x in fine], "--",
                 label="Lajeunesse et al. 2005 (fit)")
    right.set_xlabel("a = H0 / L0")
    right.set_ylabel("(L_f - L0) / L0")
    right.set_title("runout")
    right.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(output, "column_collapse.png"), dpi=110)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    output = sys.argv[2] if len(sys.argv) > 2 else here
    if sys.argv[1].endswith(".csv"):
        rows = list(csv.DictReader(open(sys.argv[1])))
        profiles = list(csv.DictReader(open(os.path.join(
            os.path.dirname(os.path.abspath(sys.argv[1])),
            "column_collapse_profiles.csv"))))
    else:
        with tempfile.TemporaryDirectory() as work:
            rows, profiles = measure(os.path.abspath(sys.argv[1]), work)
        for name, data in (("column_collapse.csv", rows),
                           ("column_collapse_profiles.csv", profiles)):
            with open(os.path.join(output, name), "w", newline="") as out:
                writer = csv.DictWriter(out, fieldnames=list(data[0]))
                writer.writeheader()
                writer.writerows(data)
    table(rows)
    figure(rows, profiles, output)


if __name__ == "__main__":
    main()
