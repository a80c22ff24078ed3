#!/usr/bin/env python3
"""Brittle particles (issue 6): the Brazilian disc, the brittle impact and case 2 (brittle half, at
f_t = 200 MPa) at two mesh levels each: wall time, the time spent explicit and implicit, steps, and
the error against the reference (the Brazilian splitting load pi D f_t / 2; the impact's energy
balance; case 2 has no reference: its energy balance, and where its force peaks and drops)."""
import math
import pathlib
import sys

import numpy as np

import benchlib

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "python"))
import force_curve  # noqa: E402

P_REF = math.pi * 0.5 * 0.2 / 2  # Brazilian splitting load, N/mm
# (level, h_surface, h_interior, more options). The Brazilian bearing strips are a contact layer
# of fixed thickness t = 0.01 mm (-contact_halo is relative to h_surface): the coarse level keeps it,
# and its platen travels further (its coarser contact needs more to reach the splitting load).
CASES = [
    ("brazilian", "verification/brazilian_disc.yaml",
     [("coarse", 0.02, 0.04, ["-contact_halo", 0.5, "-rigid_top_uy", "0,-3e-3"]), ("default", 0.01, 0.02, [])]),
    ("impact", "verification/brittle_impact.yaml", [("default", 0.03, 0.06, []), ("fine", 0.02, 0.04, [])]),
    ("case2", "case2_brittle_hard.yaml",
     [("default", 0.05, 0.1, ["-mat_brittle_tensile_strength", 200]),
      ("fine", 0.04, 0.08, ["-mat_brittle_tensile_strength", 200])]),
]


def main():
    rows = []
    for name, scene, levels in CASES:
        for level, hs, hi, extra in levels:
            m = benchlib.measure(scene, ["-mesh_h_surface", hs, "-mesh_h_interior", hi] + extra,
                                 allow_failure=name == "case2")
            s, h = m["summary"], m["history"]
            explicit = s["explicit_time"]
            row = {"scene": name, "level": level, "h_surface": hs, "dofs": s["dofs"], "steps": s["steps"],
                   "explicit_steps": s["explicit_steps"], "wall": m["wall"], "explicit": explicit,
                   "implicit": s["wall_time"] - explicit, "fragments": s.get("n_fragments", 0),
                   "energy": max(h["energy_error"][len(h["energy_error"]) // 2:]),
                   "status": s["status"] if not m["error"] else m["error"].replace("compax: error: ", "")}
            if name == "brazilian":
                row["error"] = max(h["bottom_fy"]) / P_REF - 1
            else:
                row["error"] = max(h["energy_error"])
            row["density"], row["peak"] = "—", "—"
            if name == "case2":
                u = -np.asarray(h["punch_uy"])
                c, means = force_curve.window_means(u, -np.asarray(h["punch_fy"]), 0.004)
                pk = force_curve.first_peak(c, means, drop=0.3) or {}
                row["density"] = f"{h['relative_density'][-1]:.3f}"
                row["peak"] = (f"{pk['peak_force']:.0f} N/mm at {pk['peak_travel']:.3f} mm, drop {pk['drop']:.0%}"
                               if pk else "no 30% drop")
            rows.append(row)
            print(name, level, m["wall"], row["error"], flush=True)
    cols = [("scene", "scene", ""), ("level", "mesh", ""), ("h_surface", "h_surface (mm)", ""), ("dofs", "dofs", ""),
            ("steps", "steps", ""), ("explicit_steps", "explicit steps", ""), ("wall", "wall (s)", ".1f"),
            ("implicit", "implicit (s)", ".1f"), ("explicit", "explicit (s)", ".1f"), ("fragments", "fragments", ""),
            ("error", "error", ".2%"), ("energy", "energy_error (2nd half)", ".2%"), ("status", "status", ""),
            ("density", "end density", ""), ("peak", "case 2: first peak with a 30% drop", "")]
    notes = """Scenes `inputs/verification/brazilian_disc.yaml` (hybrid: implicit to the peak, then explicit)
and `inputs/verification/brittle_impact.yaml` (explicit). Error: for the Brazilian disc, the largest
support reaction against pi D f_t / 2 = 0.1571 N/mm; for the impact, the largest energy_error (the
bookkeeping of a shattering disc, no external work). "implicit" is the wall time outside explicit
stages (meshing and output included). The coarse Brazilian level keeps the bearing strips' contact
layer at t = 0.01 mm (-contact_halo 0.5); with the scene's relative halo it would be twice as soft
and the platen travel would end before the peak. Case 2 (`inputs/case2_brittle_hard.yaml` at
f_t = 200 MPa, explicit throughout, target density 0.92): error is its largest energy_error; the
peak is read from window means over 0.004 mm of punch travel (python/force_curve.py)."""
    benchlib.write_study("fracture", "Brittle particles (issue 6): Brazilian disc, impact and case 2", rows, cols, notes)


if __name__ == "__main__":
    main()
