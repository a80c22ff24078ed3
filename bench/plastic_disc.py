#!/usr/bin/env python3
"""Plastic discs (issue 3): soft and hard ductile disc to 30% diameter reduction, three surface
resolutions, P2 (default, locking-free) and P1 (naive, locks): wall time, load steps, Newton
iterations and the force-curve deviation from the finest P2 run."""
import sys

import benchlib

sys.path.insert(0, str(benchlib.ROOT / "python"))
import curve_study  # noqa: E402

LEVELS = (0.02, 0.01, 0.005)


def main():
    rows = []
    for mat in ("soft", "hard"):
        runs = {}
        for order in (2, 1):
            for h in LEVELS:
                m = benchlib.measure(f"verification/plastic_disc_{mat}.yaml",
                                     ["-mesh_h_surface", h, "-mesh_order", order])
                hist = m["history"]
                runs[(order, h)] = (m, curve_study.curve(m["outdir"], "top"))
                print(mat, order, h, m["wall"], flush=True)
        ref = runs[(2, LEVELS[-1])][1]
        for (order, h), (m, c) in runs.items():
            s = m["summary"]
            rows.append({"material": mat, "order": f"P{order}", "h_surface": h, "dofs": s["dofs"],
                         "steps": s["steps"], "newton": s["newton_iterations"],
                         "max_its": int(max(m["history"]["newton_its"])), "cutbacks": s["cutbacks"],
                         "wall": m["wall"], "solve": s["time_split"]["linear_solve"],
                         "assembly": s["time_split"]["assembly"],
                         "F_final": -m["history"]["top_fy"][-1],
                         "dev": curve_study.deviation(ref, c)})
    cols = [("material", "disc", ""), ("order", "element", ""), ("h_surface", "h_surface (mm)", ""),
            ("dofs", "dofs", ""), ("steps", "steps", ""), ("newton", "Newton its", ""),
            ("max_its", "max its/step", ""), ("cutbacks", "cut-backs", ""), ("wall", "wall (s)", ".1f"),
            ("assembly", "assembly (s)", ".1f"), ("solve", "linear solve (s)", ".1f"),
            ("F_final", "final force (N/mm)", ".2f"), ("dev", "deviation from finest P2", ".2%")]
    notes = """Scenes `inputs/verification/plastic_disc_{soft,hard}.yaml` (finite strain, J2 with linear
hardening, halo contact), platen travel 0.15 mm (30% of D). Deviation: maximum over the curve of
|F - F_ref| / max F_ref against the finest P2 run (no closed form exists). P2's deviation halves
with each halving of h_surface; P1 converges to a stiffer curve (volumetric locking of the
constant-strain triangle under isochoric plastic flow), so its deviation from P2 stays large."""
    benchlib.write_study("plastic_disc", "Plastic discs (issue 3): mesh levels and element choice", rows,
                         cols, notes)


if __name__ == "__main__":
    main()
