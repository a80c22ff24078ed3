"""Viscous stabilisation of the quasi-static solver (-solver_stabilization, and the hybrid's
stabilized stages, -hybrid_stabilization): nodal dashpots c = eta E/L^2 V T that carry Newton through
a lost static path at the cost of Newton steps.

Requirements:
- on a scene whose static path is never lost, the dashpots change the punch force by at most 0.1%
  and their work is at most 0.1% of W_ext (eta = 1e-6);
- on the rearrangement scene, where plain Newton stops (tests/study/test_hybrid.py
  test_implicit_alone_stops), -solver_mode implicit with the dashpots completes the run, with the
  energy balance within 2%;
- -solver_mode hybrid tries a stabilized stage before an explicit one: the switch is logged, the
  history's stage column shows it, the run completes, energy within 2%.
The physics of these runs against an always-explicit reference (within 5%) is in
tests/study/test_hybrid.py (the reference takes about 10 minutes).
"""
import numpy as np
import pytest

import compax_run

REARRANGEMENT = compax_run.scene("verification/rearrangement.yaml")
FAST = ["-output_fields_every", "100000"]


def energy_ok(h):
    """Largest energy_error over the rows where W_ext exceeds 1% of its final value (before that
    both sides of the balance are round-off sized), and at the end."""
    err, w = np.asarray(h["energy_error"]), np.asarray(h["W_ext"])
    rows = w > 0.01 * w[-1]
    return err[rows].max(), err[-1]


def test_dashpots_do_not_drag_a_stable_path(tmp_path):
    """Plastic disc between platens (coarse mesh, equal load steps so the rows match): with and
    without eta = 1e-6 the platen force differs by at most 0.1% of its largest value, and the
    dashpots' work (D_damping) is at most 0.1% of W_ext (measured: 0.017% and 0.017%; the drag is
    eta times the ratio of the dashpot weight E/L^2 V T v to the force, about 2e-4 here)."""
    scene = compax_run.scene("verification/plastic_disc_soft.yaml")
    opts = ["-solver_mode", "implicit", "-mesh_h_surface", "0.1", "-mesh_h_interior", "0.2",
            "-load_dt", "0.01", "-load_dt_max", "0.01", "-load_grow", "1", "-load_entry_factor", "0"]
    runs = {}
    for eta in ("0", "1e-6"):
        out = tmp_path / eta
        compax_run.run(scene, out, *opts, "-solver_stabilization", eta, *FAST)
        runs[eta] = compax_run.history(out)
    a, b = runs["0"], runs["1e-6"]
    assert np.array_equal(a["time"], b["time"])
    fa, fb = np.asarray(a["top_fy"]), np.asarray(b["top_fy"])
    dev = np.abs(fb - fa).max() / np.abs(fa).max()
    work = b["D_damping"][-1] / b["W_ext"][-1]
    print(f"force deviation {dev:.2e}, dashpot work / W_ext {work:.2e}")
    assert a["D_damping"][-1] == 0.0
    assert dev <= 1e-3
    assert 0.0 < work <= 1e-3


def test_implicit_with_dashpots_completes_the_rearrangement(tmp_path):
    """-solver_mode implicit -solver_stabilization 1e-6 runs the rearrangement scene to its end,
    never explicitly, with the energy balance within 2%."""
    compax_run.run(REARRANGEMENT, tmp_path, "-solver_mode", "implicit", "-solver_stabilization", "1e-6", *FAST)
    h, s = compax_run.history(tmp_path), compax_run.summary(tmp_path)
    assert s["status"] == "completed", s["stop_reason"]
    assert h["time"][-1] == pytest.approx(5.2e-4)
    assert set(h["stage"]) == {"implicit"} and s["explicit_steps"] == 0
    worst, end = energy_ok(h)
    print(f"{s['wall_time']:.1f} s, energy_error max {worst:.2e} end {end:.2e}, "
          f"D_damping / W_ext {h['D_damping'][-1] / h['W_ext'][-1]:.2e}")
    assert worst < 0.02


def test_hybrid_tries_a_stabilized_stage_first(tmp_path):
    """The hybrid run of the rearrangement scene (defaults: -hybrid_stabilization 1e-6) logs a
    switch to the stabilized stage and a return to Newton, records `stabilized` rows, completes,
    and keeps the energy balance within 2%."""
    proc = compax_run.run(REARRANGEMENT, tmp_path, *FAST)
    h, s = compax_run.history(tmp_path), compax_run.summary(tmp_path)
    assert s["status"] == "completed", s["stop_reason"]
    assert "the static path is lost, switching to the stabilized stage" in proc.stdout
    assert "of the rigid-body forces, back to Newton" in proc.stdout
    assert "stabilized" in h["stage"] and s["stage_switches"] >= 2
    worst, end = energy_ok(h)
    print(f"{s['wall_time']:.1f} s, {s['stage_switches']} stage switches, {s['explicit_steps']} explicit "
          f"steps, energy_error max {worst:.2e}")
    assert worst < 0.02
