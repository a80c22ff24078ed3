"""Helpers for integration tests: locate the compax executable and run scenes."""
import csv
import json
import os
import pathlib
import re
import shlex
import subprocess

SOURCE_DIR = pathlib.Path(os.environ.get("COMPAX_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXE = pathlib.Path(os.environ.get("COMPAX_EXE", SOURCE_DIR / "build" / "compax"))


def scene(relpath):
    return str(SOURCE_DIR / "inputs" / relpath)


def run(scene_file, outdir, *options, check=True, timeout=1800):
    """Run compax on a scene into outdir; returns the CompletedProcess (stdout/stderr as text)."""
    cmd = [str(EXE), "-options_file_yaml", scene_file, "-output_dir", str(outdir)] + [str(o) for o in options]
    # bench/mutations.py injects a deliberate error through the options, after the test's own.
    cmd += shlex.split(os.environ.get("COMPAX_MUTATION_OPTIONS", ""))
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if check and proc.returncode != 0:
        raise AssertionError(f"compax failed ({proc.returncode}): {' '.join(cmd)}\n{proc.stderr}\n{proc.stdout[-2000:]}")
    return proc


def newton_histories(stdout):
    """Residual norms of each accepted step's Newton iterations, from a run with -snes_monitor: a
    residual history belongs to an accepted step when the step's progress line follows it (the
    histories of attempts that were cut back are dropped)."""
    steps, cur = [], []
    for line in stdout.splitlines():
        m = re.match(r"\s*(\d+) SNES Function norm ([0-9.eE+-]+)", line)
        if m:
            if int(m.group(1)) == 0:
                cur = []
            cur.append(float(m.group(2)))
        elif line.startswith("step "):
            steps.append(cur)
    return steps


def history(outdir):
    with open(pathlib.Path(outdir) / "history.csv") as f:
        rows = list(csv.DictReader(f))
    # Every column is numeric except `stage` (implicit/explicit), kept as text.
    return {k: [r[k] if k == "stage" else float(r[k]) for r in rows] for k in rows[0].keys()}


def summary(outdir):
    with open(pathlib.Path(outdir) / "summary.json") as f:
        return json.load(f)


def platen_imbalance(h, top, bottom, tol, axes, lateral_free=True):
    """Worst |F_top + F_bottom| / tol over the steps and axes (tol per step), asserting it is at most 1;
    with lateral_free the top body's force along every axis but the last must be within tol too
    (frictionless platens carry no lateral force)."""
    import numpy as np
    worst = 0.0
    for c in axes:
        ft, fb = np.asarray(h[f"{top}_f{c}"]), np.asarray(h[f"{bottom}_f{c}"])
        worst = max(worst, float(np.max(np.abs(ft + fb) / tol)))
        assert np.all(np.abs(ft + fb) <= tol), c
        if lateral_free and c != axes[-1]:
            assert np.all(np.abs(ft) <= tol), c
    return worst
