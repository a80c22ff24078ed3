"""The paper's case study 4 in 3D (inputs/case4_spheres_3d.yaml): a soft and a hard ductile sphere,
side by side and touching, compressed between platens to a 20% height reduction, on a coarse mesh
(h = R/3 on the surface; the scene's own mesh is studied by bench/case4_spheres.py).
Requirement: issue "Three dimensions", the two-sphere scene: higher platen contact pressure on the
hard sphere (as the paper reports), global equilibrium at every step, particle-particle contact
between spheres.

References: the hard sphere yields at 240 MPa, the soft one at 50 MPa (Table 1); a fully plastic
flat contact carries a mean pressure of about 3 times the flow stress (Johnson, Contact Mechanics,
ch. 6), so the hard sphere's platen pressure should exceed the soft one's by about the ratio of flow
stresses (4.8 initially, less as hardening raises the soft sphere's). Equilibrium: the platens are the only
external loads.
"""
import math

import numpy as np
import pytest

import compax_run

R, E = 0.25, 2.0e5
SCENE = compax_run.scene("case4_spheres_3d.yaml")
COARSE = ["-mesh_h_surface", "0.08", "-mesh_h_interior", "0.12", "-output_particle_forces"]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("spheres_3d")
    compax_run.run(SCENE, d, *COARSE)
    return d, compax_run.history(d), compax_run.summary(d)


def test_reaches_twenty_percent_height_reduction(run):
    """The run completes at the top platen's full travel (0.1 mm = 20% of D), both spheres yield, and
    they press on each other (particle-particle contact area > 0 at the end)."""
    _, h, s = run
    assert s["status"] == "completed"
    assert h["top_uz"][-1] == pytest.approx(-0.1, rel=1e-9)
    assert h["yielded_points"][-1] > 0
    assert h["particle_contact_area"][-1] > 0.0
    assert -h["top_fz"][-1] > 0.0


def test_global_equilibrium_at_every_step(run):
    """The two platens' forces balance at every step and no lateral force arises (frictionless
    platens). Bound as in test_hertz_sphere.py: sqrt(N) 1e-11 E L + 1e-7 |F_top|, L = 4R the
    pair's size."""
    _, h, s = run
    tol = math.sqrt(s["dofs"]) * 1e-11 * E * 4 * R + 1e-7 * np.abs(np.asarray(h["top_fz"]))
    worst = compax_run.platen_imbalance(h, "top", "bottom", tol, "xyz")
    print(f"largest imbalance {worst:.2e} of the bound")


def test_hard_sphere_carries_the_higher_platen_pressure(run):
    """Both spheres are flattened by the same platen travel, so the geometric flats are alike and the
    ratio of their platen forces (-output_particle_forces) is that of their mean platen pressures.
    Plastic contact pressure scales with the flow stress: the ratio must lie between 2 and 4.8, the
    initial flow-stress ratio 240/50 (hardening, 500 MPa per unit plastic strain, raises the soft
    sphere's flow stress more in relative terms: at a plastic strain of 0.2 the ratio is 340/150 =
    2.3). The per-particle forces add up to the platen's force (to the CSV's digits).

    The penetrating areas (`top_p<k>_contact_area`) are a poor measure of a flattened plastic patch:
    its nodes sit at the platen within the halo, some just outside it, and the area from h = 0.1 to
    0.04 was 0.022 to 0.069 mm² in all while the force changed by 0.8% (bench/case4_spheres.py).
    Over those areas too the hard sphere's mean pressure is the higher at the end (measured 1.09 to
    2.1 times the soft one's at the four resolutions of the bench)."""
    _, h, _ = run
    soft, hard, total = (-np.asarray(h[c]) for c in ("top_p0_fz", "top_p1_fz", "top_fz"))
    assert np.allclose(soft + hard, total, rtol=1e-8, atol=1e-9)
    later = total > 0.2 * total[-1]
    ratio = hard[later] / soft[later]
    area_soft, area_hard = h["top_p0_contact_area"][-1], h["top_p1_contact_area"][-1]
    print(f"hard/soft platen force from {ratio.min():.2f} to {ratio.max():.2f}, at the end {ratio[-1]:.2f} "
          f"({hard[-1]:.1f} and {soft[-1]:.1f} N); mean pressure over the penetrating areas: hard "
          f"{hard[-1] / area_hard:.0f} MPa, soft {soft[-1] / area_soft:.0f} MPa")
    assert np.all(ratio > 2.0) and np.all(ratio < 240.0 / 50.0)
    assert hard[-1] / area_hard > soft[-1] / area_soft


def test_with_friction_the_run_completes_in_equilibrium_and_dissipates(tmp_path):
    """Coulomb friction in 3D (mu = 0.3 between the spheres and on both platens), on the coarsest
    mesh: the run reaches the full travel, the platens' forces balance along every axis (the bound
    above), and friction dissipates work (D_contact > 0: the spheres' bulging slides over the
    platens)."""
    compax_run.run(SCENE, tmp_path, "-mesh_h_surface", "0.1", "-mesh_h_interior", "0.12", "-contact_friction", "0.3",
                   "-rigid_top_friction", "0.3", "-rigid_bottom_friction", "0.3")
    h, s = compax_run.history(tmp_path), compax_run.summary(tmp_path)
    assert s["status"] == "completed"
    assert h["top_uz"][-1] == pytest.approx(-0.1, rel=1e-9)
    tol = math.sqrt(s["dofs"]) * 1e-11 * E * 4 * R + 1e-7 * np.abs(np.asarray(h["top_fz"]))
    compax_run.platen_imbalance(h, "top", "bottom", tol, "xyz", lateral_free=False)
    assert h["D_contact"][-1] > 0.0
    print(f"with friction: platen force {-h['top_fz'][-1]:.2f} N, D_contact {h['D_contact'][-1]:.4f} N mm, "
          f"W_ext {h['W_ext'][-1]:.4f} N mm, {s['wall_time']:.0f} s")
