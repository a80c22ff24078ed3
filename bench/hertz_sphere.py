#!/usr/bin/env python3
"""The 3D Hertz sphere (issue "Three dimensions"): run time against error at three resolutions, the
direct against the iterative linear solver, and the 2D Hertz disc at the sphere's contact size for
a one-particle 3D/2D cost ratio (the two-particle one, the paper's, is bench/case4_spheres.py's).

Scene inputs/verification/hertz_sphere_3d.yaml (R = 0.25 mm, compressed pole to pole by 1% of D).
Error of a run: the largest of |F / (1.03 F_Hertz(d)) - 1| (force, against the finite-size-
corrected closed form, tests/integration/test_hertz_sphere.py) and |a / sqrt(R d) - 1| (contact
radius) over its steps from 0.5% to 1% of D compression. The direct solver runs only where its
factorizations take minutes, not hours (--direct-max-dofs).

Writes bench/results/hertz_sphere.{csv,md} (section of docs/benchmarks.md).
"""
import argparse
import math

import numpy as np

import benchlib

R, E, NU = 0.25, 2.0e5, 0.3
E_STAR = E / (1 - NU * NU)
SCENE = "verification/hertz_sphere_3d.yaml"
# (label, h_surface, h_pole, pole_radius): coarse, the scene, fine.
LEVELS = [("coarse", 0.06, 0.012, 0.04), ("scene", 0.04, 0.008, 0.04), ("fine", 0.03, 0.005, 0.05)]


def errors(h):
    travel = -np.asarray(h["top_uz"])
    d = 0.5 * (travel - np.asarray(h["top_penetration"]) - np.asarray(h["bottom_penetration"]))
    F = -np.asarray(h["top_fz"])
    a = np.sqrt(np.asarray(h["top_contact_area"]) / math.pi)
    later = d >= 0.5 * 0.0025
    FH = 4.0 / 3.0 * E_STAR * math.sqrt(R) * d[later] ** 1.5
    ef = np.max(np.abs(F[later] / (1.03 * FH) - 1.0))
    ea = np.max(np.abs(a[later] / np.sqrt(R * d[later]) - 1.0))
    return ef, ea, F[-1] / (4.0 / 3.0 * E_STAR * math.sqrt(R) * d[-1] ** 1.5)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--direct-max-dofs", type=int, default=60000, help="largest run given to the direct solver")
    a = ap.parse_args(argv)
    rows = []
    for label, hs, hp, pr in LEVELS:
        mesh = ["-mesh_h_surface", hs, "-mesh_h_pole", hp, "-mesh_pole_radius", pr]
        for solver in ("iterative", "direct"):
            m = None
            if solver == "direct" and rows and rows[-1]["dofs"] > a.direct_max_dofs:
                continue
            m = benchlib.measure(SCENE, mesh + ["-solver_linear", solver])
            s = m["summary"]
            ef, ea, ratio = errors(m["history"])
            rows.append({"case": f"3D {label} (h {hs}, pole {hp})", "solver": solver, "dofs": s["dofs"],
                         "steps": s["steps"], "newton": s["newton_iterations"], "linear": s["linear_iterations"],
                         "wall": m["wall"], "rss": m["max_rss_mb"], "ratio": ratio, "ef": ef, "ea": ea,
                         "error": max(ef, ea)})
            print(rows[-1], flush=True)
    # 2D: the Hertz disc with its surface at the sphere scene's contact size.
    m = benchlib.measure("verification/hertz_disc.yaml", ["-mesh_h_surface", 0.008])
    s = m["summary"]
    rows.append({"case": "2D disc (h 0.008)", "solver": "direct", "dofs": s["dofs"], "steps": s["steps"],
                 "newton": s["newton_iterations"], "linear": s["linear_iterations"], "wall": m["wall"],
                 "rss": m["max_rss_mb"], "ratio": float("nan"), "ef": float("nan"), "ea": float("nan"),
                 "error": float("nan")})
    scene3d = next(r for r in rows if r["case"].startswith("3D scene") and r["solver"] == "iterative")
    cols = [("case", "case", ""), ("solver", "linear solver", ""), ("dofs", "dofs", ""), ("steps", "steps", ""),
            ("newton", "Newton its", ""), ("linear", "linear its", ""), ("wall", "wall (s)", ".1f"),
            ("rss", "peak RSS (MB)", ".0f"), ("ratio", "F / F_Hertz at 1% D", ".4f"), ("ef", "force error", ".2%"),
            ("ea", "radius error", ".2%")]
    notes = f"""Runs one after another on {benchlib.machine()}. Errors over the steps from 0.5% to 1% of D
compression: force against 1.03 F_Hertz(d) (the finite-size correction of a converged FE solution,
../shared/reference/closed-forms.md), contact radius sqrt(A/pi) against sqrt(R d); d is half the
platen travel minus the two penalty penetrations. The 3D scene against the 2D disc at the same
contact element size (0.008 mm): {scene3d['wall'] / rows[-1]['wall']:.1f}x the wall time (one
particle each; the disc's surface is uniformly fine, the sphere's only at its poles)."""
    benchlib.write_study("hertz_sphere", "Hertz sphere in 3D (issue 9): resolution and linear solver", rows, cols,
                         notes)


if __name__ == "__main__":
    main()
