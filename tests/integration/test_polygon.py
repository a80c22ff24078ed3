"""Rounded regular polygons in contact flat to flat (inputs/verification/flat_hexagons.yaml,
issue 25's irregular shapes): two elastic rounded hexagons stacked between frictionless platens.

Reference: the continuum stack is symmetric about its interface, which therefore stays flat and
carries no shear, so each hexagon is loaded exactly as one hexagon alone between platens that
press half as far. The discrete comparison differs by the penalty compliance: the stack has three
contacts for two hexagons where two single hexagons would have four, so the stack comes out
stiffer by about one contact's compliance over the total, which falls as 1/k (measured +0.29% at
-contact_penalty 1, +0.039% at 10). A search that lost the flat (points flipping between the
faces next to a corner, or finding a face of the wrong side) would not converge to the single
hexagon as k grows.
"""
import csv

import pytest

import compax_run
from test_bad_input import assert_refused, outdir  # noqa: F401 (fixture)

SCENE = compax_run.scene("verification/flat_hexagons.yaml")
APOTHEM = 0.22320508075688777  # (R - r) cos 30° + r
FLAT = 0.2                     # a side's straight part: 2 (R - r) sin 30°
H_SURFACE = 0.01
SINGLE = ["-particles_centers", "0,0",
          "-rigid_top_segment", f"0.4,{APOTHEM!r},-0.4,{APOTHEM!r}", "-rigid_top_uy", "0,-0.002",
          "-rigid_bottom_segment", f"-0.4,{-APOTHEM!r},0.4,{-APOTHEM!r}", "-rigid_bottom_uy", "0,0.002"]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {}
    for penalty in ("1", "10"):
        for name, extra in (("stack", []), ("single", SINGLE)):
            d = tmp_path_factory.mktemp(f"{name}_{penalty}")
            compax_run.run(SCENE, d, *extra, "-contact_penalty", penalty)
            out[name, penalty] = (d, compax_run.history(d))
    return out


def test_stack_of_flats_converges_to_one_hexagon(runs):
    """The stack's final platen force equals the single hexagon's at half the travel, up to the
    penalty compliance: within 0.1% at -contact_penalty 10, and at least 5 times closer than at 1
    (1/k would give 10; the halo law is stiffer than linear near its barrier)."""
    d = {p: runs["stack", p][1]["top_fy"][-1] / runs["single", p][1]["top_fy"][-1] - 1.0 for p in ("1", "10")}
    print(f"stack / single - 1: penalty 1 {d['1']:+.5f}, penalty 10 {d['10']:+.5f}")
    assert abs(d["10"]) < 1e-3
    assert abs(d["10"]) < abs(d["1"]) / 5


@pytest.mark.parametrize("name", ["stack", "single"])
def test_flat_contact_converges_without_chatter(runs, name):
    """Every step is implicit and converges in at most 4 Newton iterations (measured 4 at the
    first contact, then 1 to 3): no contact point flips between the flat and the corner arcs.
    The platens are in balance (tolerance of test_ellipse.py) and carry no lateral force, and the
    contact covers the flat, 0.2 mm, to within one surface element (the corner arcs add a few
    hundredths of h as the flat is pressed in; measured 0.2001)."""
    h = runs[name, "1"][1]
    assert set(h["stage"]) == {"implicit"}
    assert max(h["newton_its"]) <= 4
    for top, bottom in zip(h["top_fy"], h["bottom_fy"]):
        assert abs(top + bottom) <= 2e-6 + 1e-8 * abs(top)
    assert max(abs(f) for f in h["top_fx"] + h["bottom_fx"]) <= 2e-6
    assert abs(h["top_contact_width"][-1] - FLAT) < H_SURFACE


def test_packing_lists_the_polygons(runs):
    """packing.csv names the shape and its size parameters."""
    with open(runs["stack", "1"][0] / "packing.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [(r["shape"], r["sides"], float(r["corner_radius"]), float(r["radius"])) for r in rows] == \
        [("polygon", "6", 0.05, 0.25)] * 2


@pytest.mark.parametrize("args,message", [
    (["-particles_corner_radius", "0.25"], "particle 0: radius 0.25 must exceed -particles_corner_radius 0.25"),
    (["-particles_corner_radius", "0"],
     "-particles_corner_radius = 0 must be positive (sharp corners have no contact normal: give a small radius)"),
    (["-particles_sides", "2"], "-particles_sides = 2 must be at least 3"),
    (["-particles_shape", "disc"], "-particles_sides has no effect without -particles_shape polygon"),
    (["-particles_shape", "polygon,disc,disc"],
     "-particles_shape has 3 values for 2 particles (give one, or one per particle)"),
    (["-particles_shape", "hexagon"], "-particles_shape: unknown shape 'hexagon' (disc, ellipse, polygon or contour)"),
    (["-particles_centers", "0,-0.2,0,0.2"], "particles 0 and 1 overlap (polygons, centre distance 0.4)"),
])
def test_bad_polygon(outdir, args, message):  # noqa: F811
    assert_refused(outdir, ["-options_file_yaml", SCENE, *args], message)
