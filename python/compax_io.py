"""Readers for compax output directories, shared by the plotting scripts and the tests.

history.csv: one row per step, header `step,time,newton_its`, then per rigid body
`<name>_ux,<name>_uy,<name>_fx,<name>_fy,<name>_contact_width`, then more columns.
fields.xdmf + fields.h5: XDMF3 time series written by solver/output/XdmfWriter.cc.
"""
import csv
import pathlib
import xml.etree.ElementTree as ET

import numpy as np


TEXT_COLUMNS = ("stage",)


class OutputError(Exception):
    """A missing or unreadable output file; the scripts turn it into a one-line error."""


def require_file(path):
    path = pathlib.Path(path)
    if not path.parent.is_dir():
        raise OutputError(f"output directory '{path.parent}' does not exist")
    if not path.is_file():
        raise OutputError(f"'{path}' does not exist")
    return path


def read_history(path):
    """Columns of history.csv by name, as float64 arrays, in file order."""
    path = require_file(path)
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r]
    if not rows:
        raise OutputError(f"'{path}' is empty")
    header = [h.strip() for h in rows[0]]
    if any(len(r) != len(header) for r in rows[1:]):
        raise OutputError(f"'{path}': rows do not have the {len(header)} columns of the header")
    # Every column is numeric except `stage` (implicit/explicit), returned as an array of text.
    text = [i for i, h in enumerate(header) if h in TEXT_COLUMNS]
    try:
        values = np.array([[0.0 if i in text else float(v) for i, v in enumerate(r)] for r in rows[1:]], dtype=float)
    except ValueError as e:
        raise OutputError(f"'{path}': {e}") from None
    if values.size == 0:
        values = values.reshape(0, len(header))
    out = {name: values[:, i] for i, name in enumerate(header)}
    for i in text:
        out[header[i]] = np.array([r[i] for r in rows[1:]], dtype=str)
    return out


def rigid_bodies(columns):
    """Names of the rigid bodies: stems of `<name>_fx` columns that also have `<name>_ux`."""
    return [c[:-3] for c in columns if c.endswith("_fx") and c[:-3] + "_ux" in columns]


def read_series(path, use_meshio=True):
    """(points, cells, steps) of an XDMF time series; cells is a list of (meshio type, array),
    steps a list of (time, point_data, cell_data) with one array per field (cells concatenated).
    Read with meshio's TimeSeriesReader, or with h5py alone where meshio is missing."""
    path = require_file(path)
    for name in _h5_files(path):
        if not (path.parent / name).is_file():
            raise OutputError(f"'{path.parent / name}' does not exist")
    meshio = None
    if use_meshio:
        try:
            import meshio
        except ImportError:
            pass
    errors = (KeyError, ValueError, AttributeError, StopIteration)
    errors += (meshio.ReadError,) if meshio else ()
    try:
        return _read_series_meshio(meshio, path) if meshio else _read_series_h5py(path)
    except errors as e:
        raise OutputError(f"'{path}' is not a compax XDMF series: {e!r}") from None


def _read_series_meshio(meshio, path):
    with meshio.xdmf.TimeSeriesReader(path) as reader:
        points, blocks = reader.read_points_cells()
        cells = [(b.type, b.data) for b in blocks]
        steps = []
        for k in range(reader.num_steps):
            t, point_data, cell_data = reader.read_data(k)
            steps.append((t, point_data, {n: np.concatenate(v) for n, v in cell_data.items()}))
    return points, cells, steps


def _h5_files(path):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        raise OutputError(f"'{path}' is not valid XML: {e}") from None
    return {d.text.strip().split(":")[0] for d in root.iter("DataItem") if d.get("Format") == "HDF"}


# XDMF topology names of the cell types compax writes, as meshio names them.
_MESHIO_TYPE = {"Triangle": "triangle", "Triangle_6": "triangle6", "Quadrilateral": "quad",
                "Tetrahedron": "tetra", "Tetrahedron_10": "tetra10", "Hexahedron": "hexahedron"}


def _read_series_h5py(path):
    """The same as read_series without meshio: follows the DataItems of the compax layout."""
    import h5py

    domain = ET.parse(path).getroot().find("Domain")
    files = {}

    def data(item):
        name, h5path = item.text.strip().split(":")
        if name not in files:
            files[name] = h5py.File(path.parent / name, "r")
        return files[name][h5path][()]

    try:
        grids = domain.findall("Grid")
        mesh = next(g for g in grids if g.get("GridType") == "Uniform")
        series = next(g for g in grids if g.get("GridType") == "Collection")
        topo = mesh.find("Topology")
        cells = [(_MESHIO_TYPE[topo.get("TopologyType")], data(topo.find("DataItem")))]
        points = data(mesh.find("Geometry/DataItem"))
        steps = []
        for grid in series.findall("Grid"):
            fields = {"Node": {}, "Cell": {}}
            for a in grid.findall("Attribute"):
                fields[a.get("Center")][a.get("Name")] = data(a.find("DataItem"))
            steps.append((float(grid.find("Time").get("Value")), fields["Node"], fields["Cell"]))
    finally:
        for f in files.values():
            f.close()
    return points, cells, steps
