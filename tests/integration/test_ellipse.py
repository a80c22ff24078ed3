"""An elastic ellipse between rigid platens (inputs/verification/hertz_ellipse.yaml, issue 25's
irregular shapes): the first shape that is not a disc.

Reference: near each contact the ellipse is a cylinder of its local radius of curvature, so the
contact half-width and peak pressure follow Hertz's line contact (Johnson, Contact Mechanics,
section 4.2; tests/integration/hertz.py) with that radius: a²/b = 0.5625 mm at the ends of the
minor axis (major axis along x), b²/a = 0.1667 mm at the ends of the major axis (the same ellipse
turned by 90 degrees, -particles_orientation 90). Tolerance 3%, as for the disc
(test_hertz.py) at a/h >= 8: the curvature varies along the contact by (a_c/ρ)² relative, below
0.3% here, so the disc's discretization error dominates. With the radius of the other axis
instead the half-width is off by 48% and 22%.
"""
import meshio
import numpy as np
import pytest

import compax_run
import hertz
from test_bad_input import assert_refused, outdir  # noqa: F401 (fixture)

E, NU = 2.0e5, 0.3
A, B = 0.375, 0.25
SCENE = compax_run.scene("verification/hertz_ellipse.yaml")
CASES = {
    "major_along_x": (A * A / B, []),
    "major_along_y": (B * B / A, ["-particles_orientation", "90", "-mesh_h_surface", "0.0016",
                                  "-rigid_top_segment", "0.3,0.375,-0.3,0.375",
                                  "-rigid_bottom_segment", "-0.3,-0.375,0.3,-0.375"]),
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {}
    for name, (rho, extra) in CASES.items():
        d = tmp_path_factory.mktemp(name)
        compax_run.run(SCENE, d, *extra)
        out[name] = (rho, d, compax_run.history(d))
    return out


@pytest.mark.parametrize("name", list(CASES))
def test_contact_follows_hertz_at_the_local_curvature(runs, name):
    rho, _, h = runs[name]
    P = -h["top_fy"][-1]
    a = 0.5 * h["top_contact_width"][-1]
    hs = 0.0016 if name == "major_along_y" else 0.0023
    ea = a / hertz.half_width(P, rho, E, NU) - 1.0
    ep = h["top_peak_pressure"][-1] / hertz.peak_pressure(P, rho, E, NU) - 1.0
    print(f"{name}: a/h {a / hs:.1f}, half-width error {ea:+.4f}, peak pressure error {ep:+.4f}")
    assert a / hs >= 8.0
    assert abs(ea) < 0.03 and abs(ep) < 0.03


@pytest.mark.parametrize("name", list(CASES))
def test_equilibrium_every_step(runs, name):
    """The platen reactions balance at every step (tolerances of test_hertz.py: the residual
    tolerance 1e-11 E D plus the regularizing springs), with no lateral force."""
    _, _, h = runs[name]
    for top, bottom in zip(h["top_fy"], h["bottom_fy"]):
        assert abs(top + bottom) <= 2e-6 + 1e-8 * abs(top)
    for fx in h["top_fx"] + h["bottom_fx"]:
        assert abs(fx) <= 2e-6


def test_mirror_symmetric_when_aligned(runs):
    """Aligned with the axes, the ellipse's mesh is mirrored and so is its response: at every node
    the displacement equals the mirror image of its mirror node's, about x = 0, and about y = 0
    once the rigid shift is taken out (the top platen travels 0.005 mm, the bottom one stays: the
    ellipse's centre moves by half that, so u_y(x, y) + u_y(x, -y) = -0.005), within 1e-6 of the
    largest displacement. The tolerance of test_symmetry_equilibrium.py, and
    its reason: asymmetry is round-off amplified by the tangent's conditioning, up to 1e8 here
    (the ellipse's sideways slide and rotation between frictionless platens are held only by the
    regularizing springs, 1e-8 E); measured 2e-8. A bias (a term odd in x of the wrong sign, a
    search depending on node order) would be of the order of the solution."""
    _, d, _ = runs["major_along_x"]
    with meshio.xdmf.TimeSeriesReader(d / "fields.xdmf") as r:
        points, _ = r.read_points_cells()
        _, data, _ = r.read_data(r.num_steps - 1)
    u = data["displacement"][:, :2]
    index = {(x, y): i for i, (x, y) in enumerate(points[:, :2])}
    tol = 1e-6 * np.abs(u).max()
    mirrored = 0
    for i, (x, y) in enumerate(points[:, :2]):
        j = index.get((-x if x else 0.0, y))
        k = index.get((x, -y if y else 0.0))
        assert j is not None and k is not None, (x, y)
        assert abs(u[i, 0] + u[j, 0]) <= tol and abs(u[i, 1] - u[j, 1]) <= tol
        assert abs(u[i, 0] - u[k, 0]) <= tol and abs(u[i, 1] + u[k, 1] + 0.005) <= tol
        mirrored += 1
    assert mirrored == len(points)


def stacked(gap):
    """Two of the ellipses, major axes along x, one above the other, `gap` apart at the minor-axis
    ends: their circumscribing circles (radius 0.375) overlap whenever gap < 0.25."""
    return ["-particles_centers", f"0,0,0,{2 * B + gap!r}", "-rigid_top_segment", f"0.45,{3 * B + gap!r},-0.45,{3 * B + gap!r}"]


def test_ellipses_whose_circles_overlap_may_touch(tmp_path):
    """Two ellipses touching at their minor-axis ends are accepted (their circumscribing circles
    overlap by 0.25 mm) and the stack is in equilibrium."""
    compax_run.run(SCENE, tmp_path / "run", *stacked(0.0), "-mesh_h_surface", "0.01", "-mesh_h_interior", "0.05",
                   "-rigid_top_uy", "0,-0.001")
    h = compax_run.history(tmp_path / "run")
    assert abs(h["top_fy"][-1] + h["bottom_fy"][-1]) <= 2e-6 + 1e-8 * abs(h["top_fy"][-1])
    assert -h["top_fy"][-1] > 0


@pytest.mark.parametrize("args,message", [
    (stacked(-0.001), "particles 0 and 1 overlap (ellipses, centre distance 0.499)"),
    (["-particles_shape", "disc"], "-particles_aspect has no effect without -particles_shape ellipse"),
    (["-particles_aspect", "0.5"], "-particles_aspect = 0.5 must be at least 1 (semi-major over semi-minor axis)"),
    (["-particles_orientation", "0,90"],
     "-particles_orientation has 2 values for 1 particles (give one, or one per particle)"),
    (["-particles_orientation", "90"],
     "particle 0 (centre 0,0, radius 0.375) starts 0.125 mm inside rigid body 'top', more than the halo thickness "
     "0.00023 mm (-contact_halo x -mesh_h_surface): move the body or the particle"),
])
def test_bad_ellipse(outdir, args, message):  # noqa: F811
    assert_refused(outdir, ["-options_file_yaml", SCENE, *args], message)
