#!/usr/bin/env python3
"""Work-precision study of the soft plastic disc (issue "Run time against error", item 1, second
scene): run time against the error of the whole force curve, with the fastest settings that reach
1% and 5%.

Scene inputs/verification/plastic_disc_soft.yaml (a soft ductile disc, J2 with linear hardening at
finite strain, pressed between rigid platens to 30% of D). There is no closed form, so the reference
is a Richardson extrapolation of the P2 curves at h_surface 0.02, 0.01 and 0.005 mm: on a common
travel grid, F_ref = F_3 + (F_3 - F_2)/(2^p - 1), with the observed order
p = log2(|F_1 - F_2|_max / |F_2 - F_3|_max) (stated in the notes). The error of a run is
max |F - F_ref| / max F_ref over the grid.

The sweep: h_surface at orders 1 and 2, and around the scene's settings (P2, h_surface 0.01),
one at a time, the largest load step, the contact penalty, the halo and the solution stage.

Writes bench/results/work_precision_plastic.{csv,md} (section of docs/benchmarks.md) and
docs/work_precision_plastic.png.
"""
import math
import sys

import numpy as np

import benchlib
import work_precision_lib as wpl

sys.path.insert(0, str(benchlib.ROOT / "python"))
import curve_study  # noqa: E402

SCENE = "verification/plastic_disc_soft.yaml"
PLOT = benchlib.ROOT / "docs" / "work_precision_plastic.png"
LEVELS = (0.02, 0.01, 0.005)
GRID = np.linspace(0.0, 0.15, 61)[1:]  # platen travel (mm); the scene's end is 0.15


def cases():
    """(family, label, options) of every run, in a fixed order; the first three are the reference."""
    out = [("P2 h_surface", f"P2 h {h}", ["-mesh_order", 2, "-mesh_h_surface", h]) for h in LEVELS]
    out += [("P1 h_surface", f"P1 h {h}", ["-mesh_order", 1, "-mesh_h_surface", h]) for h in LEVELS]
    out += [("load step", "dt_max 0.001", ["-load_dt_max", 0.001]),
            ("penalty", "k 0.1 E", ["-contact_penalty", 0.1]),
            ("penalty", "k 10 E", ["-contact_penalty", 10]),
            ("halo", "halo 0.03 h", ["-contact_halo", 0.03]),
            ("halo", "halo 0.3 h", ["-contact_halo", 0.3]),
            ("stage", "implicit", ["-solver_mode", "implicit"])]
    return out


def on_grid(outdir):
    u, f = curve_study.curve(outdir, "top")
    if u.max() < GRID[-1] * (1 - 1e-9):
        raise RuntimeError(f"{outdir}: the run ended at travel {u.max():.4g} mm, before {GRID[-1]}")
    return np.interp(GRID, u, f)


def richardson(f1, f2, f3):
    """Extrapolated curve, the observed order and the two level differences (max norms) from three
    curves at h, h/2, h/4."""
    d12, d23 = np.max(np.abs(f1 - f2)), np.max(np.abs(f2 - f3))
    p = math.log2(d12 / d23)
    return f3 + (f3 - f2) / (2.0 ** p - 1.0), p, d12, d23


def main():
    runs = []
    for family, label, opts in cases():
        m = benchlib.measure(SCENE, opts)
        runs.append((family, label, m, on_grid(m["outdir"])))
        print(label, f"{m['wall']:.1f} s", flush=True)
    ref, p, d12, d23 = richardson(*(r[3] for r in runs[:3]))
    scale = np.max(np.abs(ref))
    rows = []
    for family, label, m, f in runs:
        rows.append({**wpl.record(family, label, m), "final": float(f[-1]),
                     "error": float(np.max(np.abs(f - ref)) / scale)})
    best = wpl.fastest(rows)
    wpl.plot(rows, PLOT, "Soft plastic disc: run time against error", "max |F - F_ref| / max F_ref")

    cols = [("family", "varied", ""), ("case", "case", ""), ("dofs", "dofs", ""), ("steps", "steps", ""),
            ("newton", "Newton its", ""), ("cutbacks", "cut-backs", ""), ("wall", "wall (s)", ".1f"),
            ("cpu", "CPU (s)", ".1f"), ("rss", "peak RSS (MB)", ".0f"), ("final", "force at 0.15 mm (N/mm)", ".2f"),
            ("error", "error", ".2%")]
    p2 = [r["error"] for r in rows if not r["family"].startswith("P1")]
    lo, hi = min(p2), max(p2)
    rec = wpl.recommendations(best, ".1f")
    notes = f"""Runs one after another, alone on the machine. Reference: Richardson extrapolation of the three P2
curves (h_surface 0.02, 0.01, 0.005) on 60 travel points, with the observed order p = {p:.2f}
(from the largest differences between successive levels); its force at 0.15 mm is
{ref[-1]:.2f} N/mm. Error: the largest deviation from it over the curve, relative to its largest
force. Rows other than the h_surface grids vary one setting of the scene (P2, h_surface 0.01,
halo 0.1 h, k = E, hybrid). Plot: `docs/work_precision_plastic.png`. Fastest settings of the sweep:

{chr(10).join(rec)}

How far to trust the reference: P2 should converge at order 2 or more, and the observed order is
{p:.2f}. The level differences, {d12:.2f} N/mm (0.02 against 0.01) and {d23:.2f} N/mm (0.01 against
0.005), are {d12 / scale:.2%} and {d23 / scale:.2%} of the largest force, and they are largest at
different travels: the curves wiggle against each other rather than converge smoothly, so the
levels are not in the asymptotic range. The reference is then good to about the finest level's
difference ({d23 / scale:.1%}), and the study tells settings apart at the 1% level, not below:
every P2 setting lies within {lo:.2%} to {hi:.2%} of it."""
    benchlib.write_study("work_precision_plastic", "Work precision: soft plastic disc (issue 8)", rows, cols, notes)


if __name__ == "__main__":
    main()
