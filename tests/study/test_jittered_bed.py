"""The jittered 5 x 5 bed of the robust-paths issue (24), a study (ctest label `study`, about 10
minutes): requirement "a bed of 25 soft ductile discs of radii 0.23..0.25 mm, off the lattice
(python/die_beds.py jittered 5, initial relative density 0.615), is pressed to 0.90 with default
solver settings, and in every row marked quasi-static the die's forces balance within 1%".

Measured (2 cores, beside another run): 620 s, 77448 steps (75683 explicit), 28 stage switches;
2530 rows, 183 of them quasi-static (7%), the largest imbalance among them 2.6e-7. The rows that
are not quasi-static are stabilized (median imbalance 25%) and explicit (24%) ones: the bed
rearranges for most of the load, and those rows say so. The issue measured density 0.811 after
420 s; before the kinetic-energy hold gave up on a motion that does not decay, the run stopped at
density 0.711 (E_kin held above 5% of the stored energy for 200000 steps).
"""
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "integration"))
import compax_run  # noqa: E402
from test_robust_paths import DIE, die_bed, imbalance  # noqa: E402


def test_jittered_bed_reaches_090_in_balance(tmp_path):
    compax_run.run(compax_run.scene("lattice_die.yaml"), tmp_path, *die_bed("jittered", 5),
                   "-stop_relative_density", "0.90", timeout=3600)
    h, s = compax_run.history(tmp_path), compax_run.summary(tmp_path)
    assert s["status"] == "completed" and "relative density" in s["stop_reason"], s["stop_reason"]
    assert h["relative_density"][-1] >= 0.90
    imb = imbalance(h, DIE)
    assert np.allclose(imb, h["force_imbalance"], rtol=1e-6, atol=1e-9)
    qs = np.asarray(h["quasi_static"]) == 1
    print(f"{s['steps']} steps ({s['explicit_steps']} explicit), {s['wall_time']:.1f} s; {qs.sum()} of {len(qs)} "
          f"rows quasi-static ({qs.mean():.0%}), largest imbalance among them {imb[qs].max():.2e}; "
          f"stage changes {s['stage_changes']}")
    assert imb[qs].max() < 0.01
