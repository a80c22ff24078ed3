#!/usr/bin/env python3
"""Work-precision study of the Brazilian disc (issue "Run time against error", item 1, fourth
scene): run time against the error of the splitting load, with the fastest settings that reach 1%
and 5%.

Scene inputs/verification/brazilian_disc.yaml: a brittle (Rankine, f_t = 0.2 MPa) disc of D = 0.5 mm
loaded across a diameter through bearing strips (a contact layer of thickness t = 0.01 mm). The
reference is the elastic closed form of the splitting test, P = pi D f_t / 2 = 0.1571 N/mm (the
tensile stress at the centre reaches f_t; ../shared/reference/closed-forms.md). The error of a run
is its largest support reaction against P.

The bearing strips are part of the load, not of the discretisation: -contact_halo is relative to
h_surface, so every run keeps t = 0.01 mm (halo 0.01 / h_surface) unless the row varies the halo.
The sweep: h_surface at orders 1 and 2; around the scene's settings (P1, h_surface 0.01), one at a
time, the largest load step, the penalty (k/E, which sets the strips' stiffness), the halo, and the
solution stage: hybrid (the scene's: implicit to the peak, explicit after it), implicit alone (which
stops where the path is lost after the peak; its largest reaction is still the peak) and explicit
throughout (mass scaled to a stable increment of 2e-5 s of the 1 s load).

Writes bench/results/work_precision_brazilian.{csv,md} (section of docs/benchmarks.md) and
docs/work_precision_brazilian.png.
"""
import math

import benchlib
import work_precision_lib as wpl

SCENE = "verification/brazilian_disc.yaml"
PLOT = benchlib.ROOT / "docs" / "work_precision_brazilian.png"
P_REF = math.pi * 0.5 * 0.2 / 2  # N/mm
STRIP = 0.01  # bearing-strip thickness (mm)
# Platen travel over the 1 s of load: the scene's 1.6e-3 mm ends before the peak on the coarsest
# meshes and with the softest strips, so every run gets 3e-3 mm.
TRAVEL = ["-rigid_top_uy", "0,-3e-3"]


def mesh(order, h):
    # The interior is twice as coarse as the surface, as in the scene; the strips keep t = 0.01 mm.
    return ["-mesh_order", order, "-mesh_h_surface", h, "-mesh_h_interior", 2 * h, "-contact_halo", STRIP / h]


def cases():
    """(family, label, options) of every run, in a fixed order."""
    out = [("P1 h_surface", f"P1 h {h}", mesh(1, h)) for h in (0.02, 0.01, 0.005, 0.0025)]
    out += [("P2 h_surface", f"P2 h {h}", mesh(2, h)) for h in (0.02, 0.01, 0.005)]
    out += [("load step", f"dt_max {dt}", ["-load_dt_max", dt]) for dt in (0.1, 0.01)]
    out += [("penalty", f"k {k:g} E", ["-contact_penalty", k]) for k in (5e-5, 5e-4)]
    out += [("halo", f"halo {t:g} h", ["-contact_halo", t]) for t in (0.5, 2.0)]
    out += [("stage", "implicit", ["-solver_mode", "implicit"]),
            ("stage", "explicit", ["-solver_mode", "explicit", "-explicit_mass_scaling_dt", 2e-5])]
    return out


def main():
    rows = []
    for family, label, opts in cases():
        m = benchlib.measure(SCENE, TRAVEL + opts, allow_failure=True)
        s, h = m["summary"], m["history"]
        f = h["bottom_fy"]
        peak = max(f)
        # The split has begun once a cohesive link has failed (Newton alone stops there: its load step
        # fails where the path is lost). A run without either never reached the splitting load: its
        # largest reaction is no measurement of it.
        reached = peak > 0.0 and (max(h["failed_links"]) > 0 or "load step" in m["error"])
        rows.append({**wpl.record(family, label, m), "peak": peak, "err": peak / P_REF - 1,
                     "error": abs(peak / P_REF - 1) if reached else float("inf"),
                     "status": (s["status"] if not m["error"] else m["error"].replace("compax: error: ", ""))
                     + ("" if reached else "; no link failed: the split was not reached")})
        print(rows[-1], flush=True)
    best = wpl.fastest(rows)
    wpl.plot(rows, PLOT, "Brazilian disc: run time against error", "|splitting load error|")
    cols = [("family", "varied", ""), ("case", "case", ""), ("dofs", "dofs", ""), ("steps", "steps", ""),
            ("explicit", "explicit steps", ""), ("newton", "Newton its", ""), ("linear", "linear its", ""),
            ("wall", "wall (s)", ".1f"), ("cpu", "CPU (s)", ".1f"), ("rss", "peak RSS (MB)", ".0f"),
            ("peak", "peak reaction (N/mm)", ".4f"), ("err", "error", "+.2%"), ("error", "|error|", ".2%"),
            ("status", "status", "")]
    rec = wpl.recommendations(best, ".1f")
    notes = f"""Runs one after another. Reference: the splitting load pi D f_t / 2 =
{P_REF:.4f} N/mm. Error: the largest support reaction against it. The mesh rows keep the bearing
strips at t = {STRIP} mm (halo {STRIP} / h_surface); the other rows vary one setting of the scene
(P1, h_surface 0.01, halo 1.0 h = 0.01 mm, k = 1.5e-4 E, hybrid), and the penalty and halo rows
change the strips, that is the load's distribution, not only the discretisation. Plot:
`docs/work_precision_brazilian.png`. Fastest settings of the sweep:

{chr(10).join(rec)}

The computed peak is within 1% of the closed form at h_surface 0.01 and 0.005 at both orders
(P1 at 0.0025: -1.3%), but it does not converge monotonically towards it: the split begins where the first link
fails, a discrete event on each mesh, and the strips spread the load that the closed form takes as
a line load (Hondros' strip solution lowers the centre stress by about 4b^2/(3R^2) for a contact
half-width b: 1% at b = 0.02 mm). The study resolves the splitting load to about 1%, not below.
Most runs lose their energy balance after the split (the energy guard's stop, status column):
the post-peak failure is not a clean split (docs/fracture.md); the peak comes before. A run whose
reaction never rose (explicit throughout, diverged before the bottom platen carried load) or in
which no link failed is no measurement of the splitting load."""
    benchlib.write_study("work_precision_brazilian", "Work precision: Brazilian disc (issue 8)", rows, cols, notes)


if __name__ == "__main__":
    main()
