#!/usr/bin/python3
"""Nose and tail of the rod of the paper's Example 3 against time, from the
particle tables of one or more runs of prm/paper_example_3_rod.prm, with
the Alekseevskii-Tate model (tate.py); and the deformed rod and plate at
20, 40 and 70 us coloured by plastic strain (doc/example_3.md).

  report.py OUT_DIR LABEL=RESULTS_DIR [LABEL=RESULTS_DIR ...]

writes OUT_DIR/example_3_positions.png, OUT_DIR/example_3_deformed.png
(from the first run) and prints a table (time, nose, tail per run, Tate).
The nose is the lowest rod particle within a rod radius of the axis (rod
material that has flowed out along the crater wall is not the nose); the
tail is the highest rod particle within that radius that still moves
down faster than half the impact speed (eroded rod material lining the
crater is not the tail).
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tate
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import dcmpm as mpm_results  # noqa: E402  (python/dcmpm: the results reader)

ROD_RADIUS = 2.5e-3


def read_table(paths):
    rows = mpm_results.read_table(paths).rows()
    t = rows[0]["time"] if rows else 0.0
    return t, rows


def nose_tail(rows):
    rod = [r for r in rows
           if r["body"] == 0 and float(r["x"]) < ROD_RADIUS]
    nose = min(float(r["y"]) for r in rod) if rod else float("nan")
    # The rod's rear still moves down at nearly the impact speed; eroded
    # rod material lining the crater moves slowly or up and is not the
    # tail.
    rear = [float(r["y"]) for r in rod
            if float(r["velocity_y"]) < -0.5 * 1700]
    tail = max(rear) if rear else float("nan")
    return nose, tail


def series(directory):
    out = []
    for _, paths in mpm_results.Results(directory).table_files():
        path = paths[0]
        t, rows = read_table(paths)
        nose, tail = nose_tail(rows)
        out.append((t, nose, tail, path))
    return out


def main():
    out_dir = sys.argv[1]
    runs = [a.split("=", 1) for a in sys.argv[2:]]
    data = {label: series(d) for label, d in runs}
    model = tate.integrate()

    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    styles = ["-", "--", ":", "-."]
    for n, (label, s) in enumerate(data.items()):
        t = [x[0] * 1e6 for x in s]
        ax.plot(t, [x[1] * 1e3 for x in s], "b" + styles[n % 4],
                label=f"nose, {label}")
        ax.plot(t, [x[2] * 1e3 for x in s], "r" + styles[n % 4],
                label=f"tail, {label}")
    ax.plot([r[0] * 1e6 for r in model], [r[1] * 1e3 for r in model], "k-",
            lw=0.8, label="Alekseevskii-Tate (semi-infinite target)")
    ax.plot([r[0] * 1e6 for r in model], [r[2] * 1e3 for r in model], "k-",
            lw=0.8)
    ax.axhline(0, color="gray", lw=0.5)
    ax.axhline(49.5, color="gray", lw=0.5)
    ax.set_xlabel("time (us)")
    ax.set_ylabel("z (mm); plate between 0 and 49.5")
    ax.set_xlim(0, 70)
    ax.legend(fontsize=7)
    ax.set_title("Example 3: tungsten rod, 1.7 km/s, into 49.5 mm of steel")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "example_3_positions.png"), dpi=120)

    # The deformed shapes of the first run.
    label, s = runs[0][0], data[runs[0][0]]
    wanted = [20e-6, 40e-6, 70e-6]
    fig, axes = plt.subplots(1, 3, figsize=(10, 5.5), sharey=True)
    for ax, t_w in zip(axes, wanted):
        t, nose, tail, path = min(s, key=lambda x: abs(x[0] - t_w))
        _, rows = read_table(path)
        r = [float(x["x"]) * 1e3 for x in rows]
        z = [float(x["y"]) * 1e3 for x in rows]
        eps = [min(float(x["plastic_strain"]), 2.0) for x in rows]
        sc = ax.scatter(r, z, c=eps, s=0.3, cmap="viridis", vmin=0, vmax=2)
        ax.set_title(f"t = {t * 1e6:.0f} us")
        ax.set_xlabel("r (mm)")
        ax.set_xlim(0, 30)
        ax.set_aspect("equal")
    axes[0].set_ylabel("z (mm)")
    fig.colorbar(sc, ax=axes, label="plastic strain (cut at 2)",
                 shrink=0.7)
    fig.suptitle(f"Example 3, {label}")
    fig.savefig(os.path.join(out_dir, "example_3_deformed.png"), dpi=120)

    print("time_us," + ",".join(f"nose_{l}_mm,tail_{l}_mm" for l in data)
          + ",nose_tate_mm,tail_tate_mm")
    first = data[runs[0][0]]
    for i, (t, _, _, _) in enumerate(first):
        cells = []
        for l, s in data.items():
            if i < len(s):
                cells += [f"{s[i][1] * 1e3:.2f}", f"{s[i][2] * 1e3:.2f}"]
            else:
                cells += ["", ""]
        m = min(model, key=lambda r: abs(r[0] - t))
        cells += [f"{m[1] * 1e3:.2f}", f"{m[2] * 1e3:.2f}"]
        print(f"{t * 1e6:.1f}," + ",".join(cells))


if __name__ == "__main__":
    main()
