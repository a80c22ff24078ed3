"""Runs that survive interruption, and outputs that belong to their run (issue 27, items 1 and
4): requirement "on SIGTERM or SIGINT a run finishes its step, writes every output (history,
fields readable by meshio, summary.json with status interrupted and the signal) and exits with
128 + the signal; a rerun removes the outputs of an earlier run before its first step; summary.json
records a hash of the effective options, which -options_hash prints"."""
import json
import re
import signal
import subprocess
import time

import meshio
import pytest

import compax_run

HERTZ = compax_run.scene("verification/hertz_disc.yaml")
BOUNCING = compax_run.scene("verification/bouncing_disc.yaml")
# The Hertz disc in at least 1000 implicit steps (about 20 s), the bouncing disc in about 27000
# explicit ones (about 10 s): both are signalled long before their end.
CASES = {"implicit": (HERTZ, ["-load_dt_max", "1e-3"]), "explicit": (BOUNCING, [])}


def start(scene, out, *options):
    cmd = [str(compax_run.EXE), "-options_file_yaml", scene, "-output_dir", str(out), *options]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for_rows(proc, out, rows, timeout=120):
    """Waits until history.csv has at least `rows` data rows (the run is then inside its loop)."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        assert proc.poll() is None, "the run ended before it could be signalled"
        try:
            if len((out / "history.csv").read_text().splitlines()) > rows:
                return
        except FileNotFoundError:
            pass
        time.sleep(0.05)
    proc.kill()
    raise AssertionError("no history rows in time")


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
@pytest.mark.parametrize("case", list(CASES))
def test_signal_ends_the_run_cleanly(tmp_path, case, sig):
    """Signalled inside its loop, the run exits with 128 + the signal (143, 130); summary.json says
    interrupted, names the signal and counts the rows history.csv has; fields.xdmf reads with
    meshio up to the last row's time; no temporary file is left."""
    scene, options = CASES[case]
    proc = start(scene, tmp_path, *options)
    wait_for_rows(proc, tmp_path, 3)
    proc.send_signal(sig)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 128 + sig, stderr
    name = signal.Signals(sig).name
    s = compax_run.summary(tmp_path)
    assert s["status"] == "interrupted" and s["signal"] == name
    # A Newton solve in progress is abandoned (named); an explicit run stops at its sub-step.
    assert re.fullmatch(rf"interrupted: {name} at t = \S+(, the load step to t = \S+ abandoned)?",
                        s["stop_reason"]), s["stop_reason"]
    assert f"compax: {s['stop_reason']}, every output written" in stdout
    h = compax_run.history(tmp_path)
    assert len(h["step"]) == s["rows"] >= 3
    assert h["time"][-1] < (1.0 if case == "implicit" else 3.5e-5)
    with meshio.xdmf.TimeSeriesReader(tmp_path / "fields.xdmf") as r:
        r.read_points_cells()
        t, data, _ = r.read_data(r.num_steps - 1)
    assert t == pytest.approx(h["time"][-1], rel=1e-12)
    assert "displacement" in data
    assert not list(tmp_path.glob("*.tmp"))


def test_rerun_removes_the_earlier_runs_outputs(tmp_path):
    """Outputs an earlier run left (a summary of 120 steps, plots, an interrupted run's fields.h5.tmp,
    its field data) are gone once the new run is in its loop, before it writes a summary of its own:
    killed then (kill -9), the directory holds only the new run's files."""
    (tmp_path / "fields.d").mkdir()
    for name in ("summary.json", "force_displacement.png", "von_mises.png", "fields.h5.tmp", "history.csv",
                 "fields.d/step_999.h5"):
        (tmp_path / name).write_text("from an earlier run\n")
    proc = start(HERTZ, tmp_path, "-load_dt_max", "1e-3")
    wait_for_rows(proc, tmp_path, 3)
    proc.kill()
    proc.communicate(timeout=60)
    names = {p.name for p in tmp_path.iterdir()}
    assert not names & {"summary.json", "force_displacement.png", "von_mises.png"}, names
    assert "from an earlier run" not in (tmp_path / "history.csv").read_text()
    assert not (tmp_path / "fields.d" / "step_999.h5").exists()
    assert (tmp_path / "packing.csv").is_file()


def check_readable(out):
    """Every file under its final name reads completely: the CSV files row by row (each row as long
    as the header), summary.json if there is one, and the field series through meshio (each step's
    displacement, at increasing times) and through fields.h5's links with h5py. Returns the number of
    field steps."""
    import csv
    import h5py
    for name in ("history.csv", "packing.csv"):
        if (out / name).exists():
            rows = list(csv.reader((out / name).open()))
            assert rows and all(len(r) == len(rows[0]) for r in rows), name
    if (out / "summary.json").exists():
        json.loads((out / "summary.json").read_text())
    if not (out / "fields.xdmf").exists():
        return 0
    with meshio.xdmf.TimeSeriesReader(out / "fields.xdmf") as r:
        points, _ = r.read_points_cells()
        times = []
        for k in range(r.num_steps):
            t, data, _ = r.read_data(k)
            assert data["displacement"].shape[0] == points.shape[0]
            times.append(t)
    assert times == sorted(times)
    with h5py.File(out / "fields.h5", "r") as f:
        assert len(f["steps"]) >= len(times)
        for k in f["steps"]:
            assert f[f"steps/{k}/point/displacement"][()].shape[0] == points.shape[0]
    return len(times)


def test_kill9_at_any_moment_leaves_every_file_readable(tmp_path):
    """Requirement (issue 27, item 2): a run killed with -9 at any moment leaves every file under its
    final name readable, and fields.h5 holds every step the XDMF file lists. Three moments drawn at
    random (a fixed seed, so a failure can be replayed) over the first seconds of a run that writes
    fields at every step (each kill lands in a write with a probability of about the output's share
    of the run time)."""
    import random
    rng = random.Random(27)
    for i in range(3):
        out = tmp_path / f"kill{i}"
        proc = start(HERTZ, out, "-load_dt_max", "1e-3", "-output_fields_every", "1")
        wait_for_rows(proc, out, 1)
        time.sleep(rng.uniform(0.0, 4.0))
        proc.kill()
        proc.communicate(timeout=60)
        assert check_readable(out) >= 1


def options_hash(*options):
    proc = subprocess.run([str(compax_run.EXE), *options, "-options_hash"], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout.strip()


def test_options_hash_identifies_the_problem(tmp_path):
    """-options_hash prints 16 hex digits, the options_hash of the run's summary.json; the output
    directory and the order of the command-line options do not change it, any option's value
    does. (An option given before the scene file is a different problem: the file's value wins.)"""
    base = ["-options_file_yaml", HERTZ, "-mesh_h_surface", "0.01", "-mesh_h_interior", "0.05"]
    h = options_hash(*base)
    assert re.fullmatch(r"[0-9a-f]{16}", h)
    compax_run.run(HERTZ, tmp_path, *base[2:])
    assert compax_run.summary(tmp_path)["options_hash"] == h
    assert options_hash("-options_file_yaml", HERTZ, "-mesh_h_interior", "0.05", "-mesh_h_surface", "0.01",
                        "-output_dir", str(tmp_path / "elsewhere")) == h
    assert options_hash("-mesh_h_interior", "0.05", "-options_file_yaml", HERTZ, "-mesh_h_surface", "0.01") != h
    assert options_hash(*base, "-contact_penalty", "2") != h
    assert options_hash("-options_file_yaml", HERTZ, "-mesh_h_surface", "0.02", "-mesh_h_interior", "0.05") != h


def test_studies_reuse_only_finished_runs_of_the_same_options(tmp_path):
    """python/compax_runs.reusable, which the study scripts ask before skipping a run: true for a
    completed run of the same options, false for other options, an edited scene file, an
    interrupted run, or no summary."""
    import sys
    sys.path.insert(0, str(compax_run.SOURCE_DIR / "python"))
    import compax_runs
    scene = tmp_path / "hertz.yaml"
    scene.write_text(open(HERTZ).read())
    opts = ["-mesh_h_surface", "0.02", "-mesh_h_interior", "0.05", "-mesh_order", "1"]
    out = tmp_path / "run"
    assert not compax_runs.reusable(compax_run.EXE, scene, opts, out)
    compax_run.run(str(scene), out, *opts)
    assert compax_runs.reusable(compax_run.EXE, scene, opts, out)
    assert not compax_runs.reusable(compax_run.EXE, scene, opts + ["-contact_penalty", "2"], out)
    s = json.loads((out / "summary.json").read_text())
    (out / "summary.json").write_text(json.dumps(dict(s, status="interrupted")))
    assert not compax_runs.reusable(compax_run.EXE, scene, opts, out)
    (out / "summary.json").write_text(json.dumps(s))
    scene.write_text(open(HERTZ).read().replace("mesh_order: 2", "mesh_order: 2\ncontact_penalty: 2"))
    assert not compax_runs.reusable(compax_run.EXE, scene, opts, out)
