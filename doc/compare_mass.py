#!/usr/bin/env python3
"""Lumped versus consistent mass on one case, with and without the DCA.

    python3 doc/compare_mass.py CASE.prm [--dcmpm build-release/dcmpm]
                                [--output DIR] [--bar] [--no-bisection]

Runs CASE.prm four ways (Mass matrix = lumped / consistent x Small mass
algorithm = none / distribution coefficients, everything else as in the
file), using only the dcmpm executable and its --set option, and writes to
DIR (default: compare-<case>):

  comparison.md   the table printed on screen
  energy.png      staggered total energy against time, one line per variant
  probe.png       the probe particle's displacement (if the case sets
                  'Output/Probe particle'); with --bar also the
                  wave-equation solution of the paper's vibrating bar

Table columns: whether the run reached its end time at the case's step,
the final relative change of the staggered total energy (the history's
staggered_total_energy: sum_p m_p u_p^n . u_p^{n+1} / 2 + U^n - W^n, which
the explicit scheme conserves up to the mass-matrix dissipation, while
K + U - W at one instant oscillates about it by O(omega dt)), the relative
change of the
momentum, CG iterations per step, wall time per step relative to lumped
mass with the same small-mass setting, and the largest stable step found by
bisection (a run counts as stable when it reaches the end time without the
stability monitor stopping it).
"""

import argparse
import math
import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import dcmpm as mpm_results  # noqa: E402  (python/dcmpm: the results reader)

VARIANTS = [
    ("lumped", "none"),
    ("lumped", "distribution coefficients"),
    ("consistent", "none"),
    ("consistent", "distribution coefficients"),
]


def label(mass, dca):
    return mass + (" + DCA" if dca != "none" else "")


def run(dcmpm, prm, directory, mass, dca, dt=None, write_files=False):
    """Run one variant; return (exit code, stderr, wall seconds, steps)."""
    args = [dcmpm, prm,
            "--set", "Algorithm/Mass matrix=" + mass,
            "--set", "Algorithm/Small mass algorithm=" + dca,
            "--set", "Output/Directory=" + directory, "--overwrite",
            "--set", "Output/Write particles=" + ("true" if write_files else "false"),
            "--set", "Output/Write grid=false",
            "--set", "Output/Progress=true"]
    if dt is not None:
        args += ["--set", "Simulation/Time step=%.6g" % dt]
    result = subprocess.run(args, capture_output=True, text=True)
    match = re.search(r"Finished (\d+) steps to t = \S+ in (\S+) s",
                      result.stdout)
    steps, wall = (int(match.group(1)), float(match.group(2))) if match else (0, 0.0)
    return result.returncode, result.stderr.strip(), wall, steps


def read_history(directory):
    return mpm_results.Results(directory).history.rows()


def case_time_step(prm):
    with open(prm) as f:
        for line in f:
            match = re.match(r"\s*set\s+Time step\s*=\s*(\S+)", line)
            if match:
                return float(match.group(1))
    raise SystemExit("compare_mass.py: the case has no 'Time step' entry")


def largest_stable_step(dcmpm, prm, directory, mass, dca, dt0):
    stable = lambda dt: run(dcmpm, prm, directory, mass, dca, dt)[0] == 0
    if stable(dt0):
        low, high = dt0, None
        for _ in range(5):
            if not stable(2 * low):
                high = 2 * low
                break
            low *= 2
        if high is None:
            return low, ">="
    else:
        high, low = dt0, None
        for _ in range(12):
            if stable(high / 2):
                low = high / 2
                break
            high /= 2
        if low is None:
            return high, "<"
    for _ in range(6):
        middle = math.sqrt(low * high)
        if stable(middle):
            low = middle
        else:
            high = middle
    return low, ""


def bar_tip(t, length=0.5032, modulus=1e11, density=2.0):
    """Tip displacement of the wave-equation solution (tests/bar_wave.h)."""
    c = math.sqrt(modulus / density)
    total = 0.0
    for n in range(1, 400):
        k = (2 * n - 1) * math.pi / (2 * length)
        total += 200 / (length * c * k ** 3) * math.sin(c * k * t)
    return total


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("case")
    parser.add_argument("--dcmpm", default="build-release/dcmpm")
    parser.add_argument("--output")
    parser.add_argument("--bar", action="store_true",
                        help="plot the wave-equation solution of the paper's bar")
    parser.add_argument("--no-bisection", action="store_true")
    options = parser.parse_args()

    prm = os.path.abspath(options.case)
    dcmpm = os.path.abspath(options.dcmpm)
    name = os.path.splitext(os.path.basename(prm))[0]
    output = os.path.abspath(options.output or "compare-" + name)
    os.makedirs(output, exist_ok=True)
    dt0 = case_time_step(prm)

    results = {}
    for mass, dca in VARIANTS:
        directory = os.path.join(output, (mass + "-" + dca).replace(" ", "-"))
        code, error, wall, steps = run(dcmpm, prm, directory, mass, dca)
        rows = read_history(directory)
        first, last = rows[0], rows[-1]
        axes = [k for k in first if k.startswith("momentum_")]
        p0 = math.sqrt(sum(float(first[k]) ** 2 for k in axes))
        dp = math.sqrt(sum((float(last[k]) - float(first[k])) ** 2 for k in axes))
        e0 = float(first["staggered_total_energy"])
        iterations = [int(r["cg_iterations"]) for r in rows[1:]]
        entry = {
            "code": code,
            "error": error,
            "steps": steps,
            "wall_per_step": wall / steps if steps else float("nan"),
            "energy": (float(last["staggered_total_energy"]) - e0) / abs(e0) if e0 else float("nan"),
            "momentum": dp / p0 if p0 else float("nan"),
            "cg": sum(iterations) / len(iterations) if iterations else 0.0,
            "rows": rows,
        }
        if not options.no_bisection:
            entry["largest_dt"] = largest_stable_step(
                dcmpm, prm, os.path.join(output, "bisection"), mass, dca, dt0)
        results[(mass, dca)] = entry
        print("ran", label(mass, dca), file=sys.stderr)

    header = ("| variant | stable at dt = %.3g | final energy change | momentum change "
              "| CG iterations / step | cost / step vs lumped | largest stable dt |" % dt0)
    lines = [header, "|" + "---|" * 7]
    for mass, dca in VARIANTS:
        r = results[(mass, dca)]
        if r["code"] == 0:
            stable = "yes"
        else:
            stable = "no (%s)" % (r["error"].split(":")[1].strip() if ":" in r["error"] else r["code"])
            match = re.search(r"Unstable at step (\d+)", r["error"])
            if match:
                stable = "no (stopped at step %s)" % match.group(1)
        reference = results[("lumped", dca)]
        cost = (r["wall_per_step"] / reference["wall_per_step"]
                if r["code"] == 0 and reference["code"] == 0 else float("nan"))
        if "largest_dt" in r:
            value, qualifier = r["largest_dt"]
            largest = "%s%.3g" % (qualifier, value)
        else:
            largest = "-"
        fmt = lambda x: "%.2e" % x if r["code"] == 0 else "-"
        lines.append("| %s | %s | %s | %s | %.1f | %s | %s |" % (
            label(mass, dca), stable, fmt(r["energy"]), fmt(r["momentum"]), r["cg"],
            "%.2f" % cost if cost == cost else "-", largest))
    table = "\n".join(lines)
    print(table)
    with open(os.path.join(output, "comparison.md"), "w") as f:
        f.write("Case `%s`, dt = %g, %s\n\n%s\n" % (name, dt0, dcmpm, table))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axis = plt.subplots(figsize=(7, 4))
    for mass, dca in VARIANTS:
        rows = results[(mass, dca)]["rows"]
        t = [float(r["time"]) for r in rows]
        e = [float(r["staggered_total_energy"]) for r in rows]
        axis.plot(t, e, label=label(mass, dca) + ("" if results[(mass, dca)]["code"] == 0 else " (stopped)"))
    axis.set_xlabel("time")
    axis.set_ylabel("staggered total energy")
    axis.set_title("%s, dt = %g" % (name, dt0))
    axis.legend()
    figure.tight_layout()
    figure.savefig(os.path.join(output, "energy.png"), dpi=120)

    probe = [k for k in results[VARIANTS[0]]["rows"][0] if k.startswith("probe_displacement_")]
    if probe:
        figure, axis = plt.subplots(figsize=(7, 4))
        for mass, dca in VARIANTS:
            rows = results[(mass, dca)]["rows"]
            t = [float(r["time"]) for r in rows]
            d = [float(r[probe[0]]) for r in rows]
            axis.plot(t, d, label=label(mass, dca) + ("" if results[(mass, dca)]["code"] == 0 else " (stopped)"))
        if options.bar:
            end = float(results[VARIANTS[1]]["rows"][-1]["time"])
            t = [end * k / 400 for k in range(401)]
            axis.plot(t, [bar_tip(x) for x in t], "k--", label="wave equation")
        axis.set_xlabel("time")
        axis.set_ylabel(probe[0])
        axis.legend()
        figure.tight_layout()
        figure.savefig(os.path.join(output, "probe.png"), dpi=120)


if __name__ == "__main__":
    main()
