"""Hertz point contact of an elastic sphere between rigid platens in 3D
(inputs/verification/hertz_sphere_3d.yaml: R = 0.25 mm, E = 2e5 MPa, nu = 0.3, 10-node tetrahedra,
compressed pole to pole by 1% of D).

Reference: Johnson, Contact Mechanics (1985), section 4.2, per contact F = (4/3) E* sqrt(R) d^1.5 and
a = sqrt(R d), E* = E/(1 - nu^2), d the approach of one contact. The FE approach is half the platen
travel minus the two contacts' penalty penetrations. A finite sphere's pole-to-pole compression is
not twice the half-space approach (its centre is not a distant point of a half-space): a converged
independent FE solution lies about 3% above the formula up to 1% of D
(../shared/reference/closed-forms.md). The force is therefore compared with 1.03 F(d), the contact
radius with sqrt(R d) (a 3% force correction is a 1% change of d, a 0.5% change of a).
Requirement: issue "Three dimensions", Hertz test.
"""
import math

import numpy as np
import pytest

import compax_run

R, E, NU = 0.25, 2.0e5, 0.3
E_STAR = E / (1 - NU * NU)
FINITE_SIZE = 1.03  # converged FE force over the half-space formula (closed-forms.md)
SCENE = compax_run.scene("verification/hertz_sphere_3d.yaml")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("hertz_sphere")
    proc = compax_run.run(SCENE, d)
    return d, compax_run.history(d), compax_run.summary(d), proc.stdout


def approach(h):
    """Approach d of one contact at every step (mm)."""
    travel = -np.asarray(h["top_uz"])
    return 0.5 * (travel - np.asarray(h["top_penetration"]) - np.asarray(h["bottom_penetration"]))


def test_force_and_contact_radius_follow_hertz(run):
    """From 0.5% to 1% of D compression (a/h_pole from 2.2 to 3.1) the force lies within 5% of the
    finite-size-corrected Hertz force and the contact radius within 3% of sqrt(R d) (the issue's
    tolerances)."""
    _, h, s, _ = run
    assert s["status"] == "completed"
    d = approach(h)
    F = -np.asarray(h["top_fz"])
    a = np.sqrt(np.asarray(h["top_contact_area"]) / math.pi)
    later = d >= 0.5 * 0.0025
    assert later.sum() >= 5
    for di, Fi, ai in zip(d[later], F[later], a[later]):
        FH = 4.0 / 3.0 * E_STAR * math.sqrt(R) * di ** 1.5
        print(f"d {di:.3e}: F {Fi:.3f} N = {Fi / FH:.4f} F_Hertz, a {ai:.4f} mm = {ai / math.sqrt(R * di):.4f} sqrt(R d)")
        assert abs(Fi / (FINITE_SIZE * FH) - 1.0) < 0.05
        assert abs(ai / math.sqrt(R * di) - 1.0) < 0.03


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
