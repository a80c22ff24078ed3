"""User limits on a run (issue "Run time against error", item 4): requirement "a run that reaches
-load_max_steps or -load_max_wall_time stops cleanly at the end of a step: exit status 0, summary
status stopped with the limit named, and all output (history, fields, summary) written up to that
step"."""
import re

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
    """-load_max_wall_time 3 ends a run that needs far longer once 3 s of wall time have passed (the
    Hertz disc in 1000 steps of at most 1e-3: about 20 s). 3 s, not 1: set-up and the first steps
    must fit before the limit on a loaded machine (at 1 s a loaded run stopped inside its first
    step, with no row to check)."""
    proc = compax_run.run(SCENE, tmp_path, "-load_max_wall_time", "3", "-load_dt_max", "1e-3")
    h, s = check_stopped(tmp_path, proc, "stopped: wall time ")
    assert "passed -load_max_wall_time 3 at t = " in s["stop_reason"]
    assert h["time"][-1] < 1.0
    assert s["wall_time"] >= 3.0  # summary.json's wall time counts from start-up, as the limit does


def test_energy_guard_stops_a_run_whose_balance_is_lost(tmp_path):
    """An explicit run whose energy_error passes -explicit_energy_tolerance stops there with one
    error line and a non-zero exit, and keeps everything written up to that row (summary status
    stopped, reason "failed: ..."). The bouncing disc's balance closes to 5.7e-4 over the bounce
    (the default tolerance 0.1 never fires); a tolerance of 2e-4 is passed during the contact."""
    proc = compax_run.run(compax_run.scene("verification/bouncing_disc.yaml"), tmp_path,
                          "-explicit_energy_tolerance", "2e-4", check=False)
    assert proc.returncode != 0
    errors = [l for l in proc.stderr.splitlines() if l.startswith("compax: error:")]
    assert len(errors) == 1, proc.stderr
    assert errors[0].startswith("compax: error: energy balance lost at t = ")
    assert "exceeds -explicit_energy_tolerance 0.0002: work unaccounted for" in errors[0]
    s = compax_run.summary(tmp_path)
    assert s["status"] == "stopped"
    assert s["stop_reason"] == "failed: " + errors[0][len("compax: error: "):]
    h = compax_run.history(tmp_path)
    assert len(h["step"]) >= 2 and h["time"][-1] < 3.5e-5
    assert max(h["energy_error"][:-1]) <= 2e-4 < h["energy_error"][-1]
    assert (tmp_path / "fields.xdmf").is_file() and not list(tmp_path.glob("*.tmp"))


def test_wall_time_limit_inside_a_newton_step(tmp_path):
    """-load_max_wall_time is met inside a long Newton solve (issue 27, item 6): a step whose Newton
    is damped to 1% per iteration (100000 iterations allowed) would run for many minutes; the run
    stops within one iteration (0.15 s here; 1.5 s allowed for a loaded machine) of the 3 s limit,
    status stopped, the step abandoned and named."""
    proc = compax_run.run(SCENE, tmp_path, "-load_max_wall_time", "3", "-snes_linesearch_type", "basic",
                          "-snes_linesearch_damping", "0.01", "-snes_max_it", "100000", timeout=120)
    s = compax_run.summary(tmp_path)
    assert s["status"] == "stopped" and s["steps"] == 0
    assert re.fullmatch(r"stopped: wall time \S+ s passed -load_max_wall_time 3 at t = 0, the load step to t = \S+ "
                        r"abandoned", s["stop_reason"]), s["stop_reason"]
    assert 3.0 <= s["wall_time"] <= 4.5
    assert f"compax: {s['stop_reason']}" in proc.stdout


def test_wall_time_limit_inside_an_explicit_output_interval(tmp_path):
    """... and at the explicit sub-step it passes, not at the next recorded row: the bouncing disc,
    recording every 10^6 sub-steps (its whole run is about 27000), stops within 1 s of the 2 s limit
    with the state it reached recorded."""
    proc = compax_run.run(compax_run.scene("verification/bouncing_disc.yaml"), tmp_path, "-load_max_wall_time", "2",
                          "-explicit_output_every", "1000000", timeout=120)
    s = compax_run.summary(tmp_path)
    assert s["status"] == "stopped" and 2.0 <= s["wall_time"] <= 3.0
    assert s["stop_reason"].startswith("stopped: wall time ") and s["steps"] >= 1
    h = compax_run.history(tmp_path)
    assert len(h["step"]) == 1 and h["step"][0] == s["steps"] and 0.0 < h["time"][0] < 3.5e-5


def test_wall_time_limit_covers_meshing(tmp_path):
    """... and meshing (checked between particles: the 200 distinct discs of the polydisperse bed take
    about 0.7 s): one error line naming the particle, a non-zero exit, the output directory untouched."""
    (tmp_path / "summary.json").write_text("earlier run\n")
    proc = compax_run.run(compax_run.scene("random_polydisperse_2d.yaml"), tmp_path, "-load_max_wall_time", "0.05",
                          check=False, timeout=120)
    assert proc.returncode != 0
    assert re.fullmatch(r"compax: error: wall time \S+ s passed -load_max_wall_time 0.05 while meshing particle "
                        r"\d+ of 200: nothing was written", proc.stderr.strip()), proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json"]
    assert (tmp_path / "summary.json").read_text() == "earlier run\n"
