"""Checkpoint and restart of a brittle run (issue 27, item 3): requirement "brazilian_disc,
checkpointed every 20 steps, killed with -9 after its first failed cohesive link and continued with
-restart, writes the history of the uninterrupted run with the same options, bitwise in every column
but wall_time, and the same field frames". The checkpoint it restarts from holds the links'
openings; the disc never takes a static step after its first failure (explicit to the split), so
no checkpoint of this scene holds failed links. Several minutes on one core, hence a study."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "integration"))
import compax_run  # noqa: E402
import test_restart  # noqa: E402

BRAZILIAN = compax_run.scene("verification/brazilian_disc.yaml")


def after_first_failure(out):
    """True once history.csv's last row counts a failed link."""
    def check():
        row = test_restart.last_row(out)
        return row is not None and float(row["failed_links"]) > 0
    return check


def test_brittle_restart_after_the_first_failed_link_is_bitwise(tmp_path):
    step, killed_rows, s = test_restart.restart_matches(BRAZILIAN, tmp_path, ["-checkpoint_every", 20],
                                                        condition_of=after_first_failure)
    h = compax_run.history(tmp_path / "killed")
    first_failure = next(i for i, n in enumerate(h["failed_links"]) if n > 0)
    assert killed_rows > first_failure and max(h["failed_links"]) > 0
    print(f"restarted at step {step}, killed at row {killed_rows}, first failed link at row {first_failure}")
