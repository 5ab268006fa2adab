"""Reading and plotting dcmpm's results.

    import dcmpm
    run = dcmpm.Results("results")
    run.history["kinetic_energy"]          # numpy array, one value per row
    table = run.particle_table()           # the last particles-NNNNN.csv
    snapshot = run.snapshot("particles")   # the last VTU/PVTU snapshot
    snapshot["stress"]                     # (n, 9) array, by field name
    dcmpm.plots.standard_figures(run, "figures")

or from the shell: ``python3 -m dcmpm plot results`` (see ``--help``).

Needs numpy; VTU snapshots need VTK's Python module (Debian's
python3-vtk9), the figures matplotlib (python3-matplotlib).
"""

from .results import Results, Snapshot, Table, read_table  # noqa: F401
from . import plots  # noqa: F401

__all__ = ["Results", "Snapshot", "Table", "read_table", "plots"]
