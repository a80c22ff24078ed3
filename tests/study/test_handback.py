"""The hand-back of an explicit stage to a stabilized stage (-hybrid_stabilized_handback), a study
(ctest label `study`, about 2 minutes): requirement "an explicit stage whose settled state plain
Newton cannot balance hands it to a stabilized stage, and the run then needs fewer explicit steps
than one that goes on explicitly".

Scene: case1_mesh_very_coarse.yaml to relative density 0.846. Since Newton's convergence test has a
round-off floor (issue 24), plain Newton balances every settled state of the scene this test used
before (contact modulus E, density 0.803: no explicit stage at all now), so the hand-back needs the
denser state: the path is lost with the dashpots on at t = 0.269 and 0.273, and the second explicit
stage's settled state at t = 0.2822 is handed to a stabilized stage. Measured: 5200 against 6539
explicit steps, 46.2 s against 48.4 s (before the floor, on the old
scene: 1272 against 3097).
"""
import pathlib
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "integration"))
import compax_run  # noqa: E402

SCENE = compax_run.scene("case1_mesh_very_coarse.yaml")
OPTS = ["-stop_relative_density", "0.846", "-output_fields_every", "100000"]


@pytest.mark.xfail(strict=True, reason="since the hybrid explicit stage scales its mass to the Gershgorin bound "
                   "(53eb56c) the scene's only explicit stage (t = 0.2689) settles after 1777 steps into a state "
                   "plain Newton balances, so no hand-back happens and the requirement is not exercised (measured "
                   "at densities 0.846, 0.855 and 0.87); a scene that needs the hand-back is still to be found")
def test_explicit_stage_hands_an_unbalanced_state_to_a_stabilized_stage(tmp_path):
    runs = {}
    for handback in ("true", "false"):
        out = tmp_path / handback
        proc = compax_run.run(SCENE, out, *OPTS, "-hybrid_stabilized_handback", handback, timeout=3600)
        runs[handback] = (proc.stdout, compax_run.summary(out))
    (log_on, on), (log_off, off) = runs["true"], runs["false"]
    print(f"explicit steps {on['explicit_steps']} against {off['explicit_steps']}, "
          f"{on['wall_time']:.1f} s against {off['wall_time']:.1f} s")
    assert on["status"] == off["status"] == "completed"
    assert "explicit steps, back to the stabilized stage" in log_on
    assert "back to the stabilized stage" not in log_off
    assert 0 < on["explicit_steps"] < off["explicit_steps"]
