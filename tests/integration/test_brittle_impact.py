"""Fragmentation by impact (inputs/verification/brittle_impact.yaml), explicit: a brittle disc
launched at 5 m/s onto a fixed frictionless platen shatters; its fragments fly apart and touch one
another and the platens.

Requirements (issue 6, "after full failure"): the fragments separate and never pass through each
other or the platens, and the momentum and energy bookkeeping stay within the explicit stage's
tolerances. References are exact conservation laws: no external work (fixed platens), so
E_kin(0) = E_kin + E_strain + E_contact + D_fracture; the platens' normals are +-y and nothing is
frictional, so the x momentum stays zero.
"""
import h5py
import numpy as np
import pytest

import compax_run

SCENE = compax_run.scene("verification/brittle_impact.yaml")
R, HALO = 0.25, 0.1 * 0.03


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("brittle_impact")
    compax_run.run(SCENE, out)
    return out, compax_run.history(out), compax_run.summary(out)


def test_disc_shatters_and_fragments_separate(run):
    """The disc breaks into many pieces whose areas add up to the disc's, and they move apart: the
    spread of the nodes grows by more than the contact halo (measured: 59 pieces)."""
    out, h, s = run
    assert s["status"] == "completed"
    assert s["n_fragments"] >= 10 and s["n_broken_particles"] == 1
    area = sum(f["area"] for f in s["fragments"])
    assert abs(area - np.pi * R ** 2) <= 0.01 * np.pi * R ** 2  # polygonal P1 disc, h = 0.03: -0.24%
    with h5py.File(out / "fields.h5", "r") as f:
        steps = sorted(f["steps"].keys(), key=int)
        x0 = f[f"steps/{steps[0]}/geometry"][:, 0]
        x1 = f[f"steps/{steps[-1]}/geometry"][:, 0]
    spread = (x1.max() - x1.min()) - (x0.max() - x0.min())
    print(f"{s['n_fragments']} fragments, spread {spread:+.4g} mm")
    assert spread > HALO


def test_fragments_never_interpenetrate(run):
    """Contact keeps every penetration below a tenth of the halo (the default's stable range; a
    penetration of the whole halo would be a pass-through), at every recorded step."""
    out, h, s = run
    assert max(h["max_penetration_ratio"]) < 0.1


def test_momentum_and_energy_are_conserved(run):
    """x momentum stays zero to round-off (1e-9 of the initial y momentum, accumulated over ~3e4
    steps), and the energy balance with D_fracture closes to 1%, the bound of the explicit tests
    (measured max 0.73%)."""
    out, h, s = run
    p0 = abs(h["momentum_y"][0])
    assert p0 > 0
    assert max(abs(p) for p in h["momentum_x"]) <= 1e-9 * p0
    print(f"max energy_error {max(h['energy_error']):.3g}, D_fracture {h['D_fracture'][-1]:.4g}")
    assert max(h["energy_error"]) <= 0.01
    assert h["D_fracture"][-1] > 0
