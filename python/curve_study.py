#!/usr/bin/env python3
"""Mesh-sensitivity study of a force curve: run compax at several resolutions, plot the curves of
one rigid body together and tabulate each curve's maximum deviation from the finest (last) one.

  curve_study.py --scene inputs/verification/plastic_disc_soft.yaml --h-surface 0.02,0.01,0.005 --out out/study
  curve_study.py --scenes a.yaml b.yaml c.yaml --labels "coarse,fine,very fine" --out out/case1

The deviation is max over the travel of |F - F_ref| / max|F_ref|, with F interpolated on the
reference run's travel values. Outputs in --out: one directory per run, curves.png, deviation.csv.
Runs already completed in --out (summary.json present with status completed) are not repeated.
"""
import argparse
import csv
import json
import os
import pathlib
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import compax_io  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]


def run_case(exe, scene, options, outdir):
    outdir = pathlib.Path(outdir)
    summary = outdir / "summary.json"
    if summary.is_file():
        with open(summary) as f:
            if json.load(f).get("status") == "completed":
                return
    cmd = [str(exe), "-options_file_yaml", str(scene), "-output_dir", str(outdir)] + options
    print("running:", " ".join(cmd), flush=True)
    proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        sys.exit(f"curve_study.py: error: {' '.join(cmd)} failed: {proc.stderr.strip()}")


def curve(outdir, body):
    h = compax_io.read_history(pathlib.Path(outdir) / "history.csv")
    travel = np.hypot(h[f"{body}_ux"], h[f"{body}_uy"])
    force = np.hypot(h[f"{body}_fx"], h[f"{body}_fy"])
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
    ap.add_argument("options", nargs=argparse.REMAINDER, help="extra compax options after --")
    a = ap.parse_args(argv)
    extra = [o for o in a.options if o != "--"]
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
    curves = []
    for i, (s, opts, label) in enumerate(cases):
        d = out / f"run{i}"
        run_case(a.exe, s, opts + extra, d)
        curves.append(curve(d, a.body))
    ref = curves[-1]
    rows = []
    for (s, opts, label), c, i in zip(cases, curves, range(len(cases))):
        summ = json.load(open(out / f"run{i}" / "summary.json"))
        rows.append({"label": label, "scene": s, "options": " ".join(opts + extra),
                     "deviation_from_finest": deviation(ref, c), "wall_time": summ["wall_time"],
                     "steps": summ["steps"], "newton_iterations": summ["newton_iterations"],
                     "dofs": summ["dofs"], "final_travel": float(c[0][-1])})
    with open(out / "deviation.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    for (_, _, label), (u, fz) in zip(cases, curves):
        ax.plot(u, fz, label=label)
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
        print(f"{r['label']:>24}: deviation {100 * r['deviation_from_finest']:.2f}%  "
              f"{r['wall_time']:.1f} s  {r['steps']} steps")
    return rows


if __name__ == "__main__":
    main()
