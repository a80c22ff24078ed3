"""Hertz point contact of an elastic sphere between rigid platens in 3D
(inputs/verification/hertz_sphere_3d.yaml: R = 0.25 mm, E = 2e5 MPa, nu = 0.3, 10-node tetrahedra,
compressed pole to pole by 1% of D).

Reference: Johnson, Contact Mechanics (1985), section 4.2, per contact F = (4/3) E* sqrt(R) d^1.5 and
a = sqrt(R d), E* = E/(1 - nu^2), d the approach of one contact. The FE approach is half the platen
travel minus the two contacts' penalty penetrations. A finite sphere's pole-to-pole compression is
not twice the half-space approach (its centre is not a distant point of a half-space), so the force
is compared with a converged reference of compax's own: the Richardson extrapolation of
rho = F / F_Hertz(d) at the end of the travel over three meshes of one family
(bench/hertz_sphere_richardson.py; bench/results/hertz_sphere_richardson.json, with its error).
The contact radius is compared with sqrt(R d) (a few % of force is a third as much of d and a
sixth of a).
Requirement: issue "Three dimensions", Hertz test; issue 29, item 3.

The full sphere at the scene's mesh takes 136 s, so its tests run under `ctest -L study`; the
default suite checks the same force and contact radius on the eighth model of the same mesh
(test_symmetry_planes.py: hertz_sphere_3d_eighth.yaml, 6 s), which equals the full model to 4e-9
of the force (asserted here, under study: test_eighth_model_equals_the_full_sphere).
"""
import json
import math

import numpy as np
import pytest

import compax_run
import richardson

R, E, NU = 0.25, 2.0e5, 0.3
E_STAR = E / (1 - NU * NU)
SCENE = compax_run.scene("verification/hertz_sphere_3d.yaml")
REFERENCE = json.loads((compax_run.SOURCE_DIR / "bench" / "results" / "hertz_sphere_richardson.json").read_text())
RHO_INF, RHO_ERR = REFERENCE["ratio_inf"], REFERENCE["error"]


def mesh_options(scale):
    """The Richardson family's mesh at a scale of the scene's sizes (bench/hertz_sphere_richardson.py)."""
    base = REFERENCE["family"]["base"]
    return [x for k, v in base.items() for x in (f"-mesh_{k}", f"{v * scale:.6g}")]


def force_ratio(h):
    """rho = F / F_Hertz(d) at the last step."""
    d = approach(h)[-1]
    return -h["top_fz"][-1] / (4.0 / 3.0 * E_STAR * math.sqrt(R) * d ** 1.5)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("hertz_sphere")
    proc = compax_run.run(SCENE, d)
    return d, compax_run.history(d), compax_run.summary(d), proc.stdout


def approach(h):
    """Approach d of one contact at every step (mm)."""
    travel = -np.asarray(h["top_uz"])
    return 0.5 * (travel - np.asarray(h["top_penetration"]) - np.asarray(h["bottom_penetration"]))


@pytest.mark.study
def test_force_against_the_richardson_reference(run):
    """At the end of the travel (1% of D) the force is within 2% of the converged reference:
    F / F_Hertz(d) within 2% of rho_inf (the Richardson extrapolation; its own error, the grid
    convergence index, is in the reference file and printed). Tolerance: the scene mesh's
    discretisation error, estimated by the same extrapolation (+0.98%), plus rho_inf's error
    (0.0069, 0.65%), with a margin. rho_inf = 1.0646: the uncorrected formula is 6.1% off it.
    The uncorrected half-space formula (rho = 1) and the former finite-size factor (1.03) are both
    outside it (asserted), so the test would fail a compax that reproduced either."""
    _, h, s, _ = run
    assert s["status"] == "completed"
    rho = force_ratio(h)
    tol = 0.02
    print(f"rho = F/F_Hertz(d) = {rho:.5f}; reference {RHO_INF:.5f} +- {RHO_ERR:.5f} (order "
          f"{REFERENCE['order']:.2f}); deviation {rho / RHO_INF - 1:+.3%}")
    assert abs(rho / RHO_INF - 1.0) < tol
    assert abs(1.0 / RHO_INF - 1.0) > tol + RHO_ERR / RHO_INF
    assert abs(1.03 / RHO_INF - 1.0) > tol + RHO_ERR / RHO_INF


@pytest.mark.study
def test_contact_radius_follows_hertz(run):
    """From 0.5% to 1% of D compression (a/h_pole from 2.2 to 3.1) the contact radius lies within
    3% of sqrt(R d) (the issue's tolerance)."""
    _, h, s, _ = run
    d = approach(h)
    a = np.sqrt(np.asarray(h["top_contact_area"]) / math.pi)
    later = d >= 0.5 * 0.0025
    assert later.sum() >= 5
    for di, ai in zip(d[later], a[later]):
        print(f"d {di:.3e}: a {ai:.4f} mm = {ai / math.sqrt(R * di):.4f} sqrt(R d)")
        assert abs(ai / math.sqrt(R * di) - 1.0) < 0.03


@pytest.fixture(scope="module")
def coarse_runs(tmp_path_factory):
    """Two coarse meshes of the Richardson family (scales 2.25 and 1.5 of the scene's sizes)."""
    out = {}
    for scale in (2.25, 1.5):
        d = tmp_path_factory.mktemp(f"hertz_sphere_{scale}")
        compax_run.run(SCENE, d, *mesh_options(scale), "-output_fields_every", "100000")
        out[scale] = compax_run.history(d)
    return out


def test_mesh_convergence_on_coarse_spheres(coarse_runs):
    """3D mesh convergence (issue 29, item 6): on two coarse meshes (scales 2.25 and 1.5 of the
    scene's sizes) the force error against the converged reference falls with the mesh size at
    an observed order between 1 and 3 (expected about 2, the extrapolation's own order over the
    finer meshes: 2.25), and the finer of the two reproduces the value of the reference's coarsest
    level (the same mesh) to 1e-6, so the committed reference is current. Measured: 4.96% -> 2.45%,
    order 1.74; the two runs take about 4 and 45 s."""
    e = [abs(force_ratio(coarse_runs[s]) / RHO_INF - 1.0) for s in (2.25, 1.5)]
    p = richardson.observed_order([2.25, 1.5], e)
    print(f"errors {e[0]:.4%} -> {e[1]:.4%}: observed order {p:.2f} (reference's {REFERENCE['order']:.2f})")
    assert e[0] > e[1]
    assert 1.0 <= p <= 3.0
    level = next(x for x in REFERENCE["levels"] if x["scale"] == 1.5)
    assert abs(force_ratio(coarse_runs[1.5]) - level["ratio"]) <= 1e-6


@pytest.mark.study
def test_global_equilibrium_at_every_step(run):
    """The two platens' forces balance at every step (quasi-static, no other load), and no lateral
    force arises. Bound as in the 2D test (test_symmetry_equilibrium.py): the sum of the N nodal
    residuals is at most sqrt(N) |R|, with |R| <= max(1e-11 E L, 1e-9 |R0|) at convergence, so
    |F_top + F_bottom| <= sqrt(N) 1e-11 E L + 1e-7 |F_top| (the relative part: sqrt(N) ~ 220 times
    1e-9 of a predictor residual below |F|)."""
    _, h, s, _ = run
    tol = math.sqrt(s["dofs"]) * 1e-11 * E * 2 * R + 1e-7 * np.abs(np.asarray(h["top_fz"]))
    worst = compax_run.platen_imbalance(h, "top", "bottom", tol, "xyz")
    print(f"largest imbalance {worst:.2e} of the bound")


@pytest.mark.study
def test_mirror_symmetric_setup_stays_symmetric(run):
    """Sphere mesh, platens and load are mirror-symmetric about x = 0 and y = 0: so is the
    displacement field of the last step (mirror node pairs found by coordinates; the mesh is an
    octant mirrored bitwise, so only the solver's round-off separates the pairs)."""
    meshio = pytest.importorskip("meshio")
    d, _, _, _ = run
    with meshio.xdmf.TimeSeriesReader(str(d / "fields.xdmf")) as r:
        points, cells = r.read_points_cells()
        _, pdata, _ = r.read_data(r.num_steps - 1)
    assert [c.type for c in cells] == ["tetra10"]
    u = pdata["displacement"]
    assert u.shape == (len(points), 3)
    key = {tuple(np.round(p, 12)): i for i, p in enumerate(points)}
    scale = np.abs(u).max()
    for axis in (0, 1):
        flip = np.ones(3)
        flip[axis] = -1.0
        worst = 0.0
        for i, p in enumerate(points):
            j = key[tuple(np.round(p * flip, 12))]
            worst = max(worst, np.abs(u[j] - flip * u[i]).max())
        print(f"mirror about axis {axis}: largest asymmetry {worst / scale:.2e} of max|u|")
        # Round-off of the solve (iterative, rtol 1e-10, or direct) relative to the field.
        assert worst <= 1e-7 * scale


@pytest.mark.study
def test_eighth_model_equals_the_full_sphere(run, tmp_path):
    """The eighth model (symmetry planes x, y, z = 0; its mesh the octant the full sphere is mirrored
    from) gives the full sphere's platen force and contact area to 1e-6 at the end of the travel
    (measured 4e-9): what lets the default suite check the sphere on the eighth model."""
    _, h, _, _ = run
    compax_run.run(compax_run.scene("verification/hertz_sphere_3d_eighth.yaml"), tmp_path,
                   "-output_fields_every", "100000")
    e = compax_run.history(tmp_path)
    for k in ("top_fz", "top_contact_area"):
        print(f"{k}: eighth {e[k][-1]:.9g}, full {h[k][-1]:.9g}")
        assert abs(e[k][-1] / h[k][-1] - 1.0) <= 1e-6
