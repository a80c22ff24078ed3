"""Contour particles and concave contact (inputs/verification/v_notch_contact.yaml, issue 25's
irregular shapes): an elastic disc pressed into the 90-degree V notch of a block outlined by a
spline through a file's points, the block 1000 times stiffer than the disc.

Reference: the same disc pressed into a V of two rigid frictionless segments along the notch's
flanks. The disc touches each flank 0.1 mm from the vertex, where the spline is exactly straight
(every span there has its four control points on the flank, equally spaced), so the two problems
differ only by the block's compliance, which falls as 1/E_block (measured: the contour's force
2.5% below the rigid V's at E_block = 100 E, 0.23% at 1000 E). A search that took a point of the
disc to the wrong flank, or lost it between the two faces of one concave particle, would not
converge to the rigid V as the block stiffens.
"""
import pathlib

import meshio
import numpy as np
import pytest

import catmull_rom
import compax_run
from test_bad_input import assert_refused, outdir  # noqa: F401 (fixture)

SCENE = compax_run.scene("verification/v_notch_contact.yaml")
CONTOUR = pathlib.Path(compax_run.scene("verification/v_notch_block.csv"))
RIGID_V = """particles_layout: list
particles_centers: 0,0.44142135623730950
particles_radii: 0.1
particles_material: steel_elastic
mesh_h_surface: 0.004
mesh_h_interior: 0.04
mesh_order: 2
kinematics: small
rigid_bodies: top,left,right
rigid_top_segment: 0.3,0.54142135623730950,-0.3,0.54142135623730950
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.002
rigid_left_segment: -0.2,0.5,0,0.3
rigid_left_normal: 0.70710678118654752,0.70710678118654752
rigid_right_segment: 0,0.3,0.2,0.5
rigid_right_normal: -0.70710678118654752,0.70710678118654752
"""


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {}
    rigid = tmp_path_factory.mktemp("rigid_v")
    (rigid / "rigid_v.yaml").write_text(RIGID_V)
    compax_run.run(str(rigid / "rigid_v.yaml"), rigid / "out")
    out["rigid"] = (rigid / "out", compax_run.history(rigid / "out"))
    for name, E in (("block_1000", "2e8"), ("block_100", "2e7")):
        d = tmp_path_factory.mktemp(name)
        compax_run.run(SCENE, d, "-particles_contour_file", CONTOUR, "-mat_stiff_elastic_E", E)
        out[name] = (d, compax_run.history(d))
    return out


def relative_force_error(runs, name):
    """Worst |F/F_rigid - 1| of the top platen over the second half of the load, the rigid V
    interpolated at the run's times. The first half is left out: there the contact is at most two
    surface elements wide on each flank (0.009 mm at t = 0.5, h = 0.004 mm), and how the first
    Gauss points engage dominates (the two-pass particle contact against the rigid one-pass)."""
    h, r = runs[name][1], runs["rigid"][1]
    t = np.array(h["time"])
    f = -np.array(h["top_fy"])
    fr = np.interp(t, r["time"], -np.array(r["top_fy"]))
    return np.abs(f / fr - 1.0)[t >= 0.5].max()


def test_disc_in_notch_converges_to_rigid_v(runs):
    """Within 0.5% of the rigid V with the block at 1000 E (measured 0.23%), and at least 5 times
    closer than at 100 E (1/E would give 10; measured 11)."""
    e1000, e100 = relative_force_error(runs, "block_1000"), relative_force_error(runs, "block_100")
    print(f"contour V against rigid V: block 100 E {e100:.5f}, block 1000 E {e1000:.5f}")
    assert e1000 < 5e-3
    assert e1000 < e100 / 5


def test_concave_contact_converges_without_chatter(runs):
    """Every step is implicit and converges in at most 4 Newton iterations (measured at most 3),
    the block's support balances the platen (tolerance of test_ellipse.py, with the stiff block's
    larger residual tolerance: 1e-11 E L with E = 2e8), and the frictionless V carries no lateral
    force."""
    h = runs["block_1000"][1]
    assert set(h["stage"]) == {"implicit"}
    assert max(h["newton_its"]) <= 4
    for top, bottom in zip(h["top_fy"], h["bottom_fy"]):
        assert abs(top + bottom) <= 2e-3 + 1e-6 * abs(top)
    assert max(abs(f) for f in h["top_fx"] + h["bottom_fx"]) <= 2e-3


def test_contour_keeps_the_files_size_and_place(runs):
    """Centred on its area centroid and scaled to its circumradius, both computed by
    catmull_rom.py independently of compax, the meshed block has its straight flank where the
    file puts it: every reference node on the flank's straight part lies on y = 0.3 - x to 1e-9 mm
    (a centroid or scale off by 1e-6 relative would move it by 1e-7). The scene's centre and
    radius are catmull_rom.py's."""
    pts = catmull_rom.read(CONTOUR)
    area, centre = catmull_rom.area_centroid(pts)
    assert centre[1] == pytest.approx(0.23408462199122942, abs=1e-12)
    assert catmull_rom.circumradius(pts, centre) == pytest.approx(0.56647922338843992, abs=1e-12)
    with meshio.xdmf.TimeSeriesReader(runs["block_1000"][0] / "fields.xdmf") as r:
        points, _ = r.read_points_cells()
    x, y = points[:, 0], points[:, 1]
    on = (x > -0.18) & (x < -0.02) & (np.abs(y - (0.3 - x)) < 1e-5)
    assert on.sum() >= 40
    assert np.abs(y[on] - (0.3 - x[on])).max() < 1e-9


@pytest.mark.parametrize("args,message", [
    (["-particles_contour_file", "missing.csv"], "-particles_contour_file missing.csv: cannot be opened"),
    (["-particles_shape", "disc,disc"], "-particles_contour_file has no effect without -particles_shape contour"),
    (["-particles_centers", "0,0.23408462199122942,0,0.3"],  # the disc sunk into the notch's vertex
     "particles 0 and 1 overlap (contours, centre distance 0.0659154)"),
    (["-particles_layout", "random", "-particles_region", "0,0,5,5", "-particles_count", "3",
      "-particles_radius", "0.5", "-particles_shape", "contour",
      "-particles_centers", "", "-particles_radii", "", "-particles_material", "steel_elastic"],
     "-particles_layout random places discs, ellipses and polygons: contours need -particles_layout list, rect, hex "
     "or file"),
])
def test_bad_contour(outdir, args, message):  # noqa: F811
    assert_refused(outdir, ["-options_file_yaml", SCENE, "-particles_contour_file", str(CONTOUR), *args], message)


def test_self_crossing_contour_is_refused(outdir, tmp_path):  # noqa: F811
    """A contour whose spline crosses itself (a figure of eight) is refused, naming the file."""
    bad = tmp_path / "eight.csv"
    bad.write_text("0,0\n1,1\n1,0\n0,1\n")
    assert_refused(outdir, ["-options_file_yaml", SCENE, "-particles_contour_file", str(bad)],
                   f"-particles_contour_file {bad}: the spline through the points crosses itself (near points 1 and 3)")
