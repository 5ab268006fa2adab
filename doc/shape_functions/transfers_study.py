#!/usr/bin/env python3
"""The velocity transfers with every shape function: the spinning, drifting
free disk of prm/benchmarks/spinning_disk_2d.prm (1 s, CFL 0.1, the DCA
on) with FLIP, PIC, the blend FLIP fraction 0.95 and APIC, and each of
linear, gimp, cpdi, quadratic and cubic B-splines.

Nothing acts on the disk, so what each run loses of its energy K + U and
of its angular momentum about the centre of mass (sum_p m_p (x_p - x_c) x
u_p, from the particle tables at t = 0 and t = 1) is the transfer's doing;
its linear momentum must stay m v0 (the history's momentum_x).

Usage: transfers_study.py DCMPM [OUTPUT_DIRECTORY]
Takes about a minute with a Release build. Writes transfers_study.csv
there (default: this script's directory) and prints the table of
doc/shape_functions.md.
"""
import csv
import os
import subprocess
import sys
import tempfile
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import dcmpm as mpm_results  # noqa: E402  (python/dcmpm: the results reader)

here = os.path.dirname(os.path.abspath(__file__))
PRM = os.path.join(here, "..", "..", "prm", "benchmarks",
                   "spinning_disk_2d.prm")
FUNCTIONS = ["linear", "gimp", "cpdi", "quadratic b-spline",
             "cubic b-spline"]
TRANSFERS = {"FLIP": ["Algorithm/FLIP fraction=1"],
             "blend 0.95": ["Algorithm/FLIP fraction=0.95"],
             "PIC": ["Algorithm/FLIP fraction=0"],
             "APIC": ["Algorithm/Velocity transfer=apic"]}


def angular_momentum(table):
    rows = mpm_results.read_table(table).rows()
    m = [float(r["mass"]) for r in rows]
    x = [float(r["x"]) for r in rows]
    y = [float(r["y"]) for r in rows]
    u = [float(r["velocity_x"]) for r in rows]
    v = [float(r["velocity_y"]) for r in rows]
    total = sum(m)
    xc = sum(mi * xi for mi, xi in zip(m, x)) / total
    yc = sum(mi * yi for mi, yi in zip(m, y)) / total
    return sum(mi * ((xi - xc) * vi - (yi - yc) * ui)
               for mi, xi, yi, ui, vi in zip(m, x, y, u, v))


def run(dcmpm, functions, entries, work):
    directory = os.path.join(work, "run")
    subprocess.run(
        [dcmpm, PRM, "--overwrite",
         "--set", "Algorithm/Shape functions=" + functions,
         "--set", "Output/Directory=" + directory,
         "--set", "Output/Progress=false"]
        + [a for e in entries for a in ("--set", e)],
        check=True, capture_output=True)
    history = mpm_results.Results(directory).history.rows()
    energy = [float(r["kinetic_energy"]) + float(r["strain_energy"])
              for r in history]
    momentum = [float(r["momentum_x"]) for r in history]
    L0 = angular_momentum(os.path.join(directory, "particles-00000.csv"))
    L1 = angular_momentum(os.path.join(directory, "particles-00001.csv"))
    return (1 - energy[-1] / energy[0], L1 / L0 - 1,
            max(abs(p / momentum[0] - 1) for p in momentum))


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    dcmpm = os.path.abspath(sys.argv[1])
    target = sys.argv[2] if len(sys.argv) > 2 else here
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for functions in FUNCTIONS:
            for transfer, entries in TRANSFERS.items():
                lost, angular, momentum = run(dcmpm, functions, entries, work)
                rows.append((functions, transfer, lost, angular, momentum))
                print("%-20s %-10s K + U lost %.4f, angular momentum change "
                      "%+.4f, momentum error %.1e"
                      % (functions, transfer, lost, angular, momentum),
                      flush=True)
    with open(os.path.join(target, "transfers_study.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["shape_functions", "transfer", "energy_lost_fraction",
                    "angular_momentum_change_fraction",
                    "largest_momentum_error_fraction"])
        for r in rows:
            w.writerow([r[0], r[1], "%.6g" % r[2], "%.6g" % r[3],
                        "%.3g" % r[4]])
    print("\n| shape functions | transfer | K + U lost | angular momentum "
          "change | largest momentum error |")
    print("|---|---|---|---|---|")
    for functions, transfer, lost, angular, momentum in rows:
        print("| %s | %s | %.1f %% | %+.1f %% | %.0e |"
              % (functions, transfer, 100 * lost, 100 * angular, momentum))


if __name__ == "__main__":
    main()
