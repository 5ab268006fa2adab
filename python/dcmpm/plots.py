"""The standard figures of a dcmpm run (matplotlib, no display needed)."""

import os

import numpy


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def energies(results, ax):
    """K, U, the external work W, the plastic work and K + U - W over time."""
    h = results.history
    t = h["time"]
    ax.plot(t, h["kinetic_energy"], label="kinetic K")
    ax.plot(t, h["strain_energy"], label="strain U")
    ax.plot(t, h["external_work"], label="external work W")
    if "plastic_work" in h and numpy.any(h["plastic_work"] != 0):
        ax.plot(t, h["plastic_work"], label="plastic work")
    ax.plot(t, h["total_energy"], "k--", label="K + U - W")
    ax.set_xlabel("t")
    ax.set_ylabel("energy")
    ax.legend(fontsize="small")


def momentum(results, ax):
    """The components of the total momentum over time."""
    h = results.history
    for axis in "xyz":
        name = "momentum_" + axis
        if name in h:
            ax.plot(h["time"], h[name], label=name)
    ax.set_xlabel("t")
    ax.set_ylabel("momentum")
    ax.legend(fontsize="small")


def small_nodes(results, ax):
    """The number of small-mass nodes and the smallest node mass ratio."""
    h = results.history
    ax.plot(h["time"], h["n_small_nodes"], label="small nodes")
    ax.set_xlabel("t")
    ax.set_ylabel("small-mass nodes")
    other = ax.twinx()
    other.semilogy(h["time"], numpy.maximum(h["smallest_mass_ratio"], 1e-300),
                   "C1", label="smallest m_l / max m")
    other.set_ylabel("smallest mass ratio")
    ax.legend(loc="upper left", fontsize="small")
    other.legend(loc="upper right", fontsize="small")


def probe(results, ax):
    """The probe's displacement (Output/Probe particle or point), if any."""
    h = results.history
    names = [n for n in h.names if n.startswith("probe_displacement_")]
    for name in names:
        ax.plot(h["time"], h[name], label=name)
    ax.set_xlabel("t")
    ax.set_ylabel("probe displacement")
    if names:
        ax.legend(fontsize="small")
    return bool(names)


def configuration(results, ax, field="velocity", index=-1):
    """The particles of snapshot @p index in the x-y plane coloured by
    @p field (its magnitude for a vector or tensor)."""
    snapshot = results.snapshot("particles", index)
    values = snapshot[field]
    if values.ndim > 1:
        values = numpy.linalg.norm(values, axis=1)
    points = snapshot.points
    art = ax.scatter(points[:, 0], points[:, 1], c=values, s=4, cmap="viridis")
    ax.set_aspect("equal")
    ax.set_title("t = %.4g" % snapshot.time)
    ax.figure.colorbar(art, ax=ax, label=field)


def standard_figures(results, output, field="velocity"):
    """Write energies.png, momentum.png, small_nodes.png, probe.png (if
    the run has a probe) and configuration.png (if it wrote particle
    snapshots) into @p output; returns the files written."""
    plt = _pyplot()
    os.makedirs(output, exist_ok=True)
    written = []
    for name, draw in (("energies", energies), ("momentum", momentum),
                       ("small_nodes", small_nodes), ("probe", probe)):
        fig, ax = plt.subplots(figsize=(6, 4))
        if draw(results, ax) is False:
            plt.close(fig)
            continue
        fig.tight_layout()
        path = os.path.join(output, name + ".png")
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written.append(path)
    if os.path.exists(results.path("particles.pvd")):
        fig, ax = plt.subplots(figsize=(6, 5))
        configuration(results, ax, field)
        fig.tight_layout()
        path = os.path.join(output, "configuration.png")
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written.append(path)
    return written
