"""Plot one field of a compax run on the deformed mesh, from OUTDIR/fields.xdmf.

The deformed mesh is the reference points plus the point field "displacement". 2D: point fields
are interpolated over each triangle, cell fields drawn flat per cell; quadratic triangles are split
into four linear ones through their edge midpoints, which is what tripcolor can draw. 3D: the
particles' boundary faces (faces of one tetrahedron only) are drawn in perspective, each (for
10-node tetrahedra each quarter of a face) coloured by the mean of a point field at its corners or
by its tetrahedron's cell value. Multi-component fields are shown as their magnitude.
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.tri import Triangulation  # noqa: E402
from mpl_toolkits.axes_grid1 import make_axes_locatable  # noqa: E402

import compax_io  # noqa: E402

PROG = "plot_fields.py"

# Corner/midpoint indices of the four sub-triangles of a triangle6 (VTK order: 3 corners, then
# the midpoints of edges 01, 12, 20).
TRI6_SPLIT = np.array([[0, 3, 5], [3, 1, 4], [5, 4, 2], [3, 4, 5]])


def units(field):
    name = field.lower()
    if any(s in name for s in ("mises", "stress", "pressure")):
        return "MPa"
    if "displacement" in name:
        return "mm"
    return ""


def linear_triangles(cells):
    """Linear triangles covering the mesh, and for each the index of the cell it came from."""
    tris, parent, offset = [], [], 0
    for cell_type, conn in cells:
        conn = np.asarray(conn)
        if cell_type == "triangle":
            sub = conn
            owner = np.arange(len(conn))
        elif cell_type == "triangle6":
            sub = conn[:, TRI6_SPLIT].reshape(-1, 3)
            owner = np.repeat(np.arange(len(conn)), len(TRI6_SPLIT))
        else:
            raise compax_io.OutputError(f"cannot plot cell type '{cell_type}' (2D triangles only)")
        tris.append(sub)
        parent.append(owner + offset)
        offset += len(conn)
    return np.concatenate(tris), np.concatenate(parent)


# Corner triples of a tetrahedron's faces, and the VTK/meshio positions of a tetra10's edge nodes.
TET_FACES = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]
TET10_EDGE = {(0, 1): 4, (1, 2): 5, (0, 2): 6, (0, 3): 7, (1, 3): 8, (2, 3): 9}


def boundary_triangles(cells):
    """Triangles covering the boundary of a tetrahedral mesh (10-node faces split in four through
    their edge nodes), and for each the index of the cell it came from."""
    count, faces, offset = {}, [], 0
    for cell_type, conn in cells:
        conn = np.asarray(conn)
        if cell_type not in ("tetra", "tetra10"):
            raise compax_io.OutputError(f"cannot plot cell type '{cell_type}' with tetrahedra")
        for c, nodes in enumerate(conn):
            for f in TET_FACES:
                key = tuple(sorted(nodes[list(f)]))
                count[key] = count.get(key, 0) + 1
                faces.append((key, nodes, f, c + offset))
        offset += len(conn)
    tris, parent = [], []
    for key, nodes, f, c in faces:
        if count[key] != 1:
            continue
        if len(nodes) == 4:
            tris.append(nodes[list(f)])
            parent.append(c)
            continue
        a, b, d = f
        mid = {e: nodes[TET10_EDGE[tuple(sorted(e))]] for e in ((a, b), (b, d), (d, a))}
        A, B, D, ab, bd, da = nodes[a], nodes[b], nodes[d], mid[(a, b)], mid[(b, d)], mid[(d, a)]
        for t in ((A, ab, da), (ab, B, bd), (da, bd, D), (ab, bd, da)):
            tris.append(np.array(t))
            parent.append(c)
    return np.array(tris), np.array(parent)


def plot3d(points, cells, steps, index, field, out):
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    t, point_data, cell_data = steps[index]
    xyz = np.asarray(points, dtype=float).copy()
    if "displacement" in point_data:
        xyz += np.asarray(point_data["displacement"])[:, :3]
    tris, parent = boundary_triangles(cells)
    raw = point_data[field] if field in point_data else cell_data[field]
    values = magnitude(raw)
    face_values = values[tris].mean(axis=1) if field in point_data else values[parent]
    norm = matplotlib.colors.Normalize(vmin=face_values.min(), vmax=face_values.max())
    cmap = plt.get_cmap("viridis")
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    ax.add_collection3d(Poly3DCollection(xyz[tris], facecolors=cmap(norm(face_values)), edgecolors="none"))
    lo, hi = xyz.min(axis=0), xyz.max(axis=0)
    for setter, a, b in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), lo, hi):
        setter(a, b)
    ax.set_box_aspect(hi - lo)
    ax.view_init(elev=20, azim=-60)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_zlabel("z [mm]")
    ax.zaxis.set_major_locator(matplotlib.ticker.MaxNLocator(4))  # a flat box has room for few
    label = field if np.ndim(raw) == 1 else f"|{field}|"
    unit = units(field)
    # pad: the colour bar clears the z axis's tick labels.
    fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, shrink=0.7, pad=0.12,
                 label=f"{label} [{unit}]" if unit else label)
    ax.set_title(f"{field}, step {index}, t = {t:g}")
    fig.savefig(out, dpi=150, bbox_inches="tight")
    plt.close(fig)


def magnitude(values):
    values = np.asarray(values, dtype=float)
    return values if values.ndim == 1 else np.linalg.norm(values.reshape(len(values), -1), axis=1)


def plot(points, cells, steps, index, field, out, edges):
    t, point_data, cell_data = steps[index]
    xy = np.asarray(points, dtype=float)[:, :2].copy()
    if "displacement" in point_data:
        xy += np.asarray(point_data["displacement"])[:, :2]
    else:
        print(f"{PROG}: warning: no point field 'displacement', plotting the reference mesh",
              file=sys.stderr)
    tris, parent = linear_triangles(cells)
    tri = Triangulation(xy[:, 0], xy[:, 1], tris)

    fig, ax = plt.subplots(figsize=(7, 6))
    raw = point_data[field] if field in point_data else cell_data[field]
    values = magnitude(raw)
    if field in point_data:
        mesh = ax.tripcolor(tri, values, shading="gouraud", cmap="viridis")
    else:
        mesh = ax.tripcolor(tri, facecolors=values[parent], cmap="viridis")
    if edges:
        ax.triplot(tri, color="k", linewidth=0.2, alpha=0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    label = field if np.ndim(raw) == 1 else f"|{field}|"
    unit = units(field)
    # A colour bar as tall as the (equal-aspect) plot, not as the figure.
    cax = make_axes_locatable(ax).append_axes("right", size="4%", pad=0.1)
    fig.colorbar(mesh, cax=cax, label=f"{label} [{unit}]" if unit else label)
    ax.set_title(f"{field}, step {index}, t = {t:g}")
    fig.savefig(out, dpi=150, bbox_inches="tight")
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.splitlines()[0])
    parser.add_argument("outdir", type=pathlib.Path, help="compax output directory")
    parser.add_argument("--step", type=int, default=-1,
                        help="step index, negative counts from the end (default: last)")
    parser.add_argument("--field", default="von_mises", help="point or cell field (default: von_mises)")
    parser.add_argument("--out", type=pathlib.Path, help="PNG to write (default OUTDIR/<field>.png)")
    parser.add_argument("--edges", action="store_true", help="draw the (sub-)triangle edges")
    args = parser.parse_args(argv)
    out = args.out or args.outdir / f"{args.field}.png"
    try:
        if not args.outdir.is_dir():
            raise compax_io.OutputError(f"output directory '{args.outdir}' does not exist")
        points, cells, steps = compax_io.read_series(args.outdir / "fields.xdmf")
        if not -len(steps) <= args.step < len(steps):
            raise compax_io.OutputError(f"step {args.step} out of range: the series has {len(steps)} steps")
        index = args.step % len(steps)
        step = steps[index]
        if args.field not in step[1] and args.field not in step[2]:
            known = ", ".join(sorted(step[1]) + sorted(step[2])) or "none"
            raise compax_io.OutputError(f"no field '{args.field}' in step {index} (fields: {known})")
        if any(cell_type.startswith("tetra") for cell_type, _ in cells):
            plot3d(points, cells, steps, index, args.field, out)
        else:
            plot(points, cells, steps, index, args.field, out, args.edges)
    except (compax_io.OutputError, OSError) as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
