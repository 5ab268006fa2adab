#!/usr/bin/env python3
"""ctest output/python_package: the Python package python/dcmpm/ on a run.

Runs a spinning, translating elastic disk with a probe and particle tables,
serially and on 2 MPI processes, and reads both with the package:
  - history: the total mass is constant and equals the particle table's
    mass sum and the particle snapshot's (1e-13);
  - the particle table of a parallel run (its pieces joined) equals the
    serial one, the particles matched by their initial positions (1e-12:
    a region's particles are numbered per process); the VTU/PVTU particle snapshot holds
    the table's positions and masses by id (1e-15: both double precision);
  - the grid snapshot has each of the 441 nodes once (ghost copies of a
    parallel run dropped), their node masses adding up to the total mass,
    and, serially, the 400 cells of four nodes;
  - run.json says "finished", parameters.prm gives Output/Directory;
  - `python3 -m dcmpm plot DIR` writes energies, momentum, small-node,
    probe and configuration PNG files; for a directory that does not exist
    it exits with 2 and one line.
Usage: python_package.py DCMPM SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile

import numpy

sys.path.insert(0, os.path.join(sys.argv[2], "python"))
import dcmpm  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtk_readback  # noqa: E402

# The spinning disk of output/vtk_readback, with particle tables and a
# probe (a later 'set' of an entry overrides the earlier one).
CASE = vtk_readback.CASE + """subsection Output
  set Write particle table = true
  set Probe point = 0.7, 0.5
end
"""

failures = 0


def verdict(label, ok):
    global failures
    print("%s: %s" % (label, "yes" if ok else "no"))
    failures += 0 if ok else 1


def close(a, b, tolerance):
    return abs(a - b) <= tolerance * max(abs(a), abs(b))


def main():
    runs = {}
    with tempfile.TemporaryDirectory() as work:
        for processes in (1, 2):
            directory = os.path.join(work, "np%d" % processes)
            os.makedirs(directory)
            with open(os.path.join(directory, "case.prm"), "w") as f:
                f.write(CASE)
            command = [sys.argv[1], "case.prm"]
            if processes > 1:
                command = ["mpirun", "-np", str(processes)] + command
            subprocess.run(command, cwd=directory, check=True)
            runs[processes] = dcmpm.Results(os.path.join(directory, "results"))

        for processes, run in runs.items():
            label = "%d process(es)" % processes
            h = run.history
            mass = h["mass"]
            table = run.particle_table()
            particles = run.snapshot("particles")
            verdict(label + ": history's mass constant, = the table's and the "
                    "snapshot's mass sums (1e-13)",
                    numpy.all(abs(mass - mass[0]) <= 1e-13 * mass[0])
                    and close(table["mass"].sum(), mass[-1], 1e-13)
                    and close(particles["mass"].sum(), mass[-1], 1e-13))
            by_id = table.sorted_by("id")
            order = numpy.argsort(particles["id"])
            verdict(label + ": the VTU snapshot holds the table's positions and masses by id",
                    len(particles) == len(table) == int(h["n_particles"][-1])
                    and numpy.allclose(particles.points[order, 0], by_id["x"], rtol=0, atol=1e-15)
                    and numpy.allclose(particles.points[order, 1], by_id["y"], rtol=0, atol=1e-15)
                    and numpy.allclose(particles["mass"][order], by_id["mass"], rtol=1e-15, atol=0))
            grid = run.snapshot("grid")
            verdict(label + ": the grid's 441 nodes once each, their masses adding up to the mass",
                    len(grid) == 441 and close(grid["node_mass"].sum(), mass[-1], 1e-13)
                    and (processes > 1 or grid.cells.shape == (400, 4)))
            verdict(label + ": run.json finished, parameters.prm read",
                    run.run_record()[-1]["status"] == "finished"
                    and run.parameters()["Output/Directory"] == "results"
                    and run.parameters()["Body 0/Linear elastic/Young's modulus"] == "1000")
            verdict(label + ": Table.columns() and rows() agree with the arrays",
                    h.columns()["time"] == h["time"].tolist()
                    and h.rows()[-1]["kinetic_energy"] == h["kinetic_energy"][-1])

        # A region's particles are numbered per process: match the runs'
        # particles by their initial positions (the first tables).
        def by_start(run):
            first = run.particle_table(0)
            order = numpy.lexsort((first["y"], first["x"]))
            last = run.particle_table().sorted_by("id")
            return last.select(numpy.searchsorted(last["id"], first["id"][order]))

        serial, parallel = (by_start(runs[k]) for k in (1, 2))
        worst = max(numpy.max(numpy.abs(serial[n] - parallel[n])) /
                    max(numpy.max(numpy.abs(serial[n])), 1e-300)
                    for n in serial.names if n != "id")
        verdict("the 2-process table (pieces joined) equals the serial one (%.1e)" % worst,
                serial.names == parallel.names and worst < 1e-12)

        environment = dict(os.environ, PYTHONPATH=os.path.join(sys.argv[2], "python"))
        result = subprocess.run([sys.executable, "-m", "dcmpm", "plot", runs[2].directory],
                                capture_output=True, text=True, env=environment)
        files = result.stdout.split()
        names = sorted(os.path.basename(f) for f in files)
        pngs = all(open(f, "rb").read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(f) > 1000
                   for f in files)
        verdict("python3 -m dcmpm plot: %s" % ", ".join(names),
                result.returncode == 0 and pngs and names == [
                    "configuration.png", "energies.png", "momentum.png", "probe.png",
                    "small_nodes.png"])
        result = subprocess.run([sys.executable, "-m", "dcmpm", "plot", os.path.join(work, "none")],
                                capture_output=True, text=True, env=environment)
        verdict("python3 -m dcmpm plot of a missing directory: exit 2, one line",
                result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1)
    sys.exit(failures)


if __name__ == "__main__":
    main()
