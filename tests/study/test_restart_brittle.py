"""Checkpoint and restart of a brittle run (issue 27, item 3): requirement "brazilian_disc,
checkpointed every 5 steps, killed with -9 after a checkpoint past its first failed cohesive link
and continued with -restart, writes the history of the uninterrupted run with the same options,
bitwise in every column but wall_time, and the same field frames" (the links' openings, failures,
released faces and fragments are in the checkpoint). Several minutes on one core, hence a study."""
import csv
import pathlib
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "integration"))
import compax_run  # noqa: E402
import test_restart  # noqa: E402

BRAZILIAN = compax_run.scene("verification/brazilian_disc.yaml")


def after_a_checkpoint_past_the_first_failure(out):
    """True once a checkpoint was written after history.csv first showed a failed link (history is
    flushed at most once a second, so the link failed before that): the restart then loads failed
    links, released faces and fragments."""
    seen = []

    def check():
        if not seen:
            try:
                with open(out / "history.csv") as f:
                    table = list(csv.reader(f))
            except FileNotFoundError:
                return False
            if len(table) > 1 and float(table[-1][table[0].index("failed_links")]) > 0:
                seen.append(time.time())
            return False
        return (out / "checkpoint.h5").stat().st_mtime > seen[0]
    return check


def test_brittle_restart_past_the_first_failed_link_is_bitwise(tmp_path):
    step, killed_rows, s = test_restart.restart_matches(BRAZILIAN, tmp_path, ["-checkpoint_every", 5],
                                                        condition_of=after_a_checkpoint_past_the_first_failure)
    h = compax_run.history(tmp_path / "killed")
    first_failure = next(i for i, n in enumerate(h["failed_links"]) if n > 0)
    assert step > h["step"][first_failure], (step, h["step"][first_failure])
    print(f"restarted at step {step}, killed at row {killed_rows}, first failed link at row {first_failure} "
          f"(step {h['step'][first_failure]:g})")
