"""Case 2 (8 hard ductile + 8 brittle discs, inputs/case2_brittle_hard.yaml) at the other strengths
of the strength study, a study (ctest label `study`, about 20 minutes alone): requirement (issue 24) "case
2 reaches density 0.92 at f_t = 0.2, 20 and 200 MPa". 200 MPa is asserted by
integration.test_case2_brittle (density 0.93 at 0.66 s, energy_error at most 5%); this file runs 20
and 0.2 MPa, each to the scene's stop at density 0.92.

A run reaches 0.92 only if the energy guard (-explicit_energy_tolerance 0.1) lets it: every row of
a completed run has energy_error below 0.1, so completion is the energy check too.

0.2 MPa runs with the strength study's fixed increment of 5e-6 s (python/brittle_study.py,
STRENGTH_OPTIONS: the links' claps through δn = 0 need the link nodes' ω Δt near 0.4; with the
scene's increment the energy guard stops it at density 0.851, t = 0.332 s).

Measured on 43770b2 (1606 s for both, beside the two-job strength study): 20 MPa completes at
density 0.920 (55000 explicit steps, 646 s, energy_error at most 0.042, 214 fragments); 0.2 MPa at
density 0.921 (122500 steps, 958 s, energy_error at most 0.016, 32 fragments). Before 7454e04, 0.2
MPa at 5e-6 s diverged at t = 0.427 s (density 0.873: a link whose sides had turned by about 180
degrees), and 20 MPa reached 0.921 with energy_error 0.069 (419 s, one run at a time).
"""
import pathlib
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "integration"))
import compax_run  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "python"))
import brittle_study  # noqa: E402

SCENE = compax_run.scene("case2_brittle_hard.yaml")


@pytest.mark.parametrize("strength", ["20", "0.2"])
def test_case2_reaches_092(tmp_path, strength):
    proc = compax_run.run(SCENE, tmp_path, "-mat_brittle_tensile_strength", strength,
                          *brittle_study.STRENGTH_OPTIONS.get(strength, []),
                          "-output_fields_every", "100000", check=False, timeout=3600)
    h, s = compax_run.history(tmp_path), compax_run.summary(tmp_path)
    e = np.asarray(h["energy_error"])
    print(f"f_t {strength} MPa: {s['status']} at density {h['relative_density'][-1]:.3f}, {s['steps']} steps, "
          f"{s['wall_time']:.0f} s, energy_error at most {e.max():.3f}, {s.get('n_fragments')} fragments")
    assert proc.returncode == 0, proc.stderr
    assert s["status"] == "completed" and "relative density" in s["stop_reason"], s["stop_reason"]
    assert h["relative_density"][-1] >= 0.92
    assert e.max() < 0.1
