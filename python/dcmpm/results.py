"""The files of a dcmpm output directory as arrays by field name."""

import csv
import glob
import json
import os
import re
import xml.etree.ElementTree as ElementTree

import numpy


class Table:
    """A CSV file of dcmpm (history.csv, particles-NNNNN.csv): its columns
    as numpy arrays of floats, by name, in the file's order."""

    def __init__(self, names, values):
        self.names = list(names)
        self._columns = {name: numpy.asarray(values[k], dtype=float)
                         for k, name in enumerate(self.names)}

    def __getitem__(self, name):
        try:
            return self._columns[name]
        except KeyError:
            raise KeyError("no column '%s' (the columns: %s)"
                           % (name, ", ".join(self.names))) from None

    def __contains__(self, name):
        return name in self._columns

    def __len__(self):
        return len(self._columns[self.names[0]]) if self.names else 0

    def columns(self):
        """{name: list of floats}: the form plain Python code iterates."""
        return {name: self._columns[name].tolist() for name in self.names}

    def rows(self):
        """[{name: float}, ...], one dict per row."""
        return [dict(zip(self.names, values))
                for values in zip(*(self._columns[n].tolist() for n in self.names))]

    def select(self, mask):
        """The rows where the boolean array @p mask is true (or the rows
        of the integer indices @p mask, in their order)."""
        return Table(self.names, [self._columns[n][mask] for n in self.names])

    def sorted_by(self, name):
        """The rows in the order of column @p name (e.g. "id")."""
        order = numpy.argsort(self._columns[name], kind="stable")
        return Table(self.names, [self._columns[n][order] for n in self.names])


def read_table(paths):
    """Read one CSV file, or the pieces of one snapshot of a parallel run
    (a list of files with the same header) joined, as a Table."""
    if isinstance(paths, str):
        paths = [paths]
    names, columns = None, None
    for path in paths:
        with open(path) as f:
            reader = csv.reader(f)
            header = next(reader)
            if names is None:
                names, columns = header, [[] for _ in header]
            elif header != names:
                raise ValueError("%s: its columns differ from %s's" % (path, paths[0]))
            for row in reader:
                for k, value in enumerate(row):
                    columns[k].append(float(value))
    return Table(names or [], columns or [])


class Snapshot:
    """One VTU snapshot (a .vtu file or a .pvtu record and its pieces):
    the points (n, 3), the point arrays by name, and for the grid its
    cells (in a parallel run's grid: none, see Results.snapshot()).
    Grid points that a piece holds for another process (vtkGhostType = 1)
    are left out, so each node appears once."""

    def __init__(self, time, points, arrays, cells=None):
        self.time = time
        self.points = points
        self.arrays = arrays
        self.cells = cells

    def __getitem__(self, name):
        try:
            return self.arrays[name]
        except KeyError:
            raise KeyError("no array '%s' (the arrays: %s)"
                           % (name, ", ".join(sorted(self.arrays)))) from None

    def __contains__(self, name):
        return name in self.arrays

    def __len__(self):
        return len(self.points)


def _read_vtk(path):
    import vtk  # Debian's python3-vtk9
    from vtk.util.numpy_support import vtk_to_numpy
    reader = (vtk.vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu")
              else vtk.vtkXMLUnstructuredGridReader())
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    points = vtk_to_numpy(data.GetPoints().GetData()) if data.GetNumberOfPoints() \
        else numpy.zeros((0, 3))
    point_data = data.GetPointData()
    arrays = {point_data.GetArrayName(k): vtk_to_numpy(point_data.GetArray(k))
              for k in range(point_data.GetNumberOfArrays())}
    cells = None
    if data.GetNumberOfCells() and data.GetCellType(0) != vtk.VTK_VERTEX:
        cells = vtk_to_numpy(data.GetCells().GetConnectivityArray()).reshape(
            data.GetNumberOfCells(), -1)
    return points, arrays, cells


def _read_hdf5(path, time):
    """An HDF5 snapshot: `nodes` padded to 3 coordinates, each dataset an
    array ((n,) for a scalar), `cells` the connectivity (none for the
    particles' vertices)."""
    import h5py  # Debian's python3-h5py
    with h5py.File(path, "r") as f:
        nodes = f["nodes"][:]
        points = numpy.zeros((len(nodes), 3))
        points[:, :nodes.shape[1]] = nodes
        arrays = {}
        for name in f:
            if name not in ("nodes", "cells"):
                values = f[name][:]
                arrays[name] = values[:, 0] if values.shape[1] == 1 else values
        cells = f["cells"][:]
    return Snapshot(time, points, arrays, cells if cells.shape[1] > 1 else None)


class Results:
    """A dcmpm output directory: history.csv, the particle tables, the
    PVD/VTU series, parameters.prm and run.json."""

    def __init__(self, directory):
        if not os.path.isdir(directory):
            raise FileNotFoundError("no output directory <%s>" % directory)
        self.directory = directory
        self._history = None

    def path(self, name):
        return os.path.join(self.directory, name)

    @property
    def history(self):
        """history.csv as a Table (read once)."""
        if self._history is None:
            self._history = read_table(self.path("history.csv"))
        return self._history

    def run_record(self):
        """The records of run.json (one per start), as dicts of strings."""
        with open(self.path("run.json")) as f:
            return json.load(f)["runs"]

    def parameters(self):
        """{"Subsection/Entry": value} from parameters.prm."""
        entries, sections = {}, []
        with open(self.path("parameters.prm")) as f:
            for line in f:
                words = line.split("#")[0].strip()
                if words.startswith("subsection "):
                    sections.append(words[len("subsection "):].strip())
                elif words == "end":
                    sections.pop()
                elif words.startswith("set "):
                    name, _, value = words[4:].partition("=")
                    entries["/".join(sections + [name.strip()])] = value.strip()
        return entries

    def table_files(self):
        """[(snapshot number, [files])]: the particle tables, pieces joined."""
        pieces = {}
        for path in glob.glob(self.path("particles-*.csv")):
            match = re.search(r"particles-(\d+)(\.\d+)?\.csv$", path)
            if match:
                pieces.setdefault(int(match.group(1)), []).append(path)
        return [(n, sorted(pieces[n])) for n in sorted(pieces)]

    def particle_table(self, index=-1):
        """Snapshot @p index (default: the last) of the particle tables,
        all pieces of a parallel run joined, as a Table."""
        files = self.table_files()
        if not files:
            raise FileNotFoundError("<%s> holds no particle table (set 'Output/Write "
                                    "particle table = true')" % self.directory)
        return read_table(files[index][1])

    def series(self, kind="particles"):
        """[(time, file)] of particles.pvd or grid.pvd, or of
        particles.xdmf or grid.xdmf (`Output/Format = hdf5`)."""
        if not os.path.exists(self.path(kind + ".pvd")) and \
                os.path.exists(self.path(kind + ".xdmf")):
            root = ElementTree.parse(self.path(kind + ".xdmf")).getroot()
            return [(float(grid.find("Time").get("Value")),
                     grid.find("Geometry/DataItem").text.strip().split(":")[0])
                    for grid in root.iter("Grid") if grid.find("Time") is not None]
        root = ElementTree.parse(self.path(kind + ".pvd")).getroot()
        return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]

    def snapshot(self, kind="particles", index=-1):
        """Snapshot @p index (default: the last) of the particle or grid
        series (VTU, or a PVTU record of a parallel run, read with VTK; or
        an HDF5 file, read with h5py: Debian's python3-h5py)."""
        time, name = self.series(kind)[index]
        if name.endswith(".h5"):
            return _read_hdf5(self.path(name), time)
        points, arrays, cells = _read_vtk(self.path(name))
        ghost = arrays.pop("vtkGhostType", None)
        if ghost is not None:
            # each node once: the copies of other processes' nodes go, and
            # with them the cells' numbering of the points
            keep = ghost == 0
            points = points[keep]
            arrays = {k: v[keep] for k, v in arrays.items()}
            cells = None
        return Snapshot(time, points, arrays, cells)
