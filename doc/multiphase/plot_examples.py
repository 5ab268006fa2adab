"""Plots of the paper's Examples 1 and 2 with their air (doc/multiphase.md)
from the histories doc/multiphase/run_examples.sh writes:
    /usr/bin/python3 doc/multiphase/plot_examples.py WORK_DIR
writes doc/multiphase/example_1_air.png, example_1_air_fractions.png,
momentum_exchange.png and example_2_air.png."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import dcmpm as mpm_results  # noqa: E402  (python/dcmpm: the results reader)

work = sys.argv[1]
here = os.path.dirname(os.path.abspath(__file__))


def history(name):
    path = os.path.join(work, name, "history.csv")
    if not os.path.exists(path):
        return None
    return mpm_results.Results(os.path.join(work, name)).history.columns()


P0 = 1.01325e6
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
for name, label, style in [("example1-air", "dt = 8.92e-8 s", "-"),
                           ("example1-air-small", "dt = 8.92e-9 s", "--")]:
    h = history(name)
    if h is None:
        continue
    t = [x * 1e6 for x in h["time"]]
    ax1.plot(t, [p / P0 for p in h["gas_pressure_min"]], style,
             label="gas, smallest node pressure, " + label)
    ax1.plot(t, [p / P0 for p in h["gas_pressure_max"]], style,
             label="gas, largest node pressure, " + label)
    ax2.plot(t, [m / M for m, M in zip(h["momentum_x"], h["mass"])], style,
             label="solid (particles), " + label)
    ax2.plot(t, [m / M for m, M in zip(h["gas_momentum_x"], h["gas_mass"])],
             style, label="gas, " + label)
ax1.set_xlabel("t (us)")
ax1.set_ylabel("P / 1 atm")
ax1.set_ylim(0.999, 1.001)
ax1.legend(fontsize=7)
ax1.set_title("Example 1 in air: gas pressure")
ax2.set_xlabel("t (us)")
ax2.set_ylabel("momentum / mass (cm/s)")
ax2.set_ylim(999, 1001)
ax2.legend(fontsize=7)
ax2.set_title("Example 1 in air: velocities")
fig.tight_layout()
fig.savefig(os.path.join(here, "example_1_air.png"), dpi=110)

# Example 1: the volume fractions at the nodes at the end (the grid files).
pvd = os.path.join(work, "example1-air", "grid.pvd")
if os.path.exists(pvd):
    data = mpm_results.Results(os.path.join(work, "example1-air")).snapshot("grid")
    x = data.points[:, 0]
    fields = {name: data[name]
              for name in ("gas_volume_fraction", "solid_volume_fraction")}
    nodes = sorted({round(v, 9): k for k, v in enumerate(x)}.items())
    xs = [v for v, _ in nodes]
    g = [fields["gas_volume_fraction"][k] for _, k in nodes]
    so = [fields["solid_volume_fraction"][k] for _, k in nodes]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(xs, g, "o-", label="gas (advected, donor cell)")
    ax.plot(xs, so, "s-", label="solid (from the particles, eq. 16)")
    ax.plot(xs, [a + b for a, b in zip(g, so)], "k--", label="sum")
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("volume fraction at the node")
    ax.set_title("Example 1 in air after 5000 steps (t = %s s)"
                 % data.time)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(here, "example_1_air_fractions.png"), dpi=110)

# Momentum between the phases: the slug through still air.
fig, ax = plt.subplots(figsize=(8, 4.5))
for name, label, style in [("drag-slug", "drag 1e5", "-"),
                           ("drag-slug-no-drag", "no drag", "--")]:
    h = history(name)
    if h is None:
        continue
    t = [x * 1e6 for x in h["time"]]
    total = [a + b for a, b in zip(h["momentum_x"], h["gas_momentum_x"])]
    ax.plot(t, h["momentum_x"], style, label="solid, " + label)
    ax.plot(t, [x * 100 for x in h["gas_momentum_x"]], style,
            label="gas x 100, " + label)
    ax.plot(t, total, style, label="total, " + label)
ax.set_xlabel("t (us)")
ax.set_ylabel("momentum (g cm/s)")
ax.legend(fontsize=8)
ax.set_title("A porous slug at 10 m/s through still air")
fig.tight_layout()
fig.savefig(os.path.join(here, "momentum_exchange.png"), dpi=110)

fig, ax = plt.subplots(figsize=(8, 4.5))
for name, label, style in [
        ("bar-vacuum", "vacuum, DCA, dt = 3.0e-8 s", "k-"),
        ("bar-air", "1 % air, DCA, dt = 3.0e-8 s", "r--"),
        ("bar-air-none-3.0e-9", "1 % air, no DCA, dt = 3.0e-9 s", "b:"),
        ("bar-air-none-3.2e-9", "1 % air, no DCA, dt = 3.2e-9 s", "g-.")]:
    h = history(name)
    if h is None:
        continue
    ax.plot([x * 1e6 for x in h["time"]],
            [x * 1e4 for x in h["probe_displacement_x"]], style, label=label)
ax.set_xlabel("t (us)")
ax.set_ylabel("displacement of the last point (um)")
ax.set_ylim(-1.0, 1.0)
ax.legend(fontsize=8)
ax.set_title("Example 2: the bar's last point (x0 = 0.500075 cm)")
fig.tight_layout()
fig.savefig(os.path.join(here, "example_2_air.png"), dpi=110)
