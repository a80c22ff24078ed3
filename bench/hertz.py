#!/usr/bin/env python3
"""Hertz disc at three surface resolutions: wall time, its split, and the error against Johnson's
closed forms (force at the FE compression, half-width, peak pressure)."""
import benchlib
import hertz

R, E, NU = 0.25, 2.0e5, 0.3


def main():
    rows = []
    for h in (0.0023, 0.0016, 0.0011):
        m = benchlib.measure("verification/hertz_disc.yaml", ["-mesh_h_surface", h])
        hist, s = m["history"], m["summary"]
        P = -hist["top_fy"][-1]
        delta = -hist["top_uy"][-1] - hist["top_penetration"][-1] - hist["bottom_penetration"][-1]
        ts = s["time_split"]
        rows.append({
            "h_surface": h, "dofs": s["dofs"], "steps": s["steps"], "newton": s["newton_iterations"],
            "wall": m["wall"], "cpu": m["cpu"], "rss": m["max_rss_mb"],
            "meshing": ts["meshing"], "assembly": ts["assembly"], "contact": ts["contact"],
            "solve": ts["linear_solve"], "output": ts["output"],
            "err_P": P / hertz.force(delta, R, E, NU) - 1,
            "err_a": 0.5 * hist["top_contact_width"][-1] / hertz.half_width(P, R, E, NU) - 1,
            "err_p0": hist["top_peak_pressure"][-1] / hertz.peak_pressure(P, R, E, NU) - 1,
        })
        print(rows[-1])
    cols = [("h_surface", "h_surface (mm)", ""), ("dofs", "dofs", ""), ("steps", "steps", ""),
            ("newton", "Newton its", ""), ("wall", "wall (s)", ".2f"), ("cpu", "CPU (s)", ".2f"),
            ("rss", "peak RSS (MB)", ".0f"), ("meshing", "meshing", ".2f"), ("assembly", "assembly", ".2f"),
            ("contact", "contact", ".3f"), ("solve", "linear solve", ".2f"), ("output", "output", ".2f"),
            ("err_P", "force error", "+.2%"), ("err_a", "half-width error", "+.2%"),
            ("err_p0", "peak-pressure error", "+.2%")]
    notes = """Scene `inputs/verification/hertz_disc.yaml` (P2, halo law, t = 0.1 h_surface, small strain),
compressed to 1% of D. Errors at the last step against Johnson (1985) §4.2/§5.6 with the FE
compression (platen travel minus both contacts' penetrations). The time split columns are seconds
inside the run (from `summary.json`); the linear solve (MUMPS Cholesky) dominates."""
    benchlib.write_study("hertz", "Hertz disc (issue 2): mesh levels", rows, cols, notes)


if __name__ == "__main__":
    main()
