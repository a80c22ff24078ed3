#!/usr/bin/env python3
"""Case study 4 (issue "Three dimensions"): the soft and hard spheres between platens
(inputs/case4_spheres_3d.yaml) at four surface resolutions with the direct and the iterative linear
solver, and the 2D section of the same scene (inputs/case4_discs_2d.yaml) at the same resolutions:
run time against error, and the 3D/2D cost ratio at matched surface resolution (the paper: 20-30x).

Error of a run: the relative difference of its platen force curve from the finest run's,
(F_h(t) - F_ref(t)) / F_ref(t) on 81 equally spaced t in [0.2, 1] (both interpolated linearly;
before t = 0.2 the force is small and its relative error meaningless), in the RMS and the max
norm. The max norm does not fall monotonically at these resolutions: the curves carry steps of a
few per cent where rings of surface nodes come into contact with the platens, whose size is set
by the mesh, not its refinement; the RMS error (the L2 norm) falls with h. The
finest level's own error is estimated by Richardson extrapolation of the end forces of the three
finest levels (observed order from their differences). Every run also reports the hard sphere's
over the soft sphere's platen force at the end (-output_particle_forces).

Writes bench/results/case4_spheres.{csv,md} (section of docs/benchmarks.md).
"""
import argparse
import math

import numpy as np

import benchlib

SCENE_3D, SCENE_2D = "case4_spheres_3d.yaml", "case4_discs_2d.yaml"
LEVELS = [0.1, 0.08, 0.056, 0.04]  # h_surface (mm); h_interior 0.1 (the scene's) or h if larger


def mesh(h):
    return ["-mesh_h_surface", h, "-mesh_h_interior", max(0.1, h), "-output_particle_forces"]


def curve(hist, force):
    return np.asarray(hist["time"]), -np.asarray(hist[force])


def curve_errors(hist, ref, force):
    """(RMS, max) of the relative force-curve difference on t in [0.2, 1]."""
    tg = np.linspace(0.2, 1.0, 81)
    F, Fr = (np.interp(tg, *curve(h, force)) for h in (hist, ref))
    e = (F - Fr) / Fr
    return float(np.sqrt(np.mean(e * e))), float(np.max(np.abs(e)))


def row(case, solver, h, m, force):
    s, hist = m["summary"], m["history"]
    top = force.split("_")[0]
    axis = force[-1]
    soft, hard = -hist[f"{top}_p0_f{axis}"][-1], -hist[f"{top}_p1_f{axis}"][-1]
    done = s["status"] == "completed"
    stages = hist["stage"]
    return {"case": case, "solver": solver, "h": h, "dofs": s["dofs"], "steps": s["steps"],
            "newton": s["newton_iterations"], "wall": m["wall"], "rss": m["max_rss_mb"],
            "reached": hist["time"][-1], "stabilized": sum(st == "stabilized" for st in stages) / len(stages),
            "force": -hist[force][-1] if done else float("nan"), "hard_soft": hard / soft if done else float("nan"),
            "error": float("nan"), "error_max": float("nan"), "hist": hist, "done": done}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--iterative-max-h", type=float, default=0.05,
                    help="run the iterative solver only at h_surface above this (below, the direct one is "
                         "faster: see the notes)")
    ap.add_argument("--cap", type=float, default=300.0,
                    help="wall-time cap of a run (s; -load_max_wall_time): the issue's target is 5 minutes")
    a = ap.parse_args(argv)
    rows = []
    for h in LEVELS:
        for solver in ("direct", "iterative"):
            if solver == "iterative" and h < a.iterative_max_h:
                continue
            m = benchlib.measure(SCENE_3D, mesh(h) + ["-solver_linear", solver] +
                                 (["-load_max_wall_time", a.cap] if solver == "iterative" else []))
            rows.append(row("3D spheres", solver, h, m, "top_fz"))
            print({k: v for k, v in rows[-1].items() if k != "hist"}, flush=True)
        m = benchlib.measure(SCENE_2D, mesh(h))
        rows.append(row("2D discs", "direct", h, m, "top_fy"))
        print({k: v for k, v in rows[-1].items() if k != "hist"}, flush=True)
    for case, force in (("3D spheres", "top_fz"), ("2D discs", "top_fy")):
        ref = next(r for r in rows if r["case"] == case and r["h"] == LEVELS[-1] and r["solver"] == "direct")
        for r in rows:
            if r["case"] == case and r is not ref and r["done"]:
                r["error"], r["error_max"] = curve_errors(r["hist"], ref["hist"], force)
    # Richardson estimate of the finest 3D level's end force error.
    F = [next(r["force"] for r in rows if r["case"] == "3D spheres" and r["h"] == h and r["solver"] == "direct")
         for h in LEVELS[-3:]]
    d1, d2 = F[1] - F[0], F[2] - F[1]
    richardson = ""
    if d1 != 0.0 and d2 / d1 > 0.0 and abs(d2) < abs(d1):
        ratio = LEVELS[-2] / LEVELS[-1]
        p = math.log(d1 / d2) / math.log(ratio)
        Finf = F[2] + d2 / (ratio ** p - 1.0)
        richardson = (f"Richardson extrapolation of the end forces of h = {LEVELS[-3]}, {LEVELS[-2]}, {LEVELS[-1]} "
                      f"(observed order {p:.2f}): {Finf:.3f} N, so the reference itself is "
                      f"{abs(F[2] / Finf - 1.0):.2%} from the converged end force.")
    else:
        richardson = (f"The end forces of the three finest levels ({F[0]:.3f}, {F[1]:.3f}, {F[2]:.3f} N) do not "
                      "converge monotonically, so no Richardson estimate of the reference's own error is given; "
                      f"their spread is {(max(F) - min(F)) / F[2]:.2%}.")
    ratios = []
    for h in LEVELS:
        d3 = min(r["wall"] for r in rows if r["case"] == "3D spheres" and r["h"] == h and r["done"])
        d2 = next(r["wall"] for r in rows if r["case"] == "2D discs" and r["h"] == h)
        ratios.append(f"h {h}: {d3 / d2:.0f}x")
    cols = [("case", "case", ""), ("solver", "linear solver", ""), ("h", "h_surface", ""), ("dofs", "dofs", ""),
            ("steps", "steps", ""), ("newton", "Newton its", ""), ("wall", "wall (s)", ".1f"),
            ("rss", "peak RSS (MB)", ".0f"), ("reached", "load time reached", ".3f"),
            ("stabilized", "share of steps stabilized", ".0%"), ("force", "platen force at 20% (N)", ".3f"),
            ("hard_soft", "hard/soft platen force", ".3f"), ("error", "force curve error (RMS)", ".2%"),
            ("error_max", "force curve error (max)", ".2%")]
    notes = f"""Runs one after another on {benchlib.machine()}. Force curve errors against the finest
direct run of the same dimension (h = {LEVELS[-1]}), over t in [0.2, 1], RMS and max. {richardson}
3D/2D wall-time ratio at matched surface resolution (the faster 3D solver): {', '.join(ratios)}.
The iterative solver (GMRES + GAMG with the spheres' rigid-body modes) runs with a cap of
{a.cap:.0f} s (-load_max_wall_time; "load time reached" says how far it got), and not below
h = {a.iterative_max_h}: at h = 0.04 (33846 dofs) -log_view measured 1.65 s of GAMG set-up plus 0.73 s
of Krylov solve per Newton iteration against 1.0 s per MUMPS factorization plus 0.03 s of solve.
"Share of steps stabilized": steps the stage controller took with viscous stabilisation after a
Newton failure (the inexact Krylov solves of the unsymmetric contact tangent lose Newton's
convergence)."""
    for r in rows:
        r.pop("hist")
        r.pop("done")
    benchlib.write_study("case4_spheres", "Case study 4 in 3D (issue 9): two spheres, resolution, solvers, 3D/2D cost",
                         rows, cols, notes)


if __name__ == "__main__":
    main()
