#!/usr/bin/env python3
"""Compare two dcmpm runs: history.csv row by row and the particle table
of the last snapshot (all pieces of a parallel run, sorted by id). Prints
the largest difference of each, relative to the largest magnitude of its
column, or of its vector's or tensor's components (momenta relative to
sqrt(2 m K), since a spinning body's momentum is zero up to round-off), and exits with 1 if one is above the tolerance
(default 1e-12).

    compare_runs.py REFERENCE_DIR RUN_DIR [TOLERANCE]
"""
import csv
import glob
import os
import re
import sys


def read(paths):
    header, rows = None, []
    for path in paths:
        with open(path) as f:
            lines = list(csv.reader(f))
        header = lines[0]
        rows += [[float(x) for x in line] for line in lines[1:]]
    return header, rows


def last_table(directory):
    """The pieces particles-NNNNN(.RRRR).csv of the highest NNNNN."""
    numbers = {}
    for path in glob.glob(os.path.join(directory, "particles-*.csv")):
        number = int(re.match(r"particles-(\d+)", os.path.basename(path))[1])
        numbers.setdefault(number, []).append(path)
    return sorted(numbers[max(numbers)])


def difference(a, b, label):
    header_a, rows_a = a
    header_b, rows_b = b
    if header_a != header_b or len(rows_a) != len(rows_b):
        print("%s: the files differ in columns or rows (%d, %d)"
              % (label, len(rows_a), len(rows_b)))
        return float("inf")
    worst, column = 0.0, ""
    # The components of a vector or tensor (velocity_x, stress_xy,
    # dashpot_force_y) share the scale of the largest one: a component
    # that stays at round-off (the lateral force on a column loaded along
    # its axis) is measured against the others.
    groups = {}
    for j, name in enumerate(header_a):
        match = re.match(r"(.*)_[xyz]{1,2}$", name)
        groups.setdefault(match[1] if match else name, []).append(j)
    group_scale = {}
    for members in groups.values():
        largest = max(abs(r[j]) for r in rows_a for j in members)
        for j in members:
            group_scale[j] = largest
    for j in range(len(header_a)):
        scale = group_scale[j] or 1.0
        if header_a[j].endswith("total_energy") and \
                "kinetic_energy" in header_a:
            # K + U - W, zero up to the scheme's error: against K + U.
            k, u = (header_a.index(n) for n in ("kinetic_energy",
                                                 "strain_energy"))
            scale = max(scale, max(abs(r[k]) + abs(r[u]) for r in rows_a))
        if header_a[j].startswith("momentum_"):
            # The momentum of a spinning body is zero up to round-off:
            # measure it against m v = sqrt(2 m K) instead.
            m = max(r[header_a.index("mass")] for r in rows_a)
            k = max(r[header_a.index("kinetic_energy")] for r in rows_a)
            scale = (2 * m * k) ** 0.5 or 1.0
        d = max(abs(x[j] - y[j]) for x, y in zip(rows_a, rows_b)) / scale
        if d > worst:
            worst, column = d, header_a[j]
    if worst > 0:
        print("%s: largest difference in %s" % (label, column))
    return worst


def main():
    reference, run = sys.argv[1], sys.argv[2]
    tolerance = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-12
    history = difference(read([os.path.join(reference, "history.csv")]),
                         read([os.path.join(run, "history.csv")]),
                         "history")
    tables = []
    for directory in (reference, run):
        header, rows = read(last_table(directory))
        rows.sort(key=lambda r: r[header.index("id")])
        tables.append((header, rows))
    particles = difference(tables[0], tables[1], "particles")
    print("history difference %.3g, final particle difference %.3g"
          % (history, particles))
    sys.exit(0 if max(history, particles) <= tolerance else 1)


main()
