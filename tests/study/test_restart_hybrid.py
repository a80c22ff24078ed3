"""Checkpoint and restart of a hybrid run killed inside an explicit stage (issue 27, item 3):
requirement "case1_mesh_very_coarse, checkpointed every 20 steps and killed with -9 while its first
explicit stage runs, continued with -restart, writes the history of the uninterrupted run with the
same options, bitwise in every column but wall_time, and the same field frames". Checkpoints are
taken at static steps only, so the restart takes the explicit stage again from the checkpoint
before it. About 4 minutes on one core (the uninterrupted run alone is 90 s), hence a study."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "integration"))
import compax_run  # noqa: E402
import test_restart  # noqa: E402

CASE1 = compax_run.scene("case1_mesh_very_coarse.yaml")


def in_explicit_stage(out):
    """True once history.csv's last row is an explicit one."""
    def check():
        row = test_restart.last_row(out)
        return row is not None and row["stage"] == "explicit"
    return check


def test_hybrid_restart_inside_an_explicit_stage_is_bitwise(tmp_path):
    step, killed_rows, s = test_restart.restart_matches(CASE1, tmp_path, ["-checkpoint_every", 20],
                                                        condition_of=in_explicit_stage)
    h = compax_run.history(tmp_path / "killed")
    # The kill came inside the stage: the restart's checkpoint is before the first explicit row.
    first_explicit = h["stage"].index("explicit")
    assert h["step"][first_explicit] > step
    assert killed_rows > first_explicit
    assert s["explicit_steps"] > 0
    print(f"restarted at step {step}, killed at row {killed_rows}, first explicit row {first_explicit}")
