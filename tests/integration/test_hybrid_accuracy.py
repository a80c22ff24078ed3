"""Short hybrid-accuracy test of the default suite (issue 29, item 6): requirement "on a scene where
Newton loses the static path, -solver_mode hybrid completes, switching stages, and its punch force
agrees within 5% with the always-explicit reference in every travel window past 20% of the peak".

Scene: inputs/verification/rearrangement.yaml (a frictionless column of three soft discs buckles
beside a large soft disc; -solver_mode implicit stops when the punch meets the column, at a travel of
0.005 mm). Reference: the always-explicit run at the stable increment without mass scaling or
damping, whose window means are committed test data (bench/results/rearrangement_explicit_reference.json,
from bench/hybrid_reference.py; the run takes about 5 minutes, too long for this suite; the study
tests/study/test_hybrid.py runs it beside the hybrid, and checks its inertial error, at most 2.5%,
half this tolerance, with a run of 3.8 times the mass). Windows of 0.0025 mm average out the explicit
run's elastic ringing (tests/integration/hybrid_curves.py). Tolerance 5%: the requirement's figure
(issue 5); measured 1.4% (bench/results/hybrid.md).
"""
import json

import compax_run
import hybrid_curves

SCENE = compax_run.scene("verification/rearrangement.yaml")
REFERENCE = json.loads((compax_run.SOURCE_DIR / "bench" / "results" /
                        "rearrangement_explicit_reference.json").read_text())


def test_hybrid_force_matches_the_explicit_reference(tmp_path):
    compax_run.run(SCENE, tmp_path, "-solver_mode", "hybrid", "-output_fields_every", "100000")
    h, s = compax_run.history(tmp_path), compax_run.summary(tmp_path)
    assert s["status"] == "completed", s["stop_reason"]
    assert s["stage_switches"] >= 1 and any(st != "implicit" for st in h["stage"])
    assert REFERENCE["window"] == hybrid_curves.WINDOW and REFERENCE["travel"] == hybrid_curves.TRAVEL
    u, dev = hybrid_curves.deviation_from_means(REFERENCE["window_means"], hybrid_curves.curve(h, True))
    print(f"{s['stage_switches']} stage switches, {s['explicit_steps']} explicit steps, wall {s['wall_time']:.1f} s; "
          "deviation per window:", " ".join(f"{x:.3f}" for x in dev))
    assert len(dev) >= 10
    assert dev.max() <= 0.05, f"max {dev.max():.3f} in the window at {u[dev.argmax()]:.4f} mm"
