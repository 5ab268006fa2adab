#!/usr/bin/env python3
"""The small-mass study of small_mass_study.py for the stress update
orders: the largest stable step with and without the DCA on the paper's
Example 2 bar and the 2D block, their last particle (row) delta past a
cell boundary, with the linear functions and with the quadratic
B-splines, under USL (the paper's), MUSL and USF (`Algorithm/Stress
update`).

Usage: stress_update_study.py DCMPM [OUTPUT_DIRECTORY]
Takes about 10 minutes with a Release build. Writes
stress_update_study.csv there (default: this script's directory) and
prints the table of doc/shape_functions.md.
"""
import csv
import os
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import small_mass_study  # noqa: E402

ORDERS = ["usl", "musl", "usf"]
FUNCTIONS = ["linear", "quadratic b-spline"]
OFFSETS = [0.001, 0.01, 0.1]


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    dcmpm = os.path.abspath(sys.argv[1])
    target = sys.argv[2] if len(sys.argv) > 2 else here
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for case, (prm, writer, cfl_one, entries) in \
                small_mass_study.CASES.items():
            for functions in FUNCTIONS:
                for order in ORDERS:
                    small_mass_study.CASES[case] = (
                        prm, writer, cfl_one,
                        entries + ["Algorithm/Stress update=" + order])
                    for offset in OFFSETS:
                        with_dca, without = small_mass_study.stable_steps(
                            dcmpm, case, functions, offset, work)
                        rows.append((case, functions, order, offset,
                                     with_dca / cfl_one, without / cfl_one))
                        print("%-5s %-18s %-4s delta/h %-6g with DCA %.3f, "
                              "without %.3f" % rows[-1], flush=True)
                    small_mass_study.CASES[case] = (prm, writer, cfl_one,
                                                    entries)
    with open(os.path.join(target, "stress_update_study.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["case", "shape_functions", "stress_update",
                    "delta_over_h", "dt_with_dca_over_cfl_one",
                    "dt_without_dca_over_cfl_one"])
        w.writerows(rows)
    print("\n| case | shape functions | stress update | delta / h | largest "
          "stable dt / (h / c), with DCA | without DCA | with / without |")
    print("|---|---|---|---|---|---|---|")
    for case, functions, order, offset, with_dca, without in rows:
        print("| %s | %s | %s | %g | %.3f | %.3f | %.2f |"
              % (case, functions, order, offset, with_dca, without,
                 with_dca / without))


if __name__ == "__main__":
    main()
