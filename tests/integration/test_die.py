"""Die compaction quantities (-die_walls, -stop_relative_density): relative density, die stresses
sigma_x, sigma_y, sigma_z and the invariants p, q, q_paper in history.csv, the stop criterion, and
the refusal of bad die input. Requirement: issue "Particle-particle contact", item 4.

The stresses are checked on a single disc (closed-form relations between wall forces, die width and
sigma_zz); the packing runs stop before the punch reaches the particles, so they check the initial
density only. Pressed packings are checked by test_case2.py.
"""
import math
import re

import meshio
import numpy as np
import pytest

import compax_run
from test_bad_input import COARSE, assert_refused, hertz, outdir  # noqa: F401 (outdir: a fixture)

ROOT = compax_run.SOURCE_DIR
DIE_COLUMNS = ["relative_density", "sigma_x", "sigma_y", "sigma_z", "p", "q", "q_paper"]
R, E, NU = 0.25, 2.0e5, 0.3  # particle radius (mm); steel_elastic's E (MPa) and Poisson's ratio

# 4 x 4 discs of radius R touching each other and the walls of the die [0,2] x [0,2]. The walls'
# segments reach past the die; the punch starts at y = PUNCH_Y and does not move unless told.
PACKING = """particles_layout: rect
particles_nx: 4
particles_ny: 4
particles_radius: 0.25
particles_material: steel_elastic
rigid_bodies: left,right,bottom,punch
rigid_left_segment: 0,0,0,4
rigid_left_normal: 1,0
rigid_right_segment: 2,4,2,0
rigid_right_normal: -1,0
rigid_bottom_segment: 0,0,2,0
rigid_bottom_normal: 0,1
rigid_punch_segment: 2,{y},0,{y}
rigid_punch_normal: 0,-1
rigid_punch_times: 0,1
rigid_punch_uy: 0,{uy}
die_walls: left,right,bottom,punch
"""

# One elastic disc at the origin between a fixed bottom wall (y = -R) and a punch (y = R) moving
# down by 1% of the diameter; the side walls x = -1 and x = 1 are far from it. Small strain, the
# coarse P1 mesh of the output test: sigma_zz = nu (sigma_xx + sigma_yy) at every Gauss point.
DISC = """particles_layout: list
particles_centers: 0,0
particles_radii: 0.25
particles_material: steel_elastic
kinematics: small
mesh_order: 1
mesh_h_surface: 0.02
mesh_h_interior: 0.05
rigid_bodies: left,right,bottom,punch
rigid_left_segment: -1,-1,-1,1
rigid_left_normal: 1,0
rigid_right_segment: 1,1,1,-1
rigid_right_normal: -1,0
rigid_bottom_segment: -1,-0.25,1,-0.25
rigid_bottom_normal: 0,1
rigid_punch_segment: 1,0.25,-1,0.25
rigid_punch_normal: 0,-1
rigid_punch_times: 0,1
rigid_punch_uy: 0,-0.005
die_walls: left,right,bottom,punch
"""
DISC_WIDTH = 2.0  # the die's width: between the side walls


def write_scene(tmp_path, name, text):
    path = tmp_path / f"{name}.yaml"
    path.write_text(text)
    return str(path)


def packing(tmp_path, y=2.0, uy=0.0):
    return write_scene(tmp_path, "packing", PACKING.format(y=y, uy=uy))


def one_step(tmp_path, *options):
    """The packing with a fixed punch at y = 2, solved in one load step: the initial density."""
    out = tmp_path / "out"
    compax_run.run(packing(tmp_path), out, "-load_dt", 1, "-load_dt_max", 1, *options, timeout=300)
    h = compax_run.history(out)
    assert h["step"] == [1.0] and h["newton_its"] == [0.0]  # nothing touches: the discs do not move
    return out, h


def test_p2_initial_density_is_pi_over_4(tmp_path):
    """The square packing's relative density at the first step, with P2 elements (the default) on
    the default mesh (h = R/25), is pi/4 to within 0.5% (the paper's ELFEN model got 0.74 against
    0.785, a 6% deficit due to its discretization)."""
    _, h = one_step(tmp_path)
    rho = h["relative_density"][0]
    print(f"P2, h = R/25: relative density {rho:.10f}, error {rho / (math.pi / 4) - 1:.2e}")
    assert rho == pytest.approx(math.pi / 4, rel=5e-3)
    # Tighter, to catch regressions: the curved P2 edges follow the circle to O((h/R)^4) in area,
    # (1/25)^4 = 2.6e-6 (measured: -5.5e-9).
    assert rho == pytest.approx(math.pi / 4, rel=3e-6)


def polygon_area(points):
    """Area of the polygon through the points, ordered by angle about their centroid."""
    c = points.mean(axis=0)
    p = points[np.argsort(np.arctan2(points[:, 1] - c[1], points[:, 0] - c[0]))]
    x, y = p[:, 0], p[:, 1]
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def test_p1_coarse_density_has_the_polygon_deficit(tmp_path):
    """With P1 elements on a coarse mesh (h = R/5) the relative density is below pi/4 by exactly the
    area the discs' polygons miss: a 3-node triangle has straight edges, so the mesh of a disc is
    the polygon inscribed through its boundary nodes (deficit about theta^2/6 for N nodes,
    theta = 2 pi/N)."""
    out, h = one_step(tmp_path, "-mesh_order", 1, "-mesh_h_surface", 0.05, "-mesh_h_interior", 0.1)
    rho = h["relative_density"][0]
    with meshio.xdmf.TimeSeriesReader(out / "fields.xdmf") as reader:
        points, cells = reader.read_points_cells()
        _, _, cell_data = reader.read_data(0)
    tri, pid = cells[0].data, cell_data["particle_id"][0]
    area = 0.0
    nodes = 0
    for j in range(4):
        for i in range(4):  # particle 4 j + i: the rect layout fills rows
            c = np.array([R + 2 * R * i, R + 2 * R * j])
            own = points[np.unique(tri[pid == 4 * j + i])]
            on_circle = own[np.abs(np.linalg.norm(own - c, axis=1) - R) < 1e-9]
            nodes += len(on_circle)
            area += polygon_area(on_circle)
    theta = 2 * math.pi / (nodes / 16)
    deficit = 1 - rho / (math.pi / 4)
    print(f"P1, h = R/5: {nodes // 16} boundary nodes per disc, relative density {rho:.10f}, "
          f"deficit {deficit:.4%} (theta^2/6 = {theta ** 2 / 6:.4%})")
    assert rho < math.pi / 4
    # The particles do not move (no Newton iteration): exact up to the csv's 10 digits.
    assert rho == pytest.approx(area / 4.0, rel=1e-9)
    assert deficit == pytest.approx(theta ** 2 / 6, rel=0.05)  # the regular-polygon estimate


@pytest.fixture(scope="module")
def disc(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("die_disc")
    out = tmp / "out"
    r = compax_run.run(write_scene(tmp, "disc", DISC), out, timeout=300)
    assert r.stderr == ""
    return out, compax_run.history(out)


def test_disc_sigma_y_is_the_punch_force_over_the_die_width(disc):
    """sigma_y is the walls' y-force over the die's width with compression negative: the mean of
    punch_fy/W and -bottom_fy/W, equal to punch_fy/W to the force balance (regularization
    springs: relative 1e-8, convergence tolerance 1e-9 of the initial residual)."""
    _, h = disc
    fy, fb, sy = (np.array(h[k]) for k in ("punch_fy", "bottom_fy", "sigma_y"))
    np.testing.assert_allclose(sy, 0.5 * (fy - fb) / DISC_WIDTH, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(sy, fy / DISC_WIDTH, rtol=1e-6, atol=1e-9 * abs(fy).max())
    assert sy[-1] < 0 and fy[-1] < 0  # the punch presses: compression


def test_disc_sigma_x_is_zero_when_the_side_walls_do_not_touch(disc):
    """sigma_x is exactly 0 while the side walls (1 mm from a disc of radius 0.25 mm) carry no force."""
    _, h = disc
    assert all(v == 0.0 for v in h["left_fx"] + h["right_fx"] + h["left_contact_width"])
    assert all(v == 0.0 for v in h["sigma_x"])


def test_disc_sigma_z_is_the_volume_average_of_sigma_zz(disc):
    """sigma_z equals the current-volume average of sigma_zz recomputed from fields.h5 (P1: one Gauss
    point per cell, so the cell stress is the point stress and J = 1 + tr(eps) is constant per cell;
    agreement to the csv's 10 digits), which for a small-strain elastic disc in plane strain is
    nu (sigma_xx + sigma_yy) averaged; and it matches the average-stress theorem for a disc squeezed
    by a force P across its diameter, mean sigma_yy = -2 R P / A (1%: the contact patch's width and
    the J weighting, both of order 1e-3)."""
    out, h = disc
    with meshio.xdmf.TimeSeriesReader(out / "fields.xdmf") as reader:
        X, cells = reader.read_points_cells()
        t, point_data, cell_data = reader.read_data(reader.num_steps - 1)
    assert t == pytest.approx(h["time"][-1])
    tri = cells[0].data
    u = point_data["displacement"][:, :2]
    s = cell_data["stress_cell"][0].reshape(-1, 3, 3)
    # Reference area and displacement gradient of each linear triangle.
    e1, e2 = X[tri[:, 1]] - X[tri[:, 0]], X[tri[:, 2]] - X[tri[:, 0]]
    A0 = 0.5 * (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    D = np.stack([e1, e2], axis=2)  # columns: edge vectors
    dU = np.stack([u[tri[:, 1]] - u[tri[:, 0]], u[tri[:, 2]] - u[tri[:, 0]]], axis=2)
    H = dU @ np.linalg.inv(D)
    J = 1 + H[:, 0, 0] + H[:, 1, 1]
    w = A0 * J
    szz = np.sum(w * s[:, 2, 2]) / w.sum()
    in_plane = NU * np.sum(w * (s[:, 0, 0] + s[:, 1, 1])) / w.sum()
    assert h["sigma_z"][-1] == pytest.approx(szz, rel=1e-9)
    assert h["sigma_z"][-1] == pytest.approx(in_plane, rel=1e-9)
    P = -h["punch_fy"][-1]
    syy = -2 * R * P / (math.pi * R ** 2)
    assert h["sigma_z"][-1] == pytest.approx(NU * syy, rel=0.01)
    assert h["sigma_z"][-1] < 0


def test_disc_relative_density(disc):
    """The disc's relative density is its current area over the die's current area W (2R + uy), the
    area being the mesh's A0 (1 + mean tr eps) at small strain, and in plane strain
    tr eps = (1+nu)(1-2nu)/(E nu) sigma_zz: the relative area change follows sigma_z to 1% (the
    J weighting of sigma_z is a relative O(1e-3) difference)."""
    _, h = disc
    rho, sz = np.array(h["relative_density"]), np.array(h["sigma_z"])
    area = rho * DISC_WIDTH * (2 * R + np.array(h["punch_uy"]))
    c = (1 + NU) * (1 - 2 * NU) / (E * NU)
    A0 = area[0] / (1 + c * sz[0])
    assert A0 == pytest.approx(math.pi * R ** 2, rel=2e-3)  # the P1 polygon deficit, theta^2/6 ~ 1e-3
    # atol: the csv's 10 digits of rho and uy (relative 1e-10 each, measured up to 5e-10).
    np.testing.assert_allclose(area / A0 - 1, c * sz, rtol=0.01, atol=2e-9)
    assert area[-1] < A0 and rho[-1] > rho[0]  # the disc is compressed, the die more so


def test_p_q_q_paper_follow_from_the_stresses(disc):
    """On every row p = -(sx+sy+sz)/3, q = sqrt(((sx-sy)^2 + (sy-sz)^2 + (sz-sx)^2)/2) and
    q_paper = sqrt((sx-m)^2 + (sy-m)^2 + (sz-m)^2)/2 (m the mean), to 1e-9 of the largest stress
    component (the csv's 10 significant digits); q_paper is q/sqrt(6) identically."""
    _, h = disc
    sx, sy, sz = (np.array(h[k]) for k in ("sigma_x", "sigma_y", "sigma_z"))
    m = (sx + sy + sz) / 3
    scale = np.maximum(np.abs(np.stack([sx, sy, sz])).max(axis=0), 1e-300)
    q = np.sqrt(0.5 * ((sx - sy) ** 2 + (sy - sz) ** 2 + (sz - sx) ** 2))
    q_paper = 0.5 * np.sqrt((sx - m) ** 2 + (sy - m) ** 2 + (sz - m) ** 2)
    for name, expected in [("p", -m), ("q", q), ("q_paper", q_paper), ("q_paper", q / math.sqrt(6))]:
        assert np.all(np.abs(np.array(h[name]) - expected) <= 1e-9 * scale), name
    assert h["p"][-1] > 0  # compression positive


def test_stop_relative_density(tmp_path):
    """-stop_relative_density ends the run normally (exit 0, status completed, the reason naming the
    target) after the first step whose relative density reaches the target: the punch descends from
    y = 3 towards the packing's top at y = 2 and 0.7 is reached at y = 2.244, before it touches."""
    out = tmp_path / "out"
    target = 0.7
    r = compax_run.run(packing(tmp_path, y=3.0, uy=-1.0), out, "-mesh_order", 1, "-mesh_h_surface", 0.05,
                       "-mesh_h_interior", 0.1, "-stop_relative_density", target, timeout=300)
    assert r.returncode == 0 and r.stderr == ""
    h = compax_run.history(out)
    s = compax_run.summary(out)
    rho = h["relative_density"]
    assert rho[-1] >= target and all(v < target for v in rho[:-1])
    assert len(rho) > 3  # several steps below the target first
    assert s["status"] == "completed" and s["steps"] == len(rho)
    m = re.fullmatch(r"completed: relative density (\S+) reached -stop_relative_density 0\.7",
                     s["stop_reason"])
    assert m, s["stop_reason"]
    assert float(m[1]) == pytest.approx(rho[-1], rel=1e-6)  # printed with 6 digits
    assert s["final_time"] == pytest.approx(h["time"][-1]) and s["final_time"] < 1.0
    # Nothing touches: the density is the fixed particle area over the shrinking die, 2 x (3 - t).
    die = 2 * (3.0 - np.array(h["time"]))
    np.testing.assert_allclose(np.array(rho) * die, rho[0] * die[0], rtol=1e-9)
    assert all(v == 0 for v in h["newton_its"])
    assert (out / "fields.xdmf").is_file()  # the fields of the stopping step are written


def test_no_die_no_columns(tmp_path):
    """A scene without -die_walls (two platens: no die) writes none of the die columns."""
    out = tmp_path / "out"
    compax_run.run(compax_run.scene("verification/hertz_disc.yaml"), out, *COARSE, timeout=300)
    header = (out / "history.csv").read_text().splitlines()[0].split(",")
    assert not set(DIE_COLUMNS) & set(header)


def test_die_columns_follow_the_existing_ones(disc):
    """With a die the seven die columns come last, in the documented order."""
    out, _ = disc
    header = (out / "history.csv").read_text().splitlines()[0].split(",")
    assert header[-7:] == DIE_COLUMNS
    assert header[-8] == "punch_peak_pressure"


def test_readme_documents_the_die_columns():
    """README.md's Output section lists the die columns in the order history.csv has them."""
    readme = (ROOT / "README.md").read_text()
    section = readme.split("\n## Output\n", 1)[1].split("\n## ", 1)[0]
    listed = re.findall(r"^- `(\w+)`", section, re.M)
    assert [c for c in listed if c in DIE_COLUMNS] == DIE_COLUMNS


# Extra rigid bodies for the Hertz scene (top platen at y = 0.25, bottom at y = -0.25): side walls
# far from the disc, and the same walls with their normals pointing away from it.
SIDES = ["-rigid_bodies", "top,bottom,left,right", "-rigid_left_segment", "-2,-1,-2,1", "-rigid_left_normal",
         "1,0", "-rigid_right_segment", "2,1,2,-1", "-rigid_right_normal", "-1,0"]


@pytest.mark.parametrize("extra,message", [
    (["-stop_relative_density", "0.9"],
     "-stop_relative_density needs -die_walls (the rigid bodies that bound the die)"),
    (["-die_walls", "top,side"], "-die_walls: 'side' is not a rigid body (-rigid_bodies: top,bottom)"),
    (["-die_walls", "top,bottom,top"], "-die_walls names 'top' twice"),
    (["-die_walls", "top,bottom", "-stop_relative_density", "1.5"],
     "-stop_relative_density = 1.5 must be in [0, 1] (0: off)"),
    (["-die_walls", "top,bottom"],
     "-die_walls top,bottom: the walls do not bound a finite region (their particle sides must enclose "
     "the die, e.g. left,right,bottom,punch)"),
    (SIDES + ["-die_walls", "top,bottom,left"],
     "-die_walls top,bottom,left: the walls do not bound a finite region (their particle sides must "
     "enclose the die, e.g. left,right,bottom,punch)"),
    (SIDES + ["-rigid_left_normal", "-1,0", "-rigid_right_normal", "1,0", "-die_walls", "top,bottom,left,right"],
     "-die_walls top,bottom,left,right: the particle sides of the walls do not overlap: there is no die "
     "region (check the -rigid_<name>_normal directions)"),
    (SIDES + ["-rigid_bodies", "top,bottom,left,right,far", "-rigid_far_segment", "-3,-1,-3,1",
              "-rigid_far_normal", "1,0", "-die_walls", "top,bottom,left,right,far"],
     "-die_walls top,bottom,left,right,far: wall 'far' does not bound the die region (the other walls' "
     "region lies entirely on its particle side)"),
])
def test_bad_die_input(outdir, extra, message):  # noqa: F811 (fixture)
    """Die input that cannot define a die is refused before any step with one clear line: a stop
    target without a die, an unknown or repeated wall, a target outside [0, 1], walls that leave the
    region open, whose particle sides do not overlap, or one that does not touch the others' region."""
    assert_refused(outdir, hertz(*extra), message)


def test_lattice_die_of_16_discs_reaches_085_in_balance(tmp_path):
    """The 4 x 4 lattice die of the scaling study (inputs/lattice_die.yaml) reaches relative density
    0.85 with Newton alone, and from the first row in which the bed bears on the die's bottom on,
    the rigid bodies' forces balance within 1% of the largest (issue 24's quasi-static criterion)."""
    compax_run.run(compax_run.scene("lattice_die.yaml"), tmp_path)
    h, s = compax_run.history(tmp_path), compax_run.summary(tmp_path)
    assert s["status"] == "completed" and "relative density" in s["stop_reason"], s["stop_reason"]
    assert h["relative_density"][-1] >= 0.85 and s["explicit_steps"] == 0
    F = np.array([[h[f"{b}_fx"], h[f"{b}_fy"]] for b in ("left", "right", "bottom", "punch")])
    largest = np.linalg.norm(F, axis=1).max(axis=0)
    first = int(np.argmax(np.abs(h["bottom_fy"]) > 0))
    assert first > 0 and (largest[first:] > 0).all()
    imbalance = np.linalg.norm(F.sum(axis=0), axis=0)[first:] / largest[first:]
    # Before that row the punch's force on the top row is carried by the regularising springs
    # (imbalance 1): no static state of the bed. After it, Newton's tolerance leaves 1.5e-6 (measured).
    print(f"{s['steps']} steps, {s['wall_time']:.1f} s; largest imbalance from row {first}: {imbalance.max():.2e}")
    assert imbalance.max() < 0.01
