#!/usr/bin/env python3
"""ctest output/hdf5_readback: `Output/Format = hdf5` read back.

Runs the spinning disk of output/vtk_readback with `Format = hdf5` and with
`Format = vtu`, serially and on 2 MPI processes, and checks:
  - one particles-NNNNN.h5 and one grid-NNNNN.h5 per snapshot whatever the
    number of processes, listed in particles.xdmf and grid.xdmf at the
    times of the VTU run's .pvd series;
  - read with h5py (Debian's python3-h5py), the particle positions equal
    the VTU files' by id exactly, the masses, velocities and stresses to
    single precision (deal.II's patches hold data as float: 2^-23 of the
    field's largest value);
  - the grid's nodes are the mesh's 441 nodes (on 2 processes the nodes
    the processes share appear once per process: 441 distinct), their
    node masses, each node once, add up to the total mass of history.csv
    (1e-6), and there are 400 cells of four nodes;
  - a run stopped at step 8 and resumed from its checkpoint writes the
    uninterrupted run's XDMF series and last snapshot;
  - python/dcmpm reads the HDF5 series (its times, the masses, the cells);
  - VTK's own XDMF reader (vtkXdmfReader, what ParaView uses) opens both
    series and finds the particles and the 400 cells, where the VTK
    module has that reader (ParaView's does; Debian's python3-vtk9 does
    not, and the line says so).
Usage: hdf5_readback.py DCMPM SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

import h5py
import numpy

sys.path.insert(0, os.path.join(sys.argv[2], "python"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dcmpm  # noqa: E402
import vtk_readback  # noqa: E402

failures = 0


def verdict(label, ok):
    global failures
    print("%s: %s" % (label, "yes" if ok else "no"))
    failures += 0 if ok else 1


def single(a, b):
    """Equal to single precision: deal.II's patches (DataOutBase::Patch)
    hold their data as float, which the HDF5 file stores as double."""
    return numpy.allclose(a, b, rtol=0, atol=2 ** -23 * max(numpy.abs(b).max(), 1e-300))


def xdmf_series(path):
    """[(time, file)] of an XDMF temporal collection."""
    root = ElementTree.parse(path).getroot()
    out = []
    for grid in root.iter("Grid"):
        time = grid.find("Time")
        if time is not None:
            item = grid.find("Geometry/DataItem")
            out.append((float(time.get("Value")), item.text.strip().split(":")[0]))
    return out


def vtk_xdmf(path):
    """(points, cells) as VTK's XDMF reader sees them, or None where this
    VTK has none (Debian's python3-vtk9 is built without it; ParaView's
    VTK, python3-paraview, has it)."""
    import vtk
    if not hasattr(vtk, "vtkXdmfReader"):
        return None
    reader = vtk.vtkXdmfReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutputDataObject(0)
    return data.GetNumberOfPoints(), data.GetNumberOfCells()


def main():
    with tempfile.TemporaryDirectory() as work:
        with open(os.path.join(work, "case.prm"), "w") as f:
            f.write(vtk_readback.CASE)
        for processes in (1, 2):
            label = "%d process(es)" % processes
            runs = {}
            for fmt in ("hdf5", "vtu"):
                directory = "%s-%d" % (fmt, processes)
                command = [sys.argv[1], "case.prm", "--set", "Output/Format=" + fmt,
                           "--set", "Output/Directory=" + directory]
                if processes > 1:
                    command = ["mpirun", "-np", str(processes)] + command
                subprocess.run(command, cwd=work, check=True)
                runs[fmt] = os.path.join(work, directory)
            vtu = dcmpm.Results(runs["vtu"])
            h5 = runs["hdf5"]
            particles = xdmf_series(os.path.join(h5, "particles.xdmf"))
            grids = xdmf_series(os.path.join(h5, "grid.xdmf"))
            times = [t for t, _ in vtu.series("particles")]
            files = sorted(f for f in os.listdir(h5) if f.endswith(".h5"))
            verdict(label + ": one .h5 per snapshot (%d), in the XDMF series at the "
                    "VTU run's times" % len(files),
                    [t for t, _ in particles] == times and [t for t, _ in grids] == times
                    and len(files) == 2 * len(times)
                    and all(os.path.exists(os.path.join(h5, f)) for _, f in particles + grids))
            same = True
            for index, (_, name) in enumerate(particles):
                snapshot = vtu.snapshot("particles", index)
                order = numpy.argsort(snapshot["id"])
                with h5py.File(os.path.join(h5, name), "r") as f:
                    ids = f["id"][:, 0]
                    by_id = numpy.argsort(ids)
                    same &= numpy.array_equal(ids[by_id], snapshot["id"][order])
                    same &= numpy.array_equal(f["nodes"][:][by_id], snapshot.points[order, :2])
                    same &= single(f["mass"][:, 0][by_id], snapshot["mass"][order])
                    same &= single(f["velocity"][:, :2][by_id], snapshot["velocity"][order, :2])
                    same &= not f["velocity"][:, 2].any()
                    same &= single(f["stress_xy"][:, 0][by_id], snapshot["stress"][order, 1])
            verdict(label + ": particle positions (exactly), masses, velocities, "
                    "stresses (single precision) = the VTU files' by id", same)
            mass = vtu.history["mass"][-1]
            good = True
            for _, name in grids:
                with h5py.File(os.path.join(h5, name), "r") as f:
                    nodes = f["nodes"][:]
                    node_mass = f["node_mass"][:, 0]
                    _, first = numpy.unique(numpy.round(nodes, 12), axis=0, return_index=True)
                    good &= len(first) == 441 and f["cells"].shape == (400, 4)
                    good &= (processes > 1 or len(nodes) == 441)
                    good &= abs(node_mass[first].sum() / mass - 1) < 1e-6
            verdict(label + ": the grid's 441 nodes and 400 cells, node masses adding up "
                    "to the mass (1e-6: single precision)", good)
            package = dcmpm.Results(h5)
            last = package.snapshot("particles")
            verdict(label + ": python/dcmpm reads the HDF5 series (times, masses)",
                    [t for t, _ in package.series("grid")] == times
                    and single(numpy.sort(last["mass"]),
                               numpy.sort(vtu.snapshot("particles")["mass"]))
                    and package.snapshot("grid").cells.shape == (400, 4))
            particles_seen = vtk_xdmf(os.path.join(h5, "particles.xdmf"))
            grid_seen = vtk_xdmf(os.path.join(h5, "grid.xdmf"))
            if particles_seen is None:
                print(label + ": vtkXdmfReader: not in this VTK, not checked")
            else:
                verdict(label + ": vtkXdmfReader opens both series (%d particles, %d cells)"
                        % (particles_seen[0], grid_seen[1]),
                        particles_seen[0] == int(vtu.history["n_particles"][0])
                        and grid_seen[1] == 400)
        # Stopped at step 8 (a checkpoint) and resumed: the same series.
        command = [sys.argv[1], "case.prm", "--set", "Output/Format=hdf5",
                   "--set", "Output/Directory=resumed", "--stop-after-steps", "8"]
        stopped = subprocess.run(command, cwd=work, capture_output=True).returncode
        resumed = subprocess.run([sys.argv[1], "--resume", "resumed"], cwd=work,
                                 capture_output=True).returncode
        series = xdmf_series(os.path.join(work, "resumed", "particles.xdmf"))
        reference = xdmf_series(os.path.join(work, "hdf5-1", "particles.xdmf"))
        with h5py.File(os.path.join(work, "resumed", series[-1][1]), "r") as f, \
                h5py.File(os.path.join(work, "hdf5-1", reference[-1][1]), "r") as g:
            same = numpy.array_equal(f["nodes"][:], g["nodes"][:])
        verdict("stopped after step 8 and resumed: the XDMF series and the last "
                "snapshot of the uninterrupted run",
                stopped == 143 and resumed == 0 and series == reference and same)
    sys.exit(failures)


if __name__ == "__main__":
    main()
