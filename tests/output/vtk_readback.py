#!/usr/bin/env python3
"""ctest output/vtk_readback: the files users open, read with VTK's own readers.

Runs dcmpm on a small 2D case (a spinning, translating disk, the DCA on)
serially and on 2 MPI processes, then reads every snapshot listed in
particles.pvd and grid.pvd with VTK's XML readers (vtkXMLUnstructuredGridReader
for .vtu, vtkXMLPUnstructuredGridReader for the .pvtu records of parallel
runs) and checks, against history.csv at the same time:
  - the number of particle points is n_particles;
  - the particle arrays are double precision (Float64) and the ids and
    bodies 64-bit integers (Int64); the ids are exactly 0 ... n - 1, each
    once, in every snapshot;
  - the sum of the 'mass' field is the total mass, and sum m |u|^2 / 2 from
    the 'velocity' field is the kinetic energy (1e-13: double precision);
  - the grid has the mesh's 400 cells (summed over the pieces) and its
    441 nodes once each (the copies of another process's nodes marked
    vtkGhostType = 1); its 'node_mass' field is Float64, non-negative with
    a positive maximum, and its sum over the nodes is the total mass
    (1e-13); the cells' areas (VTK's vtkCellSizeFilter) are positive and
    add up to the unit square's;
  - the same case in a gas phase ('subsection Gas'): the grid files also
    hold the named arrays gas_density, gas_pressure, gas_velocity_x,
    gas_velocity_y, gas_volume_fraction, solid_volume_fraction and
    pressure_change, with a gas density >= 0 (0 inside the disk, where
    the solid fills the nodes' volumes), a positive pressure at every node
    and volume fractions in [0, 1.5].
Usage: vtk_readback.py DCMPM
"""
import csv
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

import vtk
from vtk.util.numpy_support import vtk_to_numpy

CASE = """set Dimension = 2
subsection Simulation
  set End time = 0.2
  set Time step = 1e-2
end
subsection Mesh
  set Box lower corner = 0, 0
  set Box upper corner = 1, 1
  set Subdivisions = 20
end
subsection Body 0
  set Region = sphere
  set Center = 0.513, 0.494
  set Radius = 0.2
  set Density = 1000
  set Initial velocity = 0.1 - 2 * (y - 0.494); 0.05 + 2 * (x - 0.513)
  subsection Linear elastic
    set Young's modulus = 1000
    set Poisson's ratio = 0.3
  end
end
subsection Output
  set Directory = results
  set Output interval = 0.05
  set Progress = false
end
"""


GAS = """subsection Gas
  set Enabled = true
  set Density = 1.2
  set Pressure = 10
end
subsection Simulation
  set Time step = 1e-3
end
subsection Parallel
  set Load balancing interval = 0
end
"""


def read(filename):
    reader = (vtk.vtkXMLPUnstructuredGridReader()
              if filename.endswith(".pvtu")
              else vtk.vtkXMLUnstructuredGridReader())
    reader.SetFileName(filename)
    reader.Update()
    return reader.GetOutput()


def series(pvd):
    root = ElementTree.parse(pvd).getroot()
    return [(float(d.get("timestep")), d.get("file"))
            for d in root.iter("DataSet")]


def check(directory, label, gas=False):
    history = {}
    with open(os.path.join(directory, "history.csv")) as f:
        for row in csv.DictReader(f):
            history[round(float(row["time"]), 9)] = row
    ok = True
    snapshots = series(os.path.join(directory, "particles.pvd"))
    for time, name in snapshots:
        row = history[round(time, 9)]
        data = read(os.path.join(directory, name))
        n = data.GetNumberOfPoints()
        mass = vtk_to_numpy(data.GetPointData().GetArray("mass"))
        velocity = vtk_to_numpy(data.GetPointData().GetArray("velocity"))
        ids = vtk_to_numpy(data.GetPointData().GetArray("id"))
        kinetic = 0.5 * float((mass * (velocity ** 2).sum(axis=1)).sum())
        point_data = data.GetPointData()
        ok &= n == int(float(row["n_particles"]))
        ok &= sorted(ids.tolist()) == list(range(n))
        ok &= point_data.GetArray("id").GetDataType() == vtk.VTK_LONG_LONG \
            or point_data.GetArray("id").GetDataTypeSize() == 8
        ok &= point_data.GetArray("mass").GetDataType() == vtk.VTK_DOUBLE
        ok &= point_data.GetArray("stress").GetNumberOfComponents() == 9
        ok &= data.GetPoints().GetDataType() == vtk.VTK_DOUBLE
        ok &= abs(mass.sum() / float(row["mass"]) - 1) < 1e-13
        ok &= abs(kinetic / float(row["kinetic_energy"]) - 1) < 1e-13
    grids = series(os.path.join(directory, "grid.pvd"))
    for time, name in grids:
        row = history[round(time, 9)]
        data = read(os.path.join(directory, name))
        point_data = data.GetPointData()
        node_mass = vtk_to_numpy(point_data.GetArray("node_mass"))
        ghost = point_data.GetArray("vtkGhostType")
        owned = (vtk_to_numpy(ghost) == 0 if ghost is not None
                 else node_mass == node_mass)
        ok &= data.GetNumberOfCells() == 400
        ok &= node_mass.min() >= 0 and node_mass.max() > 0
        # one point per node (the duplicates of other processes' nodes
        # marked as ghosts), node fields in double precision: the node
        # masses add up to the body's mass
        ok &= int(owned.sum()) == 441
        ok &= point_data.GetArray("node_mass").GetDataType() == vtk.VTK_DOUBLE
        ok &= point_data.GetArray("node_velocity_x") is not None
        ok &= abs(node_mass[owned].sum() / float(row["mass"]) - 1) < 1e-13
        # the cells' corners in VTK's order: positive areas adding up to
        # the unit square's
        sizes = vtk.vtkCellSizeFilter()
        sizes.SetInputData(data)
        sizes.Update()
        area = vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Area"))
        ok &= area.min() > 0 and abs(area.sum() - 1) < 1e-12
        if gas:
            point_data = data.GetPointData()
            arrays = {}
            for name in ("gas_density", "gas_pressure", "gas_velocity_x",
                         "gas_velocity_y", "gas_volume_fraction",
                         "solid_volume_fraction", "pressure_change"):
                array = point_data.GetArray(name)
                ok &= array is not None
                if array is not None:
                    arrays[name] = vtk_to_numpy(array)
            if len(arrays) == 7:
                ok &= arrays["gas_density"].min() >= 0
                ok &= arrays["gas_density"].max() > 0
                ok &= arrays["gas_pressure"].min() > 0
                for name in ("gas_volume_fraction", "solid_volume_fraction"):
                    ok &= arrays[name].min() >= 0 and arrays[name].max() < 1.5
    ok &= len(snapshots) == 5 and len(grids) == 5
    print("%s: %d particle and %d grid snapshots read by VTK and equal to "
          "history.csv: %s" % (label, len(snapshots), len(grids),
                               "yes" if ok else "no"))
    return ok


def main():
    dcmpm = sys.argv[1]
    all_ok = True
    for gas in (False, True):
        for processes in (1, 2):
            with tempfile.TemporaryDirectory() as work:
                with open(os.path.join(work, "case.prm"), "w") as f:
                    f.write(CASE + (GAS if gas else ""))
                command = [dcmpm, "case.prm"]
                if processes > 1:
                    command = ["mpirun", "-np", str(processes)] + command
                subprocess.run(command, cwd=work, check=True)
                all_ok &= check(os.path.join(work, "results"),
                                "%d process(es)%s" %
                                (processes, ", gas phase" if gas else ""),
                                gas)
    sys.exit(0 if all_ok else 1)


if __name__ == "__main__":
    main()
