#!/usr/bin/env python3
"""Work-precision study of case 1 fine (issue "Run time against error", item 1, third scene): run time
against the error of the punch-force curve, with the fastest settings that reach 1% and 5%.

Scene inputs/case1_mesh_fine.yaml: 8 hard + 8 soft ductile discs in the die, frictionless, hybrid,
to relative density 0.92. No closed form: the reference comes from three P2 meshes refined by 2
everywhere, h_surface / h_interior 0.04/0.16, 0.02/0.08 (the fine scene) and 0.01/0.04 (the very
fine scene). On a common travel grid their quasi-static curves give the observed order
p = log2(|F_1 - F_2|_max / |F_2 - F_3|_max) and the Richardson curve F_3 + (F_3 - F_2)/(2^p - 1).
Where p is outside [0.5, 4] (the levels are not in the asymptotic range: the mixture's
instabilities fall at slightly different travels on each mesh) the extrapolation would amplify that
scatter, and the reference is the finest curve itself; the notes say which was used.

The error of a run is max |F - F_ref| over its quasi-static rows (explicit-stage rows carry the
inertia of a mechanism snapping through) relative to the largest reference force. A run that stops
before density 0.92 is compared over the travel it reached and cannot be recommended.

Every run pins k = E (-contact_penalty 1), the fine scene's contact modulus when the study was
made: the "k 0.1 E" row is the study's recommendation, which the case-1 scenes now use.

The sweep: the reference levels, P1 at the two finer meshes, and around the fine scene one setting
at a time: the largest load step, the penalty, the halo, and the stage (implicit alone; explicit
throughout with the mass scaled to 2e-5 s, as case 2 runs), and Newton's relative tolerance (1e-6
against the formulation's 1e-9). Runs are kept in --out
(default out/work_precision_case1) and reused: delete a run's directory to time it again.
--only 2 and --only 0,1,3,... run parts of the sweep in two processes (the very fine level takes
most of the time); a call without --only then reports.

Writes bench/results/work_precision_case1.{csv,md} (section of docs/benchmarks.md) and
docs/work_precision_case1.png.
"""
import argparse
import json
import math
import pathlib
import sys

import numpy as np

import benchlib
import work_precision_lib as wpl

sys.path.insert(0, str(benchlib.ROOT / "python"))
import curve_study  # noqa: E402

SCENE = "case1_mesh_fine.yaml"
PLOT = benchlib.ROOT / "docs" / "work_precision_case1.png"
LEVELS = ((0.04, 0.16), (0.02, 0.08), (0.01, 0.04))
BASE = ["-contact_penalty", 1]  # the study's base contact modulus (see the module's docstring)


def mesh(order, hs, hi):
    return ["-mesh_order", order, "-mesh_h_surface", hs, "-mesh_h_interior", hi]


def cases():
    """(family, label, options) of every run, in a fixed order; the first three are the reference."""
    out = [("P2 h_surface", f"P2 h {hs}/{hi}", mesh(2, hs, hi)) for hs, hi in LEVELS]
    out += [("P1 h_surface", f"P1 h {hs}/{hi}", mesh(1, hs, hi)) for hs, hi in LEVELS[1:]]
    out += [("load step", "dt_max 0.01", ["-load_dt_max", 0.01]),
            ("penalty", "k 0.1 E", ["-contact_penalty", 0.1]),
            ("halo", "halo 0.3 h", ["-contact_halo", 0.3]),
            ("stage", "implicit", ["-solver_mode", "implicit"]),
            ("stage", "explicit 2e-5", ["-solver_mode", "explicit", "-explicit_mass_scaling_dt", 2e-5,
                                        "-explicit_mass_scaling_local", "true", "-explicit_output_every", 500]),
            ("Newton tolerance", "snes_rtol 1e-6", ["-snes_rtol", 1e-6])]
    return out


def run(outdir, opts):
    """benchlib.measure, or the stored measurement of a finished run in outdir."""
    stored = outdir / "measure.json"
    if stored.is_file() and (outdir / "summary.json").is_file():
        with open(stored) as f:
            m = json.load(f)
        with open(outdir / "summary.json") as f:
            m["summary"] = json.load(f)
        return m
    m = benchlib.measure(SCENE, BASE + list(opts), outdir=outdir, allow_failure=True)
    keep = {k: m[k] for k in ("wall", "cpu", "max_rss_mb", "error")}
    tmp = outdir / "measure.json.tmp"
    tmp.write_text(json.dumps(keep))
    tmp.replace(stored)
    return dict(keep, summary=m["summary"])


def richardson(curves):
    """Reference curve on the common travel grid, the observed order (None: not used) and the level
    differences, from the three levels' quasi-static (travel, force) curves."""
    top = min(u.max() for u, _ in curves)
    grid = np.linspace(0.0, top, 201)[1:]
    f1, f2, f3 = (np.interp(grid, u, f) for u, f in curves)
    d12, d23 = np.max(np.abs(f1 - f2)), np.max(np.abs(f2 - f3))
    p = math.log2(d12 / d23) if d23 > 0 else float("inf")
    if 0.5 <= p <= 4.0:
        return (grid, f3 + (f3 - f2) / (2.0 ** p - 1.0)), p, d12, d23
    return (grid, f3), p, d12, d23


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=str(benchlib.ROOT / "out" / "work_precision_case1"), help="run directories")
    ap.add_argument("--only", help="comma-separated case indices to run now, without the report (to run the "
                    "long reference level beside the others: a later call without --only reuses them)")
    a = ap.parse_args(argv)
    only = [int(i) for i in a.only.split(",")] if a.only else None
    runs = []
    for i, (family, label, opts) in enumerate(cases()):
        if only is not None and i not in only:
            continue
        outdir = pathlib.Path(a.out) / f"run{i}"
        outdir.mkdir(parents=True, exist_ok=True)
        m = run(outdir, opts)
        runs.append((family, label, m, curve_study.curve(outdir, "punch", quasi_static=True)))
        print(label, f"{m['wall']:.0f} s", m["summary"]["status"], flush=True)
    if only is not None:
        return
    ref, p, d12, d23 = richardson([r[3] for r in runs[:3]])
    extrapolated = 0.5 <= p <= 4.0
    scale = np.max(np.abs(ref[1]))
    rows = []
    for family, label, m, c in runs:
        s = m["summary"]
        reach = float(c[0].max())
        mask = ref[0] <= reach
        err = float(np.max(np.abs(np.interp(ref[0][mask], *c) - ref[1][mask])) / scale)
        done = s["status"] == "completed"
        rows.append({**wpl.record(family, label, m), "reached": reach, "err": err,
                     "error": err if done else float("inf"),
                     "status": s["status"] if not m["error"] else m["error"].replace("compax: error: ", "")})
    best = wpl.fastest(rows)
    wpl.plot(rows, PLOT, "Case 1 fine: run time against error", "max |F - F_ref| / max F_ref")
    cols = [("family", "varied", ""), ("case", "case", ""), ("dofs", "dofs", ""), ("steps", "steps", ""),
            ("explicit", "explicit steps", ""), ("switches", "stage switches", ""), ("newton", "Newton its", ""),
            ("linear", "linear its", ""), ("wall", "wall (s)", ".0f"), ("cpu", "CPU (s)", ".0f"),
            ("rss", "peak RSS (MB)", ".0f"), ("reached", "travel reached (mm)", ".3f"), ("err", "error", ".2%"),
            ("status", "status", "")]
    how = (f"the Richardson extrapolation with the observed order p = {p:.2f}" if extrapolated else
           f"the finest curve itself: the observed order p = {p:.2f} is outside [0.5, 4], so the three levels "
           "are not in the asymptotic range and an extrapolation would amplify their scatter")
    notes = f"""Runs on {benchlib.machine()}; parts of the sweep run with --only in two processes share the
machine, which costs each some speed. Reference: {how}. The level differences
are {d12 / scale:.2%} (0.04 against 0.02) and {d23 / scale:.2%} (0.02 against 0.01) of the largest
reference force, on 200 travel points up to {ref[0][-1]:.3f} mm, the travel all three reached on
their quasi-static rows. Error: the largest deviation of a run's quasi-static rows from the
reference, relative to its largest force. Rows other than the mesh grids vary one setting of the
fine scene (P2, 0.02/0.08, halo 0.1 h, hybrid, snes_rtol 1e-9) at k = E, the scene's modulus
when the study was made (it now uses the recommended 0.1 E). A run that stopped before density 0.92 is
compared over the travel it reached and is not recommended. Plot: `docs/work_precision_case1.png`.
Fastest settings of the sweep:

{chr(10).join(wpl.recommendations(best, ".0f"))}"""
    benchlib.write_study("work_precision_case1", "Work precision: case 1 fine (issue 8)", rows, cols, notes)


if __name__ == "__main__":
    main()
