#!/usr/bin/env python3
"""A converged reference for the 3D Hertz sphere (issue 29, item 3): Richardson extrapolation over
three compax meshes of one family.

Scene inputs/verification/hertz_sphere_3d.yaml (R = 0.25 mm, E = 2e5, nu = 0.3, compressed pole to
pole by 1% of D). Family: every mesh size of the scene (h_surface 0.04, h_interior 0.08, h_pole
0.008; pole radius 0.04 kept) scaled by 1.5, 1 and 0.75. Quantity: the force at the end of the
travel over the half-space Hertz force at the FE approach, rho = F / F_Hertz(d), d = half the
platen travel minus the two penalty penetrations (the quantity of
tests/integration/test_hertz_sphere.py). The extrapolated rho_inf with its error (the grid
convergence index of the finest pair, tests/integration/richardson.py) is the reference that test
checks the scene against.

Writes bench/results/hertz_sphere_richardson.{json,csv,md} (section of docs/benchmarks.md).
  /usr/bin/python3 bench/hertz_sphere_richardson.py
"""
import json
import math

import benchlib
import richardson

R, E, NU = 0.25, 2.0e5, 0.3
E_STAR = E / (1 - NU * NU)
SCENE = "verification/hertz_sphere_3d.yaml"
BASE = {"h_surface": 0.04, "h_interior": 0.08, "h_pole": 0.008}
SCALES = [1.5, 1.0, 0.75]


def mesh_options(scale):
    return [x for k, v in BASE.items() for x in (f"-mesh_{k}", f"{v * scale:.6g}")]


def force_ratio(h):
    """rho = F / F_Hertz(d) at the last step (the end of the travel)."""
    travel = -h["top_uz"][-1]
    d = 0.5 * (travel - h["top_penetration"][-1] - h["bottom_penetration"][-1])
    return -h["top_fz"][-1] / (4.0 / 3.0 * E_STAR * math.sqrt(R) * d ** 1.5)


def compute():
    """The three runs and the extrapolation: the reference dict that main() writes."""
    rows = []
    for scale in SCALES:
        m = benchlib.measure(SCENE, mesh_options(scale))
        s = m["summary"]
        rows.append({"scale": scale, "h_pole": BASE["h_pole"] * scale, "dofs": s["dofs"], "steps": s["steps"],
                     "wall": m["wall"], "ratio": force_ratio(m["history"])})
        print(rows[-1], flush=True)
    r = richardson.extrapolate([x["h_pole"] for x in rows], [x["ratio"] for x in rows])
    for x in rows:
        x["error_vs_inf"] = x["ratio"] / r["f_inf"] - 1.0
    ref = {"quantity": "F / F_Hertz(d) at 1% of D pole-to-pole compression", "scene": SCENE,
           "family": {"base": BASE, "scales": SCALES, "pole_radius": 0.04},
           "levels": rows, "order": r["p"], "ratio_inf": r["f_inf"], "error": r["error"],
           "command": "/usr/bin/python3 bench/hertz_sphere_richardson.py"}
    return ref


def main(argv=None):
    ref = compute()
    rows, r = ref["levels"], {"p": ref["order"], "f_inf": ref["ratio_inf"], "error": ref["error"]}
    (benchlib.RESULTS / "hertz_sphere_richardson.json").write_text(json.dumps(ref, indent=2) + "\n")
    cols = [("scale", "mesh scale", ""), ("h_pole", "h_pole (mm)", ".4g"), ("dofs", "dofs", ""),
            ("steps", "steps", ""), ("wall", "wall (s)", ".1f"), ("ratio", "F / F_Hertz(d) at 1% D", ".5f"),
            ("error_vs_inf", "against the extrapolation", "+.2%")]
    notes = f"""Runs one after another on {benchlib.machine()}. Richardson extrapolation over the three
meshes (every size of the scene scaled, tests/integration/richardson.py): observed order
p = {r['p']:.2f}, F / F_Hertz(d) -> {r['f_inf']:.4f} with error {r['error']:.4f} (grid convergence
index of the finest pair, safety factor 1.25). The converged force lies {r['f_inf'] - 1:.1%} above the
half-space formula (a finite sphere's pole-to-pole compression is not twice the half-space approach).
Reference of tests/integration/test_hertz_sphere.py (data: bench/results/hertz_sphere_richardson.json)."""
    benchlib.write_study("hertz_sphere_richardson", "Hertz sphere in 3D: Richardson reference (issue 29)", rows,
                         cols, notes)
    return ref


if __name__ == "__main__":
    main()
