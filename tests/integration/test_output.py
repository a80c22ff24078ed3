"""Output round trip on a real run: the coarse Hertz disc with fields at every step, read back with
meshio and the csv/json readers, checked against each other, the README's column documentation and
the plotting scripts. Requirement: issue "Foundation", item on output.
"""
import csv
import json
import math
import re
import subprocess
import sys

import meshio
import numpy as np
import pytest

import compax_run
import hertz

ROOT = compax_run.SOURCE_DIR
HERTZ = compax_run.scene("verification/hertz_disc.yaml")

BODIES = ["top", "bottom"]
R, E, NU, TRAVEL = 0.25, 2.0e5, 0.3, 0.005  # hertz_disc.yaml: radius, steel_elastic, top platen travel
POINT_FIELDS = {"displacement": (3,), "von_mises": (), "stress": (9,), "contact_pressure": (),
                "equivalent_plastic_strain": ()}
CELL_FIELDS = {"particle_id": (), "material_id": (), "von_mises_cell": (), "stress_cell": (9,),
               "equivalent_plastic_strain_cell": ()}
SUMMARY_KEYS = ["scene", "status", "stop_reason", "wall_time", "steps", "newton_iterations",
                "linear_iterations", "cutbacks", "dofs", "nodes", "cells", "particles", "element_order",
                "final_time", "time_split", "options_hash", "warnings"]
TIME_SPLIT = ["meshing", "assembly", "contact", "contact_search", "linear_solve", "output"]


def expected_columns(bodies):
    cols = ["step", "time", "newton_its"]
    cols += [f"{b}_{s}" for b in bodies for s in ("ux", "uy", "fx", "fy", "contact_width")]
    cols += ["max_penetration_ratio", "load_dt", "linear_its", "wall_time", "E_strain", "E_contact",
             "W_ext", "D_plastic", "yielded_points", "E_kin", "D_contact", "D_damping", "energy_error",
             "force_imbalance", "quasi_static", "kinetic_ratio",
             "momentum_x", "momentum_y", "stage"]
    cols += [f"{b}_{s}" for b in bodies for s in ("penetration", "peak_pressure")]
    return cols


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("hertz") / "out"
    r = compax_run.run(HERTZ, out, "-mesh_h_surface", 0.02, "-mesh_h_interior", 0.05, "-mesh_order", 1,
                       "-output_fields_every", 1, timeout=300)
    assert r.stderr == ""
    return out


@pytest.fixture(scope="module")
def history(run):
    with open(run / "history.csv", newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    # `stage` is the one text column (implicit/explicit); every other column is a number.
    cols = {name: [r[i] for r in rows[1:]] for i, name in enumerate(header)}
    return header, {name: np.array(v, dtype=str if name == "stage" else float) for name, v in cols.items()}


@pytest.fixture(scope="module")
def series(run):
    with meshio.xdmf.TimeSeriesReader(run / "fields.xdmf") as reader:
        points, cells = reader.read_points_cells()
        steps = [reader.read_data(k) for k in range(reader.num_steps)]
    return points, cells, steps


def test_history_columns_are_the_documented_ones(history):
    """history.csv has exactly the documented columns, in order."""
    header, _ = history
    assert header == expected_columns(BODIES)


def test_readme_documents_every_column(history):
    """README.md's "## Output" section documents each history.csv column, in the file's order."""
    readme = (ROOT / "README.md").read_text()
    section = readme.split("\n## Output\n", 1)[1].split("\n## ", 1)[0]
    names = []
    for line in section.splitlines():
        if line.startswith("| `"):
            names += re.findall(r"`([\w<>]+)`", line.split("|")[1])
    # Consecutive per-body columns are documented as one group, repeated for each body.
    documented, group = [], []
    for n in names + [None]:
        if n is not None and n.startswith("<name>_"):
            group.append(n[len("<name>_"):])
            continue
        documented += [f"{b}_{s}" for b in BODIES for s in group]
        group = []
        if n is not None:
            documented.append(n)
    assert documented == history[0]


def test_series_has_every_step_and_field(history, series):
    """fields.xdmf holds one step per history row (fields written every step), each with every point
    and cell field at its shape and finite."""
    _, h = history
    points, cells, steps = series
    n = len(points)
    nc = sum(len(c.data) for c in cells)
    assert [c.type for c in cells] == ["triangle"]  # -mesh_order 1
    assert len(steps) == len(h["step"]) > 1
    for k, (t, point_data, cell_data) in enumerate(steps):
        assert set(point_data) == set(POINT_FIELDS), k
        assert set(cell_data) == set(CELL_FIELDS), k
        for name, shape in POINT_FIELDS.items():
            a = point_data[name]
            assert a.shape == (n, *shape), (k, name, a.shape)
            assert np.isfinite(a).all(), (k, name)
        for name, shape in CELL_FIELDS.items():
            a = np.concatenate(cell_data[name])
            assert a.shape == (nc, *shape), (k, name, a.shape)
            assert np.isfinite(a).all(), (k, name)
        assert (np.concatenate(cell_data["particle_id"]) == 0).all()
        np.testing.assert_array_equal(point_data["displacement"][:, 2], 0.0)  # 2D: third component 0


def test_times_match_history(history, series):
    """The time of each field step is the time of the matching history row."""
    _, h = history
    times = np.array([t for t, _, _ in series[2]])
    np.testing.assert_allclose(times, h["time"], rtol=1e-9, atol=0)
    assert times[-1] == pytest.approx(1.0)  # the end of the rigid-body history


def test_last_displacement_follows_the_platens(history, series):
    """At the last step the disc's top point moved down by the platen travel less its penetration
    into the top platen, and its bottom point down by its penetration into the fixed bottom platen."""
    _, h = history
    points, _, steps = series
    u = steps[-1][1]["displacement"]
    top, bottom = np.argmax(points[:, 1]), np.argmin(points[:, 1])
    assert points[top, 1] == pytest.approx(R) and points[bottom, 1] == pytest.approx(-R)
    assert h["top_uy"][-1] == pytest.approx(-TRAVEL)
    tol = 0.01 * TRAVEL  # the penetration is measured at contact Gauss points, not at the node
    assert u[top, 1] == pytest.approx(h["top_uy"][-1] + h["top_penetration"][-1], abs=tol)
    assert u[bottom, 1] == pytest.approx(-h["bottom_penetration"][-1], abs=tol)
    assert abs(u[top, 0]) < 1e-3 * TRAVEL and abs(u[bottom, 0]) < 1e-3 * TRAVEL  # symmetry
    assert 0 < h["top_penetration"][-1] < 0.1 * TRAVEL


def test_forces_follow_the_sign_convention(history):
    """<name>_fx,fy is the force the body exerts on the particles: the top platen pushes down, the
    bottom one up, they balance, and their size is Hertz's (N per mm of thickness)."""
    _, h = history
    top, bottom = h["top_fy"][-1], h["bottom_fy"][-1]
    assert top < 0 < bottom
    assert bottom == pytest.approx(-top, rel=1e-6)
    assert abs(h["top_fx"][-1]) < 1e-6 * abs(top)
    delta = TRAVEL  # diametral compression = platen travel (the bottom one is fixed)
    assert bottom == pytest.approx(hertz.force(delta, R, E, NU), rel=0.1)
    a = hertz.half_width(bottom, R, E, NU)
    assert h["top_contact_width"][-1] == pytest.approx(2 * a, rel=0.3)  # coarse mesh: h = 0.02 ~ a
    assert (h["max_penetration_ratio"] < 1).all()
    assert h["top_peak_pressure"][-1] > 0 and h["bottom_peak_pressure"][-1] > 0


def test_history_bookkeeping(history):
    """Steps count 1, 2, ...; times increase by load_dt; the platens' work is stored as strain and
    contact energy (nothing is dissipated: the elastic disc does not yield)."""
    _, h = history
    np.testing.assert_array_equal(h["step"], np.arange(1, len(h["step"]) + 1))
    np.testing.assert_allclose(np.diff(np.concatenate([[0.0], h["time"]])), h["load_dt"], rtol=1e-6)
    for name in ("E_strain", "E_contact", "W_ext", "D_plastic", "E_kin", "D_contact", "D_damping", "energy_error"):
        assert np.isfinite(h[name]).all()
    # A quasi-static elastic run: no kinetic energy, nothing dissipated, implicit throughout.
    assert (h["E_kin"] == 0).all() and (h["D_contact"] == 0).all() and (h["D_damping"] == 0).all()
    assert (h["stage"] == "implicit").all()
    # The balance W_ext = E_strain + E_contact holds to the trapezoidal rule's error in the work
    # (second order in the step, ~1e-3 of W over ~30 steps of a convex force curve).
    assert h["energy_error"][-1] < 0.01
    assert (h["yielded_points"] == 0).all() and (h["D_plastic"] == 0).all()
    assert h["W_ext"][-1] > 0
    assert h["W_ext"][-1] == pytest.approx(h["E_strain"][-1] + h["E_contact"][-1] + h["D_plastic"][-1],
                                           rel=0.01)
    assert (np.diff(h["wall_time"]) >= 0).all()


def test_summary(run, history, series):
    """summary.json has the documented keys and agrees with history.csv and the mesh."""
    _, h = history
    points, cells, _ = series
    s = json.loads((run / "summary.json").read_text())
    for key in SUMMARY_KEYS:
        assert key in s, key
    assert s["scene"] == "hertz_disc" and s["status"] == "completed"
    assert s["warnings"] == [] and len(s["options_hash"]) == 16
    assert s["steps"] == len(h["step"])
    assert s["newton_iterations"] == int(h["newton_its"].sum())
    assert s["linear_iterations"] == int(h["linear_its"].sum())
    assert s["nodes"] == len(points) and s["dofs"] == 2 * len(points)
    assert s["cells"] == sum(len(c.data) for c in cells)
    assert s["particles"] == 1 and s["element_order"] == 1
    assert s["final_time"] == pytest.approx(1.0)
    for key in TIME_SPLIT:
        assert s["time_split"][key] >= 0, key
    assert math.isfinite(s["wall_time"]) and s["wall_time"] > 0
    assert sum(s["time_split"].values()) == pytest.approx(s["wall_time"], rel=1e-6)


def test_packing_table(run):
    """packing.csv lists the scene's one particle: its centre, shape, radius, orientation and
    material as hertz_disc.yaml gives them (a list layout: no random-bed block in summary.json)."""
    with open(run / "packing.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 1
    p = rows[0]
    assert list(p) == ["id", "x", "y", "shape", "radius", "aspect", "orientation", "sides", "corner_radius",
                       "material"]
    assert (p["id"], p["shape"], p["orientation"], p["material"]) == ("0", "disc", "0", "steel_elastic")
    assert (float(p["x"]), float(p["y"]), float(p["radius"])) == (0.0, 0.0, 0.25)
    assert "packing" not in json.loads((run / "summary.json").read_text())


def test_no_temporary_files_remain(run):
    """After the run no *.tmp file is left: every output was renamed into place."""
    assert sorted(p.name for p in run.iterdir()) == ["fields.d", "fields.h5", "fields.xdmf", "history.csv",
                                                      "packing.csv", "summary.json"]
    assert not list(run.glob("**/*.tmp"))


def test_default_field_output_is_bounded(tmp_path):
    """Issue 27, item 7: by default a run writes at most 100 field frames plus the last, whatever its
    step count, one as the load time passes each hundredth of the load: the Hertz disc in 1002
    steps (of at most 1e-3 of the load) writes exactly 100 (its last state ends the 100th interval),
    at times within one step (1e-3) above k/100; -output_fields_frames 7 writes 7."""
    import meshio
    for frames in (None, 7):
        out = tmp_path / str(frames)
        opts = ["-mesh_h_surface", 0.02, "-mesh_h_interior", 0.05, "-mesh_order", 1, "-load_dt_max", "1e-3"]
        compax_run.run(HERTZ, out, *opts, *(["-output_fields_frames", frames] if frames else []), timeout=300)
        n = frames or 100
        with meshio.xdmf.TimeSeriesReader(out / "fields.xdmf") as r:
            r.read_points_cells()
            times = [r.read_data(k)[0] for k in range(r.num_steps)]
        assert len(times) == n, len(times)
        t_end = 1.0
        for k, t in enumerate(times, start=1):
            assert k * t_end / n - 1e-12 <= t <= k * t_end / n + 1e-3 + 1e-12, (k, t)
        assert len(compax_run.history(out)["step"]) >= 1000


@pytest.mark.parametrize("script,png", [("plot_history.py", "force_displacement.png"),
                                        ("plot_fields.py", "von_mises.png")])
def test_plot_scripts_on_real_output(run, script, png):
    """The plotting scripts draw their PNG from this real output."""
    r = subprocess.run([sys.executable, str(ROOT / "python" / script), str(run)], capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    path = run / png
    assert path.is_file() and path.stat().st_size > 10_000
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    path.unlink()  # the module's other tests expect the run's own files only


def test_force_balance_columns(run, history):
    """force_imbalance is |sum of the rigid-body forces| over the largest of them, recomputed here from
    the force columns; every row of this converged static run in which both platens carry force is
    quasi-static with the forces in balance, and summary.json counts the rows and the quasi-static ones."""
    _, h = history
    F = np.array([[h[f"{b}_fx"], h[f"{b}_fy"]] for b in BODIES])  # body, component, row
    largest = np.linalg.norm(F, axis=1).max(axis=0)
    mine = np.where(largest > 0, np.linalg.norm(F.sum(axis=0), axis=0) / np.where(largest > 0, largest, 1), 0.0)
    # The columns are written with 10 significant digits: a ratio of forces that cancel to a part in
    # 1e-9 or less is recomputed to that accuracy, absolutely.
    assert np.abs(mine - h["force_imbalance"]).max() < 1e-8
    # Two platens on one disc at Newton's tolerance (|R| < 1e-6 of the force scale): balanced far
    # below the 1% of the quasi-static criterion (measured: below 1e-6). In the first rows the top
    # platen's halo touches the disc before the bottom one's: its force is held by the regularisation
    # springs alone, imbalance 1, and such a row is not quasi-static.
    norms = np.linalg.norm(F, axis=1)
    both, one = (norms > 0).all(axis=0), (norms > 0).sum(axis=0) == 1
    assert both.sum() >= 10
    assert h["force_imbalance"][both].max() < 1e-6 and (h["quasi_static"][both] == 1).all()
    assert (h["force_imbalance"][one] == 1).all() and (h["quasi_static"][one] == 0).all()
    assert (h["kinetic_ratio"] == 0).all()
    s = json.loads((run / "summary.json").read_text())
    assert s["rows"] == len(h["step"]) and s["quasi_static_rows"] == int(h["quasi_static"].sum())
    assert s["stage_changes"] == {} and s["dynamic_steps"] == 0 and s["max_kinetic_ratio"] == 0
