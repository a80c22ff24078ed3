#!/usr/bin/env python3
"""Mesh-sensitivity study of a force curve: run compax at several resolutions, plot the curves of
one rigid body together and tabulate each curve's maximum deviation from the finest (last) one.

  curve_study.py --scene inputs/verification/plastic_disc_soft.yaml --h-surface 0.02,0.01,0.005 --out out/study
  curve_study.py --scenes a.yaml b.yaml c.yaml --labels "coarse,fine,very fine" --out out/case1

The deviation is max over the travel of |F - F_ref| / max|F_ref|, with F interpolated on the
reference run's travel values. It is given twice: over all rows (`deviation_from_finest`) and
over the quasi-static rows only (`deviation_quasi_static`): the rows of a hybrid run's explicit
stages carry the inertia of a mechanism snapping through (the force oscillates about the
quasi-static curve), while the paper's curves are quasi-static. A run with no quasi-static row
(-solver_mode explicit) is compared through all its rows in both. Outputs in --out: one directory
per run, curves.png, deviation.csv. Runs already completed in --out with the same options (summary.json
status completed and the same options hash: compax_runs.py) are not repeated; --jobs runs several at once (longest first).
"""
import argparse
import csv
import json
import os
import pathlib
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import compax_io  # noqa: E402
import compax_runs  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]


def run_case(exe, scene, options, outdir):
    """One compax run into outdir, unless a completed run of the same options is there
    (compax_runs.py)."""
    outdir = pathlib.Path(outdir)
    if compax_runs.reusable(exe, scene, options, outdir):
        return
    # An interrupted run of these options continues from its checkpoint (compax_runs.py).
    cmd = [str(exe), "-options_file_yaml", str(scene), "-output_dir", str(outdir)] + options + \
        compax_runs.resume_options(exe, scene, options, outdir)
    print("running:", " ".join(cmd), flush=True)
    proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        sys.exit(f"curve_study.py: error: {' '.join(cmd)} failed: {proc.stderr.strip()}")


def curve(outdir, body, quasi_static=False):
    """(travel, force) of one rigid body from the start; quasi_static: without explicit-stage rows
    (unless every row is explicit)."""
    h = compax_io.read_history(pathlib.Path(outdir) / "history.csv")
    travel = np.hypot(h[f"{body}_ux"], h[f"{body}_uy"])
    force = np.hypot(h[f"{body}_fx"], h[f"{body}_fy"])
    if quasi_static and "stage" in h:
        keep = h["stage"] != "explicit"
        if keep.any():
            travel, force = travel[keep], force[keep]
    return np.concatenate([[0.0], travel]), np.concatenate([[0.0], force])


def deviation(ref, other):
    """Max |F_other - F_ref| over the part of the reference travel both runs reached, relative to max F_ref."""
    (ur, fr), (uo, fo) = ref, other
    mask = ur <= uo.max()
    return float(np.max(np.abs(np.interp(ur[mask], uo, fo) - fr[mask])) / np.max(np.abs(fr)))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", help="one scene, run at each --h-surface")
    ap.add_argument("--h-surface", help="comma-separated surface element sizes (mm), coarse to fine")
    ap.add_argument("--scenes", nargs="+", help="several scenes, coarse to fine")
    ap.add_argument("--labels", help="comma-separated labels of the runs")
    ap.add_argument("--body", default="top", help="rigid body whose force is compared (default top)")
    ap.add_argument("--out", required=True, help="output directory")
    ap.add_argument("--exe", default=str(ROOT / "build" / "compax"), help="compax executable")
    ap.add_argument("--title", default="", help="plot title")
    ap.add_argument("--jobs", type=int, default=1, help="runs at once (default 1; each uses one core)")
    ap.add_argument("options", nargs=argparse.REMAINDER, help="extra compax options after --")
    a = ap.parse_args(argv)
    extra = [o for o in a.options if o != "--"]
    if a.jobs < 1:
        ap.error(f"--jobs must be at least 1, got {a.jobs}")
    if bool(a.scene) == bool(a.scenes):
        ap.error("give either --scene with --h-surface, or --scenes")
    if a.scene:
        if not a.h_surface:
            ap.error("--scene needs --h-surface")
        levels = [float(v) for v in a.h_surface.split(",")]
        cases = [(a.scene, ["-mesh_h_surface", str(h)], f"h_surface {h:g}") for h in levels]
    else:
        cases = [(s, [], pathlib.Path(s).stem) for s in a.scenes]
    if a.labels:
        labels = a.labels.split(",")
        if len(labels) != len(cases):
            ap.error(f"--labels has {len(labels)} entries for {len(cases)} runs")
        cases = [(s, o, l) for (s, o, _), l in zip(cases, labels)]
    for s, _, _ in cases:
        if not pathlib.Path(s).is_file():
            sys.exit(f"curve_study.py: error: scene file '{s}' does not exist")
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    # Finest (last) first: with several jobs the longest run starts at once.
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        done = [pool.submit(run_case, a.exe, s, opts + extra, out / f"run{i}")
                for i, (s, opts, _) in reversed(list(enumerate(cases)))]
        for d in done:
            d.result()
    curves = [curve(out / f"run{i}", a.body) for i in range(len(cases))]
    static = [curve(out / f"run{i}", a.body, quasi_static=True) for i in range(len(cases))]
    rows = []
    for (s, opts, label), c, q, i in zip(cases, curves, static, range(len(cases))):
        summ = json.load(open(out / f"run{i}" / "summary.json"))
        rows.append({"label": label, "scene": s, "options": " ".join(opts + extra),
                     "deviation_from_finest": deviation(curves[-1], c),
                     "deviation_quasi_static": deviation(static[-1], q), "wall_time": summ["wall_time"],
                     "steps": summ["steps"], "explicit_steps": summ.get("explicit_steps", 0),
                     "newton_iterations": summ["newton_iterations"], "dofs": summ["dofs"],
                     "final_travel": float(c[0][-1])})
    with open(out / "deviation.csv.tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    os.replace(out / "deviation.csv.tmp", out / "deviation.csv")
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    # Quasi-static rows as the curve, all rows (explicit stages included) faint beneath it.
    for (_, _, label), (u, fz), (us, fs) in zip(cases, curves, static):
        line, = ax.plot(us, fs, label=label)
        if len(us) != len(u):
            ax.plot(u, fz, color=line.get_color(), alpha=0.3, lw=0.6)
    ax.set_xlabel(f"{a.body} travel [mm]")
    ax.set_ylabel(f"{a.body} force [N/mm]")
    ax.set_title(a.title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    tmp = out / "curves.png.tmp.png"
    fig.savefig(tmp, dpi=140)
    os.replace(tmp, out / "curves.png")
    for r in rows:
        print(f"{r['label']:>24}: deviation {100 * r['deviation_from_finest']:.2f}% "
              f"(quasi-static rows {100 * r['deviation_quasi_static']:.2f}%)  "
              f"{r['wall_time']:.1f} s  {r['steps']} steps")
    return rows


if __name__ == "__main__":
    main()
