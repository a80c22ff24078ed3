#!/usr/bin/env python3
"""The paper's ductile case studies (Ransing, Lewis & Gethin 2004), end to end.

  case_study.py case1 [--out out/case1] [--jobs N] [-- compax options]
      runs inputs/case1_mesh_{very_coarse,coarse,fine,very_fine}.yaml, writes curves.png (the four
      punch-force curves, the paper's Fig. 4) and deviation.csv (each curve's maximum deviation
      from the very fine one, over all rows and over the quasi-static rows, with wall time, steps
      and how far each run got), and one deformed-shape picture per mesh (eps_<level>.png, the
      paper's Fig. 3). --jobs 2 runs two meshes at once, the very fine one first.
  case_study.py case2 [--out out/case2] [-- compax options]
      runs inputs/case2_soft.yaml and inputs/case2_hard_soft.yaml, writes curves.png (both
      punch-force curves, the paper's Fig. 8) and eps_hard_soft.png (the mixture's deformed shape
      coloured by equivalent plastic strain, the paper's Fig. 7).

  case_study.py case1 --beyond 0.99 [--beyond-wall-time 1800] [--beyond-only very_coarse,coarse]
      also runs every mesh on past 0.92, to the given density or until the run stops (elements
      too distorted for Newton and the explicit stage, or the wall-time limit), and writes
      beyond.csv: the density each mesh reached and why it stopped (rows of earlier calls with
      other --beyond-only sets are kept).

Options after -- go to every compax run (e.g. -- -mesh_h_surface 0.05 for a quick look).
Completed runs in --out are reused (runs past 0.92: any run with a summary); delete a run's
directory to repeat it.
"""
import argparse
import csv
import json
import os
import pathlib
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import compax_io  # noqa: E402
import compax_runs  # noqa: E402
import curve_study  # noqa: E402
import plot_fields  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
CASES = {
    "case1": [("very_coarse", "case1_mesh_very_coarse.yaml"), ("coarse", "case1_mesh_coarse.yaml"),
              ("fine", "case1_mesh_fine.yaml"), ("very_fine", "case1_mesh_very_fine.yaml")],
    "case2": [("soft", "case2_soft.yaml"), ("hard_soft", "case2_hard_soft.yaml")],
}
TITLES = {"case1": "Case 1: mesh sensitivity (hard/soft mixture)",
          "case2": "Case 2: hard/soft mixture against pure soft"}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", choices=sorted(CASES), help="which study")
    ap.add_argument("--out", help="output directory (default out/<case>)")
    ap.add_argument("--exe", default=str(ROOT / "build" / "compax"), help="compax executable")
    ap.add_argument("--jobs", type=int, default=1, help="runs at once (default 1; each uses one core)")
    ap.add_argument("--beyond", type=float, help="also run every scene on to this relative density (beyond.csv)")
    ap.add_argument("--beyond-wall-time", type=float, default=1800.0,
                    help="wall-time limit (s) of each run past the scene's density (default 1800)")
    ap.add_argument("--beyond-only", help="comma-separated labels of the runs past the density (default all)")
    argv = sys.argv[1:] if argv is None else list(argv)
    # Everything after "--" goes to compax (an argparse remainder after the positional case would
    # also swallow --out and --exe).
    cut = argv.index("--") if "--" in argv else len(argv)
    a = ap.parse_args(argv[:cut])
    a.options = argv[cut:]
    out = pathlib.Path(a.out or ROOT / "out" / a.case)
    runs = CASES[a.case]
    if a.jobs < 1:
        ap.error(f"--jobs must be at least 1, got {a.jobs}")
    if a.beyond_only:
        unknown = sorted(set(a.beyond_only.split(",")) - {label for label, _ in runs})
        if unknown:
            ap.error(f"--beyond-only: unknown label(s) {', '.join(unknown)} (labels: "
                     f"{', '.join(label for label, _ in runs)})")
    args = ["--scenes"] + [str(ROOT / "inputs" / f) for _, f in runs]
    args += ["--labels", ",".join(label for label, _ in runs), "--body", "punch", "--out", str(out),
             "--exe", a.exe, "--title", TITLES[a.case], "--jobs", str(a.jobs)] + a.options
    rows = curve_study.main(args)
    # The deformed shapes at the end of each run (case 2: the mixture only, as Fig. 7).
    first = 0 if a.case == "case1" else len(runs) - 1
    for i in range(first, len(runs)):
        label = runs[i][0]
        if plot_fields.main([str(out / f"run{i}"), "--field", "equivalent_plastic_strain",
                             "--out", str(out / f"eps_{label}.png")]) != 0:
            sys.exit(f"case_study.py: error: could not draw the deformed shape of {label}")
    if a.beyond is not None:
        beyond(a, out, runs)
    return rows


def run_beyond(a, scene, outdir):
    """One run past the scene's stop density (reused when a run of the same options finished in
    outdir: compax_runs.py); a run that stops on an error is an outcome here."""
    options = ["-stop_relative_density", str(a.beyond), "-load_max_wall_time", str(a.beyond_wall_time)] + \
        [o for o in a.options if o != "--"]
    if not compax_runs.reusable(a.exe, scene, options, outdir, ("completed", "stopped")):
        # An interrupted run of these options continues from its checkpoint (compax_runs.py).
        cmd = [a.exe, "-options_file_yaml", str(scene), "-output_dir", str(outdir)] + options + \
            compax_runs.resume_options(a.exe, scene, options, outdir)
        print("running:", " ".join(cmd), flush=True)
        proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if not (outdir / "summary.json").is_file():
            sys.exit(f"case_study.py: error: {' '.join(cmd)} wrote no summary: {proc.stderr.strip()}")
    with open(outdir / "summary.json") as f:
        summ = json.load(f)
    h = compax_io.read_history(outdir / "history.csv")
    return {"relative_density": float(h["relative_density"][-1]), "status": summ["status"],
            "stop_reason": summ["stop_reason"], "wall_time": summ["wall_time"], "steps": summ["steps"]}


def beyond(a, out, runs):
    """How far past the scene's density each mesh runs: beyond.csv."""
    if a.beyond_only:
        runs = [r for r in runs if r[0] in a.beyond_only.split(",")]
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        jobs = [pool.submit(run_beyond, a, ROOT / "inputs" / f, out / "beyond" / label)
                for label, f in reversed(runs)]
        results = [j.result() for j in reversed(jobs)]
    rows = {label: dict(label=label, target=a.beyond, **r) for (label, _), r in zip(runs, results)}
    # Rows of earlier calls (other --beyond-only sets) are kept, in the study's order.
    if (out / "beyond.csv").is_file():
        with open(out / "beyond.csv", newline="") as f:
            for r in csv.DictReader(f):
                rows.setdefault(r["label"], r)
    rows = [rows[label] for label, _ in CASES[a.case] if label in rows]
    tmp = out / "beyond.csv.tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, out / "beyond.csv")
    for r in rows:
        print(f"{r['label']:>12}: density {float(r['relative_density']):.4f} ({r['status']}: {r['stop_reason']})")


if __name__ == "__main__":
    main()
