"""Checkpoint and restart (issue 27, item 3): requirement "a run killed with -9 and continued with
-restart from its last checkpoint writes the history of the uninterrupted run, bitwise in every
column but wall_time, and the same field frames"; checkpoints are written at the start of static
load steps (solver/stages/StageController.hh), so a hybrid run killed inside an explicit stage takes
that stage again from the checkpoint before it, and between two explicit steps of an explicit run."""
import csv
import re
import subprocess
import sys
import time

import h5py

import compax_run

PLASTIC = compax_run.scene("verification/plastic_disc_soft.yaml")
COARSE = ["-mesh_h_surface", "0.02", "-mesh_h_interior", "0.05"]  # the plastic disc in 9 s instead of 30


def start(scene, out, *options):
    cmd = [str(compax_run.EXE), "-options_file_yaml", scene, "-output_dir", str(out), *map(str, options)]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def rows(out):
    """history.csv without its wall_time column, as text: compared bit for bit."""
    with open(out / "history.csv") as f:
        table = list(csv.reader(f))
    keep = [i for i, name in enumerate(table[0]) if name != "wall_time"]
    return [[r[i] for i in keep] for r in table]


def frames(out):
    """Every dataset of every field frame, as bytes (through fields.h5's links)."""
    found = {}

    def walk(group, prefix):
        for key in group:
            obj = group[key]
            if isinstance(obj, h5py.Dataset):
                found[prefix + key] = obj[()].tobytes()
            else:
                walk(obj, prefix + key + "/")
    with h5py.File(out / "fields.h5", "r") as f:
        walk(f, "")
    return found


def last_row(out):
    """history.csv's last row as {column: text}, or None before the first row (the study tests wait
    for a stage or a failure with it; the file is flushed at most once a second)."""
    try:
        with open(out / "history.csv") as f:
            table = list(csv.reader(f))
    except FileNotFoundError:
        return None
    return dict(zip(table[0], table[-1])) if len(table) > 1 else None


def kill_after_checkpoint(proc, out, condition=lambda: True, timeout=600):
    """kill -9 once a checkpoint exists and `condition` holds (polled every 50 ms)."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        assert proc.poll() is None, "the run ended before it could be killed"
        if (out / "checkpoint.h5").exists() and condition():
            proc.kill()
            proc.communicate(timeout=60)
            return
        time.sleep(0.05)
    proc.kill()
    raise AssertionError("no checkpoint in time")


def restart_matches(scene, tmp_path, options, condition_of=None):
    ref, run = tmp_path / "uninterrupted", tmp_path / "killed"
    compax_run.run(scene, ref, *options)
    proc = start(scene, run, *options)
    kill_after_checkpoint(proc, run, condition_of(run) if condition_of else (lambda: True))
    killed_rows = len(rows(run)) - 1 if (run / "history.csv").exists() else 0
    r = compax_run.run(scene, run, *options, "-restart", run)
    m = re.search(r"compax: restarting from \S+ at step (\d+)", r.stdout)
    assert m, r.stdout[-2000:]
    assert rows(run) == rows(ref)
    assert frames(run) == frames(ref)
    s = compax_run.summary(run)
    assert s["status"] == "completed" and s["rows"] == compax_run.summary(ref)["rows"]
    return int(m.group(1)), killed_rows, s


def test_implicit_restart_is_bitwise(tmp_path):
    """plastic_disc_soft (implicit, von Mises at finite strain; coarser mesh), a checkpoint every 5
    steps, killed after its first checkpoint: the continued run's history and frames equal the
    uninterrupted run's."""
    step, killed_rows, s = restart_matches(PLASTIC, tmp_path, [*COARSE, "-checkpoint_every", 5])
    assert step >= 5 and s["checkpoints"] >= 1


def refused(args, message_regex):
    proc = subprocess.run([str(compax_run.EXE), *map(str, args)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 1, proc.stderr
    assert re.fullmatch(message_regex, proc.stderr.strip()), proc.stderr


def test_restart_refusals(tmp_path):
    """-restart of a directory without a checkpoint, or with a checkpoint of other options, and
    checkpoints where they cannot be taken, are one error line each; the directory is untouched."""
    empty = tmp_path / "empty"
    empty.mkdir()
    refused(["-options_file_yaml", PLASTIC, "-restart", empty],
            re.escape(f"compax: error: cannot open checkpoint file '{empty}/checkpoint.h5' (No such file or "
                      "directory)"))
    assert list(empty.iterdir()) == []
    run = tmp_path / "run"
    compax_run.run(PLASTIC, run, "-checkpoint_every", 2, "-load_max_steps", 4)
    before = {p.name: p.stat().st_mtime_ns for p in run.iterdir()}
    refused(["-options_file_yaml", PLASTIC, "-checkpoint_every", 2, "-load_max_steps", 4, "-contact_penalty", 2,
             "-restart", run],
            re.escape(f"compax: error: -restart {run}: its checkpoint was written with other options (options_hash ")
            + r"[0-9a-f]{16}, these [0-9a-f]{16}\): restart with the options of that run")
    refused(["-options_file_yaml", PLASTIC, "-restart", run, "-output_dir", tmp_path / "other"],
            re.escape(f"compax: error: -restart {run} continues the run in that directory: -output_dir "
                      f"{tmp_path / 'other'} names another"))
    assert {p.name: p.stat().st_mtime_ns for p in run.iterdir()} == before


def test_3d_restart_is_bitwise(tmp_path):
    """The same in 3D: case4_die_cell_3d (two spheres in a die, to density 0.8) with P1 elements in
    steps of at most 0.4% of the load (168 steps, 9 s), a checkpoint every 20 steps."""
    options = ["-mesh_order", 1, "-load_dt_max", 0.004, "-checkpoint_every", 20]
    step, _, s = restart_matches(compax_run.scene("case4_die_cell_3d.yaml"), tmp_path, options)
    assert step >= 20 and s["steps"] >= 100


def test_studies_resume_interrupted_runs_from_their_checkpoints(tmp_path):
    """python/compax_runs.resume_options, which yield_sweep.py, curve_study.py and case_study.py add
    to a run's command: ["-restart", dir] for a killed run whose checkpoint has these options, []
    for other options and, once the continued run completed, for the finished run."""
    sys.path.insert(0, str(compax_run.SOURCE_DIR / "python"))
    import compax_runs
    out = tmp_path / "run"
    opts = [*COARSE, "-checkpoint_every", "5"]
    assert compax_runs.resume_options(compax_run.EXE, PLASTIC, opts, out) == []
    proc = start(PLASTIC, out, *opts)
    kill_after_checkpoint(proc, out)
    assert compax_runs.resume_options(compax_run.EXE, PLASTIC, opts, out) == ["-restart", str(out)]
    assert compax_runs.resume_options(compax_run.EXE, PLASTIC, opts + ["-contact_penalty", "2"], out) == []
    compax_run.run(PLASTIC, out, *opts, *compax_runs.resume_options(compax_run.EXE, PLASTIC, opts, out))
    assert compax_run.summary(out)["status"] == "completed"
    assert compax_runs.resume_options(compax_run.EXE, PLASTIC, opts, out) == []


def test_explicit_restart_after_fracture_is_bitwise(tmp_path):
    """An explicit run (brittle_impact: a Rankine disc shattering on a wall, -solver_mode explicit)
    checkpoints every 500 explicit steps and is killed after its first links failed (step 9200):
    continued from a checkpoint that holds failed links and fragments, its history and frames equal
    the uninterrupted run's (velocities, mass scaling, cohesive links, crack faces in contact)."""
    scene = compax_run.scene("verification/brittle_impact.yaml")
    options = ["-load_t_end", 1.6e-6, "-checkpoint_every", 500]

    def far_enough(out):
        # The checkpoint at step 9500 or later comes after the first failure; the end is ~13500.
        return lambda: int((last_row(out) or {"step": 0})["step"]) >= 10000
    step, _, s = restart_matches(scene, tmp_path, options, far_enough)
    assert step >= 9500 and s["checkpoints"] >= 20
    history = {int(r["step"]): r for r in csv.DictReader(open(tmp_path / "uninterrupted" / "history.csv"))}
    at = max(k for k in history if k <= step)
    assert float(history[at]["failed_links"]) > 0, history[at]
