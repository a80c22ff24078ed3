#!/usr/bin/env python3
"""Work-precision study of the Hertz disc (issue "Run time against error", item 1, first scene):
run time against error over the settings a user chooses, with the fastest settings that reach 1%
and 5% error.

Scene inputs/verification/hertz_disc.yaml (an elastic disc between rigid platens, compressed to 1% of
D; the closed forms of Johnson 1985 are the reference, tests/integration/hertz.py). The sweep:

- surface element size h_surface at element orders 1 and 2 (the grid);
- around the scene's settings (P2, h_surface 0.002), one setting at a time: the largest load step
  (-load_dt_max), the contact penalty (-contact_penalty, k/E) and the halo (-contact_halo, t/h);
- the solution stage: implicit against hybrid (the same on this stable path: the hybrid's cost of
  watching for a lost path).

The error of a run is the force error at the last step: the platen force at the FE compression
(platen travel minus both contacts' penetrations) against F(delta), the output users read. The
contact half-width error is tabulated beside it but is no convergence measure: the width is read off
the contact points that carry load, so it moves in steps of the surface element. Explicit runs are left out here: the
quasi-static Hertz disc is no explicit problem (the stable increment of the unscaled steel disc is
1e-8 s against the 1 s of load).

Writes bench/results/work_precision.{csv,md} (section of docs/benchmarks.md) and
docs/work_precision_hertz.png (error against wall time, log-log).
"""
import benchlib
import work_precision_lib as wpl
import hertz  # noqa: E402  (tests/integration, put on the path by benchlib)

R, E, NU = 0.25, 2.0e5, 0.3
SCENE = "verification/hertz_disc.yaml"
PLOT = benchlib.ROOT / "docs" / "work_precision_hertz.png"


def cases():
    """(family, label, options) of every run, in a fixed order."""
    out = []
    for order in (1, 2):
        for h in (0.008, 0.004, 0.002, 0.001):
            out.append((f"P{order} h_surface", f"P{order} h {h}", ["-mesh_order", order, "-mesh_h_surface", h]))
    for dt in (0.5, 0.1, 0.02):
        out.append(("load step", f"dt_max {dt}", ["-load_dt_max", dt]))
    for k in (0.1, 10.0):
        out.append(("penalty", f"k {k:g} E", ["-contact_penalty", k]))
    for t in (0.03, 0.3):
        out.append(("halo", f"halo {t:g} h", ["-contact_halo", t]))
    out.append(("stage", "implicit", ["-solver_mode", "implicit"]))
    return out


def error_of(m):
    h = m["history"]
    P = -h["top_fy"][-1]
    delta = -h["top_uy"][-1] - h["top_penetration"][-1] - h["bottom_penetration"][-1]
    eP = P / hertz.force(delta, R, E, NU) - 1
    ea = 0.5 * h["top_contact_width"][-1] / hertz.half_width(P, R, E, NU) - 1
    return eP, ea


def main():
    rows = []
    for family, label, opts in cases():
        m = benchlib.measure(SCENE, opts)
        eP, ea = error_of(m)
        rows.append(dict(wpl.record(family, label, m), err_P=eP, err_a=ea, error=abs(eP)))
        print(rows[-1], flush=True)
    best = wpl.fastest(rows)
    wpl.plot(rows, PLOT, "Hertz disc: run time against error", "|force error|")

    cols = [("family", "varied", ""), ("case", "case", ""), ("dofs", "dofs", ""), ("steps", "steps", ""),
            ("newton", "Newton its", ""), ("linear", "linear its", ""), ("wall", "wall (s)", ".2f"),
            ("cpu", "CPU (s)", ".2f"), ("rss", "peak RSS (MB)", ".0f"), ("err_P", "force error", "+.2%"),
            ("err_a", "half-width error", "+.2%"), ("error", "error", ".2%")]
    rec = wpl.recommendations(best)
    notes = f"""Runs one after another, alone on the machine. Error: the force error (the force at the FE
compression, platen travel minus both contacts' penetrations, against Johnson's F(delta)) at 1%
compression of D. Rows other than the h_surface grids vary one setting of the scene (P2,
h_surface 0.002, halo 0.1 h, k = E, hybrid). Plot: `docs/work_precision_hertz.png`. Fastest
settings of the sweep:

{chr(10).join(rec)}

The half-width error is tabulated, not used: the width is read off the contact points that carry
load and moves in steps of the surface element, so it does not fall steadily with h. The load step
does not change the result on this path-independent elastic problem (only the cost), and the
hybrid costs what the implicit solver does where the path is stable. Runs of about 1 s are mostly
process start-up: P1 at h 0.008 spends 0.26 s inside compax (summary.json wall_time) of its 0.94 s."""
    benchlib.write_study("work_precision", "Work precision: Hertz disc (issue 8)", rows, cols, notes)


if __name__ == "__main__":
    main()
