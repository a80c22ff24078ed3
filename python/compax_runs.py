"""Whether a study may reuse a run it finds in its output directory (issue 27, item 4).

A run is reused only when its summary.json says it finished with one of the accepted statuses and
records the hash of the same effective options: compax's own hash of the options database as the
run started (scene, materials table and command line; `compax ... -options_hash` prints it). An
interrupted run, a run of an older scene file, or one with other options is run again; an
interrupted run with a checkpoint of the same options continues from it (`resume_options`).
"""
import json
import pathlib
import subprocess


def options_hash(exe, scene, options):
    """compax's hash of the effective options of `compax -options_file_yaml scene options`."""
    cmd = [str(exe), "-options_file_yaml", str(scene), *[str(o) for o in options], "-options_hash"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        lines = proc.stderr.strip().splitlines()
        raise RuntimeError(lines[-1] if lines else f"{' '.join(cmd)} exited with status {proc.returncode}")
    return proc.stdout.strip()


def reusable(exe, scene, options, outdir, statuses=("completed",)):
    """True when outdir holds a run of these options that ended with one of `statuses`."""
    summary = pathlib.Path(outdir) / "summary.json"
    try:
        s = json.loads(summary.read_text())
    except (OSError, ValueError):
        return False
    return s.get("status") in statuses and s.get("options_hash") == options_hash(exe, scene, options)


def resume_options(exe, scene, options, outdir):
    """["-restart", outdir] when outdir holds an unfinished run (no summary, or not completed) whose
    checkpoint.h5 was written with these options (its run.options_hash), so the study continues it
    (compax -restart) instead of starting over; [] otherwise."""
    outdir = pathlib.Path(outdir)
    checkpoint = outdir / "checkpoint.h5"
    if not checkpoint.is_file():
        return []
    try:
        if json.loads((outdir / "summary.json").read_text()).get("status") == "completed":
            return []
    except (OSError, ValueError):
        pass
    try:
        import h5py
        with h5py.File(checkpoint, "r") as f:
            written = bytes(f["run.options_hash"][()]).decode()
    except (OSError, KeyError, ImportError):
        return []
    return ["-restart", str(outdir)] if written == options_hash(exe, scene, options) else []
