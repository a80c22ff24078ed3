"""The plotting scripts in python/ on a synthetic output directory (no solver run needed)."""
import pathlib
import subprocess
import sys

import h5py
import matplotlib.image
import numpy as np
import pytest

PYTHON_DIR = pathlib.Path(__file__).resolve().parents[2] / "python"
sys.path.insert(0, str(PYTHON_DIR))
import compax_io  # noqa: E402
import plot_history  # noqa: E402


def write_series(outdir, points, topology, conn, steps):
    """fields.xdmf + fields.h5 in the layout of solver/output/XdmfWriter.cc (see its header).
    steps: list of (time, deformed points, point fields, cell fields), fields as {name: array}."""
    n, gdim = points.shape

    def item(h5path, shape, dtype="Float"):
        dims = " ".join(str(d) for d in shape)
        return (f'<DataItem DataType="{dtype}" Precision="8" Format="HDF" Dimensions="{dims}">'
                f"fields.h5:{h5path}</DataItem>")

    geo = "XY" if gdim == 2 else "XYZ"
    grids = []
    with h5py.File(outdir / "fields.h5", "w") as f:
        f["/mesh/geometry"] = points
        f["/mesh/topology"] = conn.astype(np.int64)
        for k, (t, x, point_fields, cell_fields) in enumerate(steps):
            f[f"/steps/{k}/geometry"] = x
            g = [f'<Grid Name="step_{k}" GridType="Uniform">',
                 '<xi:include xpointer="xpointer(//Grid[@Name=&quot;mesh&quot;]/*[self::Topology])"/>',
                 f'<Geometry GeometryType="{geo}">{item(f"/steps/{k}/geometry", x.shape)}</Geometry>',
                 f'<Time Value="{t!r}"/>']
            for center, kind, fields in (("Node", "point", point_fields), ("Cell", "cell", cell_fields)):
                for name, a in fields.items():
                    a = np.asarray(a, dtype=float)
                    if a.ndim == 2 and a.shape[1] == 2:
                        a = np.column_stack([a, np.zeros(len(a))])
                    path = f"/steps/{k}/{kind}/{name}"
                    f[path] = a
                    atype = "Scalar" if a.ndim == 1 else {3: "Vector", 9: "Tensor"}[a.shape[1]]
                    g.append(f'<Attribute Name="{name}" AttributeType="{atype}" Center="{center}">'
                             f"{item(path, a.shape)}</Attribute>")
            grids.append("\n".join(g) + "\n</Grid>")
    mesh = (f'<Grid Name="mesh" GridType="Uniform">'
            f'<Topology TopologyType="{topology}" NumberOfElements="{len(conn)}" '
            f'NodesPerElement="{conn.shape[1]}">{item("/mesh/topology", conn.shape, "Int")}</Topology>'
            f'<Geometry GeometryType="{geo}">{item("/mesh/geometry", points.shape)}</Geometry></Grid>')
    (outdir / "fields.xdmf").write_text(
        '<?xml version="1.0"?>\n<Xdmf Version="3.0" xmlns:xi="http://www.w3.org/2001/XInclude">\n'
        f'<Domain>\n{mesh}\n<Grid Name="steps" GridType="Collection" CollectionType="Temporal">\n'
        + "\n".join(grids) + "\n</Grid>\n</Domain>\n</Xdmf>\n")


def synthetic_mesh(nx=6, ny=4):
    """A structured Triangle_6 mesh of [0, 2] x [0, 1]: (points, conn)."""
    xs, ys = np.linspace(0, 2, 2 * nx + 1), np.linspace(0, 1, 2 * ny + 1)
    points = np.array([(x, y) for y in ys for x in xs])
    idx = lambda i, j: j * len(xs) + i  # noqa: E731
    conn = []
    for j in range(0, 2 * ny, 2):
        for i in range(0, 2 * nx, 2):
            a, b, c, d = idx(i, j), idx(i + 2, j), idx(i + 2, j + 2), idx(i, j + 2)
            conn.append([a, b, d, idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)])
            conn.append([b, c, d, idx(i + 2, j + 1), idx(i + 1, j + 2), idx(i + 1, j + 1)])
    return points, np.array(conn)


@pytest.fixture
def outdir(tmp_path):
    points, conn = synthetic_mesh()
    steps = []
    for k, t in enumerate([0.0, 0.5, 1.0]):
        u = np.column_stack([0.05 * t * points[:, 0] * points[:, 1], -0.1 * t * points[:, 1]])
        vm = 100.0 * t * (1 + np.sin(3 * points[:, 0]) * points[:, 1])
        ids = (np.arange(len(conn)) >= len(conn) // 2).astype(float)
        steps.append((t, points + u, {"displacement": u, "von_mises": vm},
                      {"particle_id": ids, "plastic_strain": t * np.linspace(0, 1, len(conn))}))
    write_series(tmp_path, points, "Triangle_6", conn, steps)

    s = np.arange(21)
    travel = 0.05 * s
    cols = {"step": s, "time": 0.1 * s, "newton_its": np.full(21, 4.0),
            "top_ux": 1e-4 * travel, "top_uy": -travel, "top_fx": 0.3 * travel,
            "top_fy": -50 * travel**2, "top_contact_width": travel,
            "bottom_ux": 0 * s, "bottom_uy": 0 * s, "bottom_fx": 0 * s,
            "bottom_fy": 48 * travel**2, "bottom_contact_width": travel,
            "max_penetration_ratio": 0.01 * s, "relative_density": 0.6 + 0.01 * s}
    lines = [",".join(cols)] + [",".join(repr(float(cols[c][i])) for c in cols) for i in s]
    (tmp_path / "history.csv").write_text("\n".join(lines) + "\n")
    return tmp_path


def run(script, *args):
    return subprocess.run([sys.executable, str(PYTHON_DIR / script), *map(str, args)],
                          capture_output=True, text=True, timeout=120)


def assert_nontrivial_png(path):
    assert path.is_file(), path
    assert path.stat().st_size > 10_000
    img = matplotlib.image.imread(path)
    assert img.shape[0] > 200 and img.shape[1] > 200
    assert img[..., :3].std() > 0.05  # more than a blank canvas


def test_plot_history_writes_force_displacement(outdir):
    r = run("plot_history.py", outdir)
    assert r.returncode == 0, r.stderr
    assert_nontrivial_png(outdir / "force_displacement.png")
    r = run("plot_history.py", outdir, "--out", outdir / "fd.png")
    assert r.returncode == 0, r.stderr
    assert_nontrivial_png(outdir / "fd.png")


def test_force_displacement_curves(outdir):
    curves = plot_history.curves(compax_io.read_history(outdir / "history.csv"))
    assert sorted(curves) == ["bottom", "top"]
    travel, force = curves["top"]
    np.testing.assert_allclose(travel, 0.05 * np.arange(21) * np.hypot(1, 1e-4))
    # the fixed body is plotted against the moving body's travel, its force along that direction
    np.testing.assert_allclose(curves["bottom"][0], travel)
    d = np.array([1e-4, -1.0]) / np.hypot(1, 1e-4)
    np.testing.assert_allclose(curves["bottom"][1], np.abs(48 * (0.05 * np.arange(21)) ** 2 * d[1]))
    assert force[-1] > 0


def test_plot_fields_default_and_options(outdir):
    r = run("plot_fields.py", outdir)
    assert r.returncode == 0, r.stderr
    assert_nontrivial_png(outdir / "von_mises.png")
    for args, png in ((["--field", "particle_id", "--step", "1"], "particle_id.png"),
                      (["--field", "displacement", "--edges"], "displacement.png"),
                      (["--step", "0", "--out", outdir / "first.png"], "first.png")):
        r = run("plot_fields.py", outdir, *args)
        assert r.returncode == 0, r.stderr
        assert_nontrivial_png(outdir / png)


def test_series_readers_agree(outdir):
    """The h5py fallback reads the same series as meshio's TimeSeriesReader."""
    points, cells, steps = compax_io.read_series(outdir / "fields.xdmf")
    points2, cells2, steps2 = compax_io.read_series(outdir / "fields.xdmf", use_meshio=False)
    np.testing.assert_array_equal(points, points2)
    assert [c[0] for c in cells] == [c[0] for c in cells2] == ["triangle6"]
    np.testing.assert_array_equal(cells[0][1], cells2[0][1])
    assert len(steps) == len(steps2) == 3
    for (t, pd, cd), (t2, pd2, cd2) in zip(steps, steps2):
        assert t == t2 and pd.keys() == pd2.keys() and cd.keys() == cd2.keys()
        for name in pd:
            np.testing.assert_array_equal(pd[name], pd2[name])
        for name in cd:
            np.testing.assert_array_equal(cd[name], cd2[name])


@pytest.mark.parametrize("script", ["plot_history.py", "plot_fields.py"])
def test_missing_outdir_is_exit_2(tmp_path, script):
    r = run(script, tmp_path / "nowhere")
    assert r.returncode == 2
    assert r.stderr.strip() == f"{script}: error: output directory '{tmp_path / 'nowhere'}' does not exist"


@pytest.mark.parametrize("script,name", [("plot_history.py", "history.csv"),
                                         ("plot_fields.py", "fields.xdmf")])
def test_missing_file_is_exit_2(tmp_path, script, name):
    r = run(script, tmp_path)
    assert r.returncode == 2
    assert r.stderr.strip() == f"{script}: error: '{tmp_path / name}' does not exist"


def test_plot_fields_bad_requests_are_exit_2(outdir):
    r = run("plot_fields.py", outdir, "--field", "nope")
    assert r.returncode == 2 and "no field 'nope'" in r.stderr and "von_mises" in r.stderr
    r = run("plot_fields.py", outdir, "--step", "3")
    assert r.returncode == 2 and "out of range" in r.stderr
    (outdir / "fields.h5").rename(outdir / "fields.h5.tmp")
    r = run("plot_fields.py", outdir)
    assert r.returncode == 2 and "fields.h5' does not exist" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_case_study_bad_arguments_are_exit_2(tmp_path):
    """The study commands refuse bad arguments before running anything, with one error line."""
    r = run("case_study.py", "case1", "--out", tmp_path, "--beyond", "0.99", "--beyond-only", "fine,bogus")
    assert r.returncode == 2 and not (tmp_path / "run0").exists()
    assert r.stderr.strip().splitlines()[-1] == ("case_study.py: error: --beyond-only: unknown label(s) bogus "
                                                 "(labels: very_coarse, coarse, fine, very_fine)")
    r = run("case_study.py", "case1", "--out", tmp_path, "--jobs", "0")
    assert r.returncode == 2 and not (tmp_path / "run0").exists()
    assert r.stderr.strip().splitlines()[-1] == "case_study.py: error: --jobs must be at least 1, got 0"


def cube_tetra10():
    """The unit cube as 6 tetrahedra around its diagonal (0,0,0)-(1,1,1), with edge nodes in
    meshio's tetra10 order: (points, conn)."""
    corners = np.array([(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)], dtype=float)
    paths = [(1, 3), (3, 2), (2, 6), (6, 4), (4, 5), (5, 1)]  # cube corners around the diagonal 0-7
    points, conn, mids = list(corners), [], {}

    def mid(a, b):
        key = tuple(sorted((a, b)))
        if key not in mids:
            mids[key] = len(points)
            points.append(0.5 * (points[a] + points[b]))
        return mids[key]

    for a, b in paths:
        v = [0, a, b, 7]
        if np.dot(np.cross(corners[a] - corners[0], corners[b] - corners[0]), corners[7] - corners[0]) < 0:
            v = [0, b, a, 7]
        conn.append(v + [mid(v[0], v[1]), mid(v[1], v[2]), mid(v[0], v[2]), mid(v[0], v[3]), mid(v[1], v[3]),
                         mid(v[2], v[3])])
    return np.array(points), np.array(conn)


def test_plot_fields_3d_draws_the_boundary(tmp_path):
    """3D runs (tetra10 cells) are drawn through their boundary faces: the unit cube's 6 tetrahedra
    have 12 boundary triangles (48 quarters) of total area 6, and the PNG shows the field."""
    import plot_fields

    points, conn = cube_tetra10()
    tris, parent = plot_fields.boundary_triangles([("tetra10", conn)])
    assert len(tris) == 48 and set(parent) == set(range(6))
    area = sum(0.5 * np.linalg.norm(np.cross(points[b] - points[a], points[c] - points[a])) for a, b, c in tris)
    assert abs(area - 6.0) < 1e-12
    tris1, _ = plot_fields.boundary_triangles([("tetra", conn[:, :4])])
    assert len(tris1) == 12
    u = 0.05 * points * points[:, [2]]
    vm = 100.0 * (1 + points[:, 0] + np.sin(3 * points[:, 1]))
    write_series(tmp_path, points, "Tetrahedron_10", conn,
                 [(1.0, points + u, {"displacement": u, "von_mises": vm}, {"particle_id": np.zeros(len(conn))})])
    r = run("plot_fields.py", tmp_path)
    assert r.returncode == 0, r.stderr
    assert_nontrivial_png(tmp_path / "von_mises.png")


def test_force_plot_shows_every_bodys_components(outdir):
    """components(): each body's recorded force components against the travel of the body that
    moves most (a fixed wall's lateral load is shown as recorded, where the force-along-travel view
    reduces a wall normal to the travel to zero)."""
    h = compax_io.read_history(outdir / "history.csv")
    mover, travel, forces = plot_history.components(h)
    assert mover == "top"
    s = 0.05 * np.arange(21)
    np.testing.assert_allclose(travel, s * np.hypot(1, 1e-4))
    np.testing.assert_allclose(forces["top"]["x"], 0.3 * s)
    np.testing.assert_allclose(forces["bottom"]["y"], 48 * s ** 2)
    assert sorted(forces["bottom"]) == ["x", "y"]


def test_die_run_gets_a_die_panel(outdir):
    """A history with the die columns gets a second panel: the die stresses (compression positive)
    and, on its twin axis, the relative density; without them one panel."""
    h = compax_io.read_history(outdir / "history.csv")
    s = 0.05 * np.arange(21)
    die = dict(h, sigma_x=-10 * s, sigma_y=-20 * s, sigma_z=-15 * s)
    fig = plot_history.draw(die, outdir / "die.png")
    assert len(fig.axes) == 3
    stress = fig.axes[1]
    np.testing.assert_allclose(stress.lines[1].get_ydata(), 20 * s)
    np.testing.assert_allclose(fig.axes[2].lines[0].get_ydata(), h["relative_density"])
    assert_nontrivial_png(outdir / "die.png")
    no_die = {k: v for k, v in h.items() if k != "relative_density"}
    assert len(plot_history.draw(no_die, outdir / "plain.png").axes) == 1
