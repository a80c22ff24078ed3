"""Symmetry planes (-symmetry_planes, solver/scene/SymmetryPlanes.hh): half, quarter and eighth
models of symmetric scenes, reported as the full model.

Requirements (issue 28, item 1): a quarter-model plastic disc equals the full model to 1e-6 of the
force when the meshes are mirror images (the disc mesher builds every full disc from the quarter a
cut disc is); a half-model two-disc stack runs to 30%; the Hertz sphere as an eighth model. The
reference of the first is the full model itself, run over the same load steps: its independent
check is that every history column agrees, column by column.
"""
import json
import math
import re

import numpy as np
import pytest

import compax_run

QUARTER = compax_run.scene("verification/plastic_disc_soft_quarter.yaml")
FULL = compax_run.scene("verification/plastic_disc_soft.yaml")
# The same load steps in both runs (a fixed step of 0.0005 of the load, which needs no cut-back):
# adaptive steps follow Newton's iteration counts and the contact entry control, whose round-off
# differs between the two models and moves the load path by the time discretisation error (0.05%
# measured at h 0.02), far above the 1e-6 asked. h 0.02 and 20% of the travel keep it to 15 s.
STEPS = ["-mesh_h_surface", "0.02", "-load_dt", "0.0005", "-load_dt_max", "0.0005", "-load_grow", "1",
         "-load_entry_factor", "0", "-load_t_end", "0.2", "-output_fields_every", "100000"]
# The full model loaded as the quarter's mirror images: the bottom platen rises as the top falls.
SYMMETRIC_FULL = ["-rigid_top_uy", "0,-0.075", "-rigid_bottom_times", "0,1", "-rigid_bottom_uy", "0,0.075"]


@pytest.fixture(scope="module")
def disc_runs(tmp_path_factory):
    q, f = tmp_path_factory.mktemp("quarter"), tmp_path_factory.mktemp("full")
    compax_run.run(QUARTER, q, *STEPS)
    compax_run.run(FULL, f, *STEPS, *SYMMETRIC_FULL)
    return (compax_run.history(q), compax_run.summary(q)), (compax_run.history(f), compax_run.summary(f))


def test_quarter_disc_equals_the_full_model(disc_runs):
    """The quarter model's top-platen force equals the full model's to 1e-6 of the largest force at
    every load step (measured: 1e-9; both are converged to Newton's tolerances, rtol 1e-9, which
    bound their difference far below 1e-6), and so does every other history column the two share:
    energies, work, dissipation and yielded points are the whole disc's, the contact width the whole
    platen's, within 1e-6 of each column's largest value (the Newton and linear iteration counts
    and the wall time excepted: they are the solver's, not the model's)."""
    (hq, sq), (hf, sf) = disc_runs
    assert sq["status"] == sf["status"] == "completed"
    assert sq["symmetry"] == {"planes": ["x = 0", "y = 0"], "copies": 4}
    assert hq["time"] == hf["time"], "the two runs took different load steps"
    fq, ff = np.asarray(hq["top_fy"]), np.asarray(hf["top_fy"])
    scale = np.abs(ff).max()
    print(f"force: {ff[-1]:.6f} N/mm (full), largest difference {np.abs(fq - ff).max() / scale:.2e} of it")
    assert np.abs(fq - ff).max() <= 1e-6 * scale
    skip = {"stage", "newton_its", "linear_its", "wall_time", "force_imbalance", "energy_error"}
    shared = [k for k in hq if k in hf and k not in skip]
    assert {"top_contact_width", "E_strain", "W_ext", "D_plastic", "yielded_points"} <= set(shared)
    for k in shared:
        a, b = np.asarray(hq[k]), np.asarray(hf[k])
        assert np.abs(a - b).max() <= 1e-6 * max(np.abs(b).max(), 1e-300), k
    # The full model's bottom platen is the mirror image of the top one: the quarter's plane.
    assert np.abs(np.asarray(hf["bottom_fy"]) + ff).max() <= 1e-6 * scale
    # A quarter of the dofs (the nodes on the planes counted once): 4x fewer to within them.
    assert 3.5 * sq["dofs"] < sf["dofs"] < 4 * sq["dofs"]


def test_quarter_disc_balances_with_the_planes(disc_runs):
    """The planes' reactions balance the platen: every row's force_imbalance, |F_top + F_planes| over
    the largest, is within 1e-6 (Newton's absolute tolerance 1e-11 E L over forces of ~20 N/mm)."""
    (hq, _), _ = disc_runs
    assert np.max(hq["force_imbalance"]) <= 1e-6
    assert np.all(np.asarray(hq["top_fx"]) == 0.0), "the force along a cutting plane's normal cancels"


def scene_run(tmp_path_factory, scene):
    """History and summary of a scene run at its own settings (no field frames)."""
    d = tmp_path_factory.mktemp(scene.split("/")[-1].split(".")[0])
    compax_run.run(compax_run.scene(scene), d, "-output_fields_every", "100000")
    return compax_run.history(d), compax_run.summary(d)


@pytest.fixture(scope="module")
def stack_run(tmp_path_factory):
    return scene_run(tmp_path_factory, "verification/two_disc_stack_half.yaml")


def test_half_two_disc_stack_runs_to_30_percent(stack_run):
    """The half model of the two-disc stack reaches the end of the travel (30% of its height) and
    every quasi-static row balances the two platens to 1e-3 of their force (the full stack's test,
    test_robust_paths.py); the reported forces are the whole platens' (the lateral one cancels)."""
    h, s = stack_run
    assert s["status"] == "completed"
    assert h["top_uy"][-1] == pytest.approx(-0.3, abs=1e-12)
    ft, fb = np.asarray(h["top_fy"]), np.asarray(h["bottom_fy"])
    qs = np.asarray(h["quasi_static"]) > 0
    assert qs.sum() > 100
    assert np.all(np.abs(ft + fb)[qs] <= 1e-3 * np.abs(ft)[qs])
    assert np.all(np.asarray(h["top_fx"]) == 0.0)
    # At 30% the half stack carries the full stack's force: 164.1 N/mm is the full model's, measured
    # (two_disc_stack.yaml), whose path may differ where it buckles; the half model measured 164.2.
    assert 0.95 * 164.1 < -ft[-1] < 1.05 * 164.1


SPHERE_REF = json.loads((compax_run.SOURCE_DIR / "bench" / "results" / "hertz_sphere_richardson.json").read_text())


@pytest.fixture(scope="module")
def eighth_run(tmp_path_factory):
    return scene_run(tmp_path_factory, "verification/hertz_sphere_3d_eighth.yaml")


def test_hertz_sphere_as_an_eighth_model(eighth_run):
    """The eighth model of the Hertz sphere meets the full sphere's reference: F / F_Hertz(d) within
    2% of the Richardson extrapolation of the full model's mesh family (the tolerance of
    test_hertz_sphere.py, whose mesh the octant is the eighth of; measured: the eighth and the full
    model's forces agree to 4e-9), with d the platen's travel less its penetration (one contact, the
    centre held by z = 0), and the contact radius within 3% of sqrt(R d) at the end."""
    h, s = eighth_run
    R, E, nu = 0.25, 2.0e5, 0.3
    e_star = E / (1 - nu * nu)
    assert s["status"] == "completed" and s["symmetry"]["copies"] == 8
    d = -h["top_uz"][-1] - h["top_penetration"][-1]
    rho = -h["top_fz"][-1] / (4.0 / 3.0 * e_star * math.sqrt(R) * d ** 1.5)
    print(f"rho = {rho:.5f}, reference {SPHERE_REF['ratio_inf']:.5f}")
    assert abs(rho / SPHERE_REF["ratio_inf"] - 1.0) < 0.02
    a = math.sqrt(h["top_contact_area"][-1] / math.pi)
    assert abs(a / math.sqrt(R * d) - 1.0) < 0.03
    assert h["top_fx"][-1] == 0.0 and h["top_fy"][-1] == 0.0


@pytest.fixture(scope="module")
def hertz_quarter_run(tmp_path_factory):
    return scene_run(tmp_path_factory, "verification/hertz_disc_quarter.yaml")


def test_hertz_disc_as_a_quarter_model(hertz_quarter_run):
    """The quarter Hertz disc follows Johnson's closed form as the full disc does
    (test_hertz.py's tolerances): the force-compression curve within 2% past 20% of the final
    compression, the half-width and the peak pressure within 3% at the end. The compression is
    twice the platen's travel less its penetration (one contact; the centre held by y = 0), and the
    reported force and contact width are the whole platen's."""
    import hertz
    h, _ = hertz_quarter_run
    R, E, NU = 0.25, 2.0e5, 0.3
    delta = 2.0 * (-np.asarray(h["top_uy"]) - np.asarray(h["top_penetration"]))
    P = -np.asarray(h["top_fy"])
    late = delta >= 0.2 * delta[-1]
    worst = max(abs(p / hertz.force(d, R, E, NU) - 1.0) for p, d in zip(P[late], delta[late]))
    a = 0.5 * h["top_contact_width"][-1]
    print(f"worst force error {worst:.4f}; a {a / hertz.half_width(P[-1], R, E, NU) - 1:+.4f}; "
          f"p0 {h['top_peak_pressure'][-1] / hertz.peak_pressure(P[-1], R, E, NU) - 1:+.4f}")
    assert worst < 0.02
    assert abs(a / hertz.half_width(P[-1], R, E, NU) - 1.0) < 0.03
    assert abs(h["top_peak_pressure"][-1] / hertz.peak_pressure(P[-1], R, E, NU) - 1.0) < 0.03


def test_particle_crossing_a_plane_it_is_not_cut_by_stops_the_run(tmp_path):
    """A plane is no contact surface for a particle it does not cut (in the full model that particle
    would meet its mirror image there): a disc tangent to x = -0.25 that bulges across it under the
    platens stops the run with that reason, exit status 1, and the rows before it kept."""
    import subprocess
    hertz = compax_run.scene("verification/hertz_disc.yaml")
    r = subprocess.run([str(compax_run.EXE), "-options_file_yaml", str(hertz), "-output_dir", str(tmp_path),
                        "-mesh_h_surface", "0.02", "-mesh_h_interior", "0.05", "-mesh_order", "1",
                        "-symmetry_planes", "x=-0.25", "-rigid_top_segment", "0.3,0.25,-0.8,0.25",
                        "-rigid_bottom_segment", "-0.8,-0.25,0.3,-0.25"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 1
    last = r.stderr.strip().splitlines()[-1]
    assert re.fullmatch(r"compax: error: t = [0-9.e-]+: particle 0 crossed the symmetry plane x = -0.25, which it "
                        r"is not cut by: a plane is no contact surface for the particles it does not cut \(where "
                        r"the full model's particle meets its mirror image\); put a frictionless rigid wall on it",
                        last), last
    assert len(compax_run.history(tmp_path)["time"]) >= 1
