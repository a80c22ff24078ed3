#!/usr/bin/env python3
"""The default yield-surface sweep (issue 7, performance): 7 paths x 3 hardening moduli at density
0.85, timed with all local cores and with one process. Records the time of every run (path) and the
parallel speed-up; writes bench/results/yield_sweep.{csv,md}.
"""
import csv
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import benchlib

SWEEP = [sys.executable, str(benchlib.ROOT / "python" / "yield_sweep.py"), "--exe", str(benchlib.EXE)]


def timed_sweep(jobs):
    out = pathlib.Path(tempfile.mkdtemp(prefix="compax-yield-"))
    t0 = time.perf_counter()
    subprocess.run(SWEEP + ["--out", str(out), "--jobs", str(jobs)], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    with open(out / "yield_points.csv") as f:
        rows = list(csv.DictReader(f))
    print(f"  jobs {jobs}: {wall:.1f} s, {len(rows)} runs", flush=True)
    return wall, rows


def main():
    jobs = os.cpu_count() or 1
    par, rows = timed_sweep(jobs)
    ser, rows1 = timed_sweep(1)
    same = [(r["p"], r["q"]) for r in rows] == [(r["p"], r["q"]) for r in rows1]
    table = [{"path": r["path"], "theta": float(r["theta_deg"]), "H": float(r["H"]),
              "converged": r["converged"], "p": float(r["p"]), "q": float(r["q"]),
              "wall_parallel": float(r["wall_time"]), "wall_serial": float(r1["wall_time"])}
             for r, r1 in zip(rows, rows1)]
    cols = [("path", "run", ""), ("theta", "theta (deg)", ".0f"), ("H", "H (MPa)", ".0f"),
            ("converged", "converged", ""), ("p", "p (MPa)", ".2f"), ("q", "q (MPa)", ".2f"),
            ("wall_parallel", f"run time, {jobs} at once (s)", ".1f"),
            ("wall_serial", "run time, alone (s)", ".1f")]
    notes = f"""The default sweep of `python/yield_sweep.py` (7 paths, H = 0, 250, 500 MPa, density 0.85;
{len(rows)} compax runs of `inputs/case5_triaxial.yaml`): {par:.0f} s with {jobs} processes at once,
{ser:.0f} s with one, a parallel speed-up of {ser / par:.2f} on {jobs} cores (requirement: the sweep
under 15 minutes on 2 cores). The two sweeps give {'identical' if same else 'DIFFERENT'} (p, q) values.
Run times are compax's own (summary.json wall_time, set-up excluded)."""
    benchlib.write_study("yield_sweep", "Yield-surface sweep (case study 5)", table, cols, notes)


if __name__ == "__main__":
    main()
