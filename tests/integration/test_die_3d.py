"""Die compaction in 3D (inputs/case4_die_cell_3d.yaml): one soft ductile sphere in a cubic die,
finite strain von Mises, from the simple-cubic packing density to 0.8. Requirement: issue "Three
dimensions", 3D die quantities and plasticity in a 3D run.

References: the initial density is the sphere's volume over the cube's, pi/6 (the faceted P2
sphere misses it by O(h^4)); the particle volume stays that of the sphere up to the elastic
volume change (plastic flow is isochoric); the die stresses are the wall forces over the box faces;
equilibrium of the whole assembly.
"""
import math

import numpy as np
import pytest

import compax_run

R = 0.25
SCENE = compax_run.scene("case4_die_cell_3d.yaml")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("die_3d")
    compax_run.run(SCENE, d)
    return d, compax_run.history(d), compax_run.summary(d)


def test_reaches_density_with_plastic_flow(run):
    """The run completes at density 0.8, and the sphere has yielded."""
    _, h, s = run
    assert s["status"] == "completed"
    assert h["relative_density"][-1] >= 0.8
    assert h["yielded_points"][-1] > 0
    assert h["D_plastic"][-1] > 0.5 * h["W_ext"][-1]  # a ductile compaction dissipates most of the work


def test_density_is_particle_volume_over_box_volume(run):
    """First step: pi/6 to 1e-4 (the P2 sphere's volume error at h = R/5 is ~3e-5, closed-forms of
    the tetrahedra test). Every step: density x box volume (side 2R, height 2R - travel) is the
    sphere's volume to within its elastic volume change, |p|/K < 2e-3 here (p < 200 MPa, K = E/(3(1 -
    2 nu)) = 1.9e5 MPa)."""
    _, h, _ = run
    rho = np.asarray(h["relative_density"])
    assert abs(rho[0] / (math.pi / 6) - 1.0) < 1e-4
    box = (2 * R) ** 2 * (2 * R + np.asarray(h["punch_uz"]))
    volume = rho * box
    sphere = 4.0 / 3.0 * math.pi * R ** 3
    print(f"particle volume from {volume.min() / sphere:.5f} to {volume.max() / sphere:.5f} of the sphere's")
    assert np.all(np.abs(volume / sphere - 1.0) < 2e-3)


def test_die_stresses_are_wall_forces_over_box_faces(run):
    """sigma_z = mean of the punch's and the bottom's -f.n over (2R)^2, sigma_x the same of the x
    walls over (2R)(2R - travel)
    (to the CSV's 10 digits), and the assembly is in equilibrium along every axis (bound of the 2D
    equilibrium test: sqrt(N) 1e-11 E L + 1e-7 |F|)."""
    _, h, s = run
    height = 2 * R + np.asarray(h["punch_uz"])
    # -f.n with n the wall's inward normal: the punch (n = -z) pushes down, f_z < 0, compression < 0.
    sz = 0.5 * (np.asarray(h["punch_fz"]) - np.asarray(h["bottom_fz"])) / (2 * R) ** 2
    assert np.allclose(h["sigma_z"], sz, rtol=1e-8, atol=1e-9)
    sx = 0.5 * (-np.asarray(h["left_fx"]) + np.asarray(h["right_fx"])) / (2 * R * height)
    assert np.allclose(h["sigma_x"], sx, rtol=1e-8, atol=1e-9)
    tol = math.sqrt(s["dofs"]) * 1e-11 * 1.96e5 * 2 * R + 1e-7 * np.abs(np.asarray(h["punch_fz"]))
    for a, b, c in (("left", "right", "x"), ("front", "back", "y"), ("bottom", "punch", "z")):
        assert np.all(np.abs(np.asarray(h[f"{a}_f{c}"]) + np.asarray(h[f"{b}_f{c}"])) <= tol), c
    print(f"at density {h['relative_density'][-1]:.3f}: sigma_x {h['sigma_x'][-1]:.1f}, sigma_y {h['sigma_y'][-1]:.1f}, "
          f"sigma_z {h['sigma_z'][-1]:.1f} MPa, p {h['p'][-1]:.1f}, q {h['q'][-1]:.1f} MPa")


def test_simple_cubic_lattice_fills_the_die_to_pi_over_6(tmp_path):
    """The 2 x 2 x 2 simple-cubic lattice of inputs/case4_die_3d.yaml (-particles_layout rect,
    -particles_nz 2): eight spheres of radius R at (R + 2R i, R + 2R j, R + 2R k), touching their
    neighbours and the walls, so the die starts at pi/6 (one load step is run). Bound 1e-3: the
    faceted P2 spheres at h = 0.12 (about R/2) miss the sphere's volume by O(h^4), measured 2e-4."""
    compax_run.run(compax_run.scene("case4_die_3d.yaml"), tmp_path, "-mesh_h_surface", "0.12", "-mesh_h_interior",
                   "0.15", "-load_max_steps", "1")
    h, s = compax_run.history(tmp_path), compax_run.summary(tmp_path)
    assert s["particles"] == 8
    assert abs(h["relative_density"][0] / (math.pi / 6) - 1.0) < 1e-3
    print(f"initial density {h['relative_density'][0]:.5f} (pi/6 = {math.pi / 6:.5f})")
