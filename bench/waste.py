#!/usr/bin/env python3
"""Profile and remove waste (issue "Run time against error", item 2): where the time of case 1 fine
and case 2 goes (PETSc -log_view events and compax's time split), and each cut measured against the
behaviour it replaces, both in this one run of the script.

Cases, one after another:

1. Case 1 fine (inputs/case1_mesh_fine.yaml, to density 0.92) at k = E (-contact_penalty 1, the
   scene's setting when the cuts were made: its mixture loses the static path there, which the
   stabilized hand-back is about; the scene now uses 0.1 E, bench/case1.py profiles that),
   profiled with -log_view. Runs 2 and 3 below share the k = E.
2. The same with -hybrid_stabilized_handback false: an explicit stage whose settled state plain
   Newton cannot balance goes on explicitly at the failed step's increment instead of handing the
   state to a stabilised stage (the behaviour before the cut). It crawls, so it runs under
   -load_max_wall_time (--before-limit, default 600 s); the ratio is taken at the density it
   reached: its wall time there against the wall time of run 1 at the same density.
3. The same with -assembly_cached_positions false: the cell tangents go through
   MatSetValuesBlocked, which looks every entry up in its row, instead of straight into the value
   array at positions found once per nonzero pattern (the behaviour before the cut).
4. A rejected idea, kept as a measurement: the Newton tangent's LU factorization reused through a
   load step as the preconditioner of GMRES (-ksp_type gmres -snes_lag_preconditioner 100) against
   the default (a fresh factorization per iteration, KSPPREONLY), on the soft plastic disc.
5. Case 2 (inputs/case2_brittle_hard.yaml at f_t = 200 MPa, explicit), profiled over the first
   --case2-t-end (default 0.3) of its load.

Writes bench/results/waste.{csv,md} (section of docs/benchmarks.md).
"""
import argparse
import re
import tempfile

import numpy as np

import benchlib

EVENTS = ["MatLUFactorNum", "MatCholFctrNum", "MatLUFactorSym", "MatCholFctrSym", "MatSolve", "SNESJacobianEval",
          "SNESFunctionEval", "cxAssembly", "cxContact"]


def log_events(path):
    """{event: (count, seconds)} from a -log_view file."""
    out = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^(\w+)\s+(\d+)\s+[\d.]+\s+([\d.eE+-]+)\s", line)
            if m and m.group(1) in EVENTS:
                out[m.group(1)] = (int(m.group(2)), float(m.group(3)))
    return out


def profiled(scene, opts):
    log = tempfile.NamedTemporaryFile(prefix="compax-log-", suffix=".txt", delete=False).name
    m = benchlib.measure(scene, list(opts) + ["-log_view", f":{log}"], allow_failure=True)
    m["events"] = log_events(log)
    return m


def wall_at_density(h, density):
    """Wall time (s, compax's own clock) at which a run first reached the density."""
    d, w = np.asarray(h["relative_density"]), np.asarray(h["wall_time"])
    i = int(np.argmax(d >= density))
    return float(w[i]) if d[i] >= density else float("nan")


def row(case, variant, m):
    s, h = m["summary"], m["history"]
    ev = m.get("events", {})
    fac = ev.get("MatLUFactorNum", ev.get("MatCholFctrNum", (0, 0.0)))
    return {"case": case, "variant": variant, "wall": m["wall"], "steps": s["steps"], "explicit": s["explicit_steps"],
            "newton": s["newton_iterations"], "density": h["relative_density"][-1] if "relative_density" in h else 0.0,
            "status": s["status"] if not m["error"] else m["error"].replace("compax: error: ", ""),
            "factor": fac[1], "nfactor": fac[0], "solve": ev.get("MatSolve", (0, 0.0))[1],
            "jac": ev.get("SNESJacobianEval", (0, 0.0))[1], "fun": ev.get("SNESFunctionEval", (0, 0.0))[1],
            "cells": ev.get("cxAssembly", (0, 0.0))[1], "contact": ev.get("cxContact", (0, 0.0))[1],
            "ratio": ""}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--before-limit", type=float, default=600.0, help="wall-time limit of the crawling run (s)")
    ap.add_argument("--case2-t-end", type=float, default=0.3, help="load time of the case 2 profile")
    a = ap.parse_args(argv)
    rows = []
    k_e = ["-contact_penalty", 1]
    after = profiled("case1_mesh_fine.yaml", k_e)
    rows.append(row("case 1 fine", "k = E (then the default)", after))
    before = profiled("case1_mesh_fine.yaml", k_e + ["-hybrid_stabilized_handback", "false",
                                                     "-load_max_wall_time", a.before_limit])
    rb = row("case 1 fine", "-hybrid_stabilized_handback false", before)
    d_before = rb["density"]
    w_before = before["history"]["wall_time"][-1]
    w_after = wall_at_density(after["history"], d_before)
    rb["ratio"] = f"{w_before / w_after:.1f}x at density {d_before:.4f} ({w_before:.0f} s against {w_after:.0f} s)"
    rows.append(rb)
    nocache = profiled("case1_mesh_fine.yaml", k_e + ["-assembly_cached_positions", "false"])
    rc = row("case 1 fine", "-assembly_cached_positions false", nocache)
    rc["ratio"] = (f"{rc['wall'] / rows[0]['wall']:.2f}x the wall time, {rc['jac'] / rows[0]['jac']:.2f}x the "
                   "tangent assembly")
    rows.append(rc)
    disc, disc_runs = [], []
    for variant, opts in (("default", []), ("lagged LU + GMRES", ["-ksp_type", "gmres", "-ksp_rtol", "1e-6",
                                                                   "-snes_lag_preconditioner", 100])):
        m = profiled("verification/plastic_disc_soft.yaml", opts)
        disc.append(row("soft plastic disc", variant, m))
        disc_runs.append(m)
    disc[1]["ratio"] = f"{disc[1]['wall'] / disc[0]['wall']:.2f}x the default's wall time"
    rows += disc
    c2 = profiled("case2_brittle_hard.yaml", ["-mat_brittle_tensile_strength", 200, "-load_t_end", a.case2_t_end])
    rows.append(row("case 2", f"t_end {a.case2_t_end}", c2))
    for r in rows:
        print(r, flush=True)
    cols = [("case", "scene", ""), ("variant", "variant", ""), ("wall", "wall (s)", ".0f"), ("steps", "steps", ""),
            ("explicit", "explicit steps", ""), ("newton", "Newton its", ""), ("density", "end density", ".4f"),
            ("status", "status", ""), ("nfactor", "factorizations", ""), ("factor", "numeric factorization (s)", ".1f"),
            ("solve", "triangular solves (s)", ".1f"), ("jac", "tangent assembly (s)", ".1f"),
            ("fun", "residual assembly (s)", ".1f"), ("cells", "cell kernels (s)", ".1f"),
            ("contact", "contact (s)", ".1f"), ("ratio", "before / after", "")]
    nf0, nf1 = disc[0]["nfactor"], disc[1]["nfactor"]
    ns0, ns1 = (m_["events"].get("MatSolve", (0, 0.0))[0] for m_ in disc_runs)
    notes = f"""One run of `bench/waste.py`, the cases one after another. Event times from `-log_view`:
numeric factorization (MatLUFactorNum or MatCholFctrNum), triangular solves (MatSolve), tangent and
residual assembly (SNESJacobianEval, SNESFunctionEval, each including its cell kernels and
contact), cell kernels (cxAssembly: every evaluation, also explicit ones) and contact (cxContact).
The crawling run is stopped by `-load_max_wall_time {a.before_limit:g}`; its ratio compares the wall
time at the density it reached with the default run's wall time at that density (both from the
`wall_time` column of history.csv). The lagged factorization cut the factorizations from {nf0} to
{nf1} but raised the triangular solves (GMRES iterations) from {ns0} to {ns1}: the plasticity changes
the tangent too much within a step for a stale factor to precondition it well, so it is not used."""
    benchlib.write_study("waste", "Profile and waste (issue 8, item 2)", rows, cols, notes)


if __name__ == "__main__":
    main()
