"""Print what readers get from a compax fields.xdmf, as exact text, for io_xdmf_writer.cc.

meshio's TimeSeriesReader gives the mesh, times and attributes. The per-step deformed Geometry
(what ParaView shows, skipped by meshio) is read by following the XDMF DataItem into the HDF5
file with h5py. Floats are printed with repr(), which round-trips float64 exactly.

Output, one record per line, tokens separated by spaces:
  points R C v...        cells TYPE R C i...        steps N
  time t                 geometry R C v...          include XPOINTER
  point NAME NDIM dims... v...                      cell NAME NDIM dims... v...
"""
import sys

import h5py
import meshio
import numpy as np

XI = "{http://www.w3.org/2001/XInclude}include"


def floats(a):
    return " ".join(repr(float(v)) for v in np.asarray(a).ravel())


def array_record(tag, name, a):
    a = np.asarray(a)
    dims = " ".join(str(d) for d in a.shape)
    return f"{tag} {name} {a.ndim} {dims} {floats(a)}"


def main(path):
    with meshio.xdmf.TimeSeriesReader(path) as reader:
        points, cells = reader.read_points_cells()
        print(f"points {points.shape[0]} {points.shape[1]} {floats(points)}")
        for block in cells:
            data = block.data
            ints = " ".join(str(int(v)) for v in data.ravel())
            print(f"cells {block.type} {data.shape[0]} {data.shape[1]} {ints}")
        print(f"steps {reader.num_steps}")
        step_grids = reader.collection
        directory = reader.filename.resolve().parent
        for k in range(reader.num_steps):
            t, point_data, cell_data = reader.read_data(k)
            print(f"time {t!r}")
            grid = step_grids[k]
            for inc in grid.iter(XI):
                print(f"include {inc.get('xpointer')}")
            item = grid.find("Geometry/DataItem")
            h5name, h5path = item.text.strip().split(":")
            with h5py.File(directory / h5name, "r") as f:
                g = f[h5path][()]
            print(f"geometry {g.shape[0]} {g.shape[1]} {floats(g)}")
            for name, a in point_data.items():
                print(array_record("point", name, a))
            for name, blocks in cell_data.items():
                print(array_record("cell", name, np.concatenate(blocks)))


if __name__ == "__main__":
    main(sys.argv[1])
