#!/usr/bin/env python3
"""Reduced models against full ones (issue 28, item 1): the same scenes solved whole and as their
quarter (the plastic disc) or eighth (the Hertz sphere) under -symmetry_planes, one after the other
on the same machine, each with its error against an independent reference.

  * Soft plastic disc to 30% of D, P2 at h_surface 0.02, 0.01 (the scene's) and 0.005: the full
    disc (inputs/verification/plastic_disc_soft.yaml) and the quarter
    (plastic_disc_soft_quarter.yaml), default step control. Error: the largest pointwise deviation
    from CalculiX's mesh-converged curve past 10% of the stroke (tests/data/calculix/
    plastic_disc_soft/force.csv, the reference of tests/integration/test_plastic_disc.py), and the
    final force.
  * Hertz sphere to 1% of D (hertz_sphere_3d.yaml, hertz_sphere_3d_eighth.yaml): F / F_Hertz(d)
    against the Richardson extrapolation of the full model's mesh family
    (bench/results/hertz_sphere_richardson.json).

Writes bench/results/symmetry.{csv,md} (a section of docs/benchmarks.md).
  /usr/bin/python3 bench/symmetry.py
"""
import json
import math

import numpy as np

import benchlib

CALCULIX = benchlib.ROOT / "tests" / "data" / "calculix" / "plastic_disc_soft" / "force.csv"
SPHERE_REF = json.loads((benchlib.ROOT / "bench" / "results" / "hertz_sphere_richardson.json").read_text())
QUIET = ["-output_fields_every", "100000"]


def disc_error(h, quarter):
    """Largest |F/F_ref - 1| past 10% of the stroke (the stroke: the platens' approach, twice the
    quarter's platen travel), and the final force."""
    ref = np.loadtxt(CALCULIX, delimiter=",", skiprows=1)
    stroke = -np.asarray(h["top_uy"]) * (2.0 if quarter else 1.0)
    force = -np.asarray(h["top_fy"])
    keep = ref[:, 0] > 0.1 * ref[-1, 0]
    dev = np.interp(ref[keep, 0], stroke, force) / ref[keep, 1] - 1.0
    return float(dev[np.argmax(np.abs(dev))]), float(force[-1])


def sphere_error(h, eighth):
    R, E, nu = 0.25, 2.0e5, 0.3
    e_star = E / (1 - nu * nu)
    travel = -h["top_uz"][-1]
    d = travel - h["top_penetration"][-1] if eighth else 0.5 * (travel - h["top_penetration"][-1]
                                                                   - h["bottom_penetration"][-1])
    rho = -h["top_fz"][-1] / (4.0 / 3.0 * e_star * math.sqrt(R) * d ** 1.5)
    return rho / SPHERE_REF["ratio_inf"] - 1.0, -h["top_fz"][-1]


def main():
    rows = []
    for hs in (0.02, 0.01, 0.005):
        pair = {}
        for model, scene in (("full", "verification/plastic_disc_soft.yaml"),
                             ("quarter", "verification/plastic_disc_soft_quarter.yaml")):
            r = benchlib.measure(scene, ["-mesh_h_surface", hs, *QUIET])
            err, final = disc_error(r["history"], model == "quarter")
            pair[model] = r["wall"]
            rows.append({"scene": "plastic disc", "mesh": f"P2 h_surface {hs}", "model": model,
                         "dofs": r["summary"]["dofs"], "steps": r["summary"]["steps"],
                         "newton": r["summary"]["newton_iterations"], "wall": r["wall"], "error": err,
                         "final": final, "speedup": pair["full"] / r["wall"]})
    pair = {}
    for model, scene in (("full", "verification/hertz_sphere_3d.yaml"),
                         ("eighth", "verification/hertz_sphere_3d_eighth.yaml")):
        r = benchlib.measure(scene, QUIET)
        err, final = sphere_error(r["history"], model == "eighth")
        pair[model] = r["wall"]
        rows.append({"scene": "Hertz sphere", "mesh": "P2 h 0.04, poles 0.008", "model": model,
                     "dofs": r["summary"]["dofs"], "steps": r["summary"]["steps"],
                     "newton": r["summary"]["newton_iterations"], "wall": r["wall"], "error": err,
                     "final": final, "speedup": pair["full"] / r["wall"]})
    columns = [("scene", "scene", ""), ("mesh", "mesh", ""), ("model", "model", ""), ("dofs", "dofs", "d"),
               ("steps", "steps", "d"), ("newton", "Newton its", "d"), ("wall", "wall (s)", ".1f"),
               ("error", "error", "+.3%"), ("final", "final force", ".3f"), ("speedup", "full / this", ".1f")]
    notes = """
One run of each, one after the other, nothing else running. Error: plastic disc, the largest
pointwise deviation from CalculiX's converged curve past 10% of the stroke (N/mm per unit
thickness, the whole disc's force in both models); Hertz sphere, F / F_Hertz(d) against the
Richardson value of the full model's mesh family at the end of the travel (N). The quarter and
eighth models are the full ones' exact parts (the full meshes are mirrored from them), so at the
same load steps they give the same forces to round-off (tests/integration/test_symmetry_planes.py:
1e-9 of the force); the default step control follows each model's own Newton iterations and contact
events, so their load paths differ by the time discretisation error, which the error column shows.
Against the peer: CalculiX's quarter model, with the same error measure against the same reference
(section "Plastic disc against CalculiX", measured on another day and partly beside other runs, so
its times are upper bounds), took 364.5 s for -0.609% (CPE8R h_s 0.008, its coarsest); the compax
quarter at h_surface 0.01 reaches +0.598% in the time in the table above. That is not yet the
side-by-side run of bench/vs_calculix.py the issue asks for.
"""
    benchlib.write_study("symmetry", "Symmetry planes: quarter and eighth models against full ones", rows,
                         columns, notes)


if __name__ == "__main__":
    main()
