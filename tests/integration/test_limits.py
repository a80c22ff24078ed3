"""User limits on a run (issue "Run time against error", item 4): requirement "a run that reaches
-load_max_steps or -load_max_wall_time stops cleanly at the end of a step: exit status 0, summary
status stopped with the limit named, and all output (history, fields, summary) written up to that
step"."""
import pytest

import compax_run

SCENE = compax_run.scene("verification/hertz_disc.yaml")


def check_stopped(out, proc, reason):
    assert proc.returncode == 0, proc.stderr
    s = compax_run.summary(out)
    assert s["status"] == "stopped"
    assert s["stop_reason"].startswith(reason), s["stop_reason"]
    h = compax_run.history(out)
    assert len(h["step"]) == s["steps"] >= 1
    assert (out / "fields.xdmf").is_file() and (out / "fields.h5").is_file()
    assert not list(out.glob("*.tmp"))
    assert f"compax: {s['stop_reason']}" in proc.stdout
    return h, s


def test_step_limit(tmp_path):
    """-load_max_steps 3 ends the run after its third accepted step, before the load's end."""
    proc = compax_run.run(SCENE, tmp_path, "-load_max_steps", "3")
    h, s = check_stopped(tmp_path, proc, "stopped: -load_max_steps 3 accepted steps at t = ")
    assert s["steps"] == 3 and h["time"][-1] < 1.0


def test_wall_time_limit(tmp_path):
    """-load_max_wall_time 1 ends a run that needs far longer at the first step past 1 s of wall
    time (the Hertz disc in 1000 steps of at most 1e-3: about 20 s)."""
    proc = compax_run.run(SCENE, tmp_path, "-load_max_wall_time", "1", "-load_dt_max", "1e-3")
    h, s = check_stopped(tmp_path, proc, "stopped: wall time ")
    assert "passed -load_max_wall_time 1 at t = " in s["stop_reason"]
    assert h["time"][-1] < 1.0
    assert h["wall_time"][-1] >= 1.0 - 0.5  # wall_time counts from the first step, the limit from start-up
