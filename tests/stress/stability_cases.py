"""Numerical-stability stress cases (issue "Run time against error", item 3): each is a compax run
that must either complete or stop with a one-line diagnosis, never NaN, never hang, never crash.

A case is (name, what it stresses, scene, options, expected) with expected either "completed", the
start of the diagnosis ("compax: error: ...") or of the stop reason of a run a limit ended
("stopped: ...", exit status 0). The runner returns the outcome, the wall time
and the checks that failed; tests/stress/test_stability.py asserts them, bench/stability.py writes
the table of docs/stability.md. `QUICK` lists the cases of the default test suite: all but `LONG`.
"""
import json
import math
import pathlib
import subprocess
import sys
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "integration"))
import compax_run  # noqa: E402

DIE = "verification/die_2x2_soft.yaml"        # 4 soft discs in a die, punch 0.1 mm
CELL = "case5_triaxial.yaml"                   # 2 x 2 iron powder, closed die to density 0.9
HERTZ = "verification/hertz_disc.yaml"         # elastic disc between platens, 1%
BOUNCE = "verification/bouncing_disc.yaml"     # explicit, elastic disc at 5 m/s
TWO = "verification/hertz_two_discs.yaml"      # two elastic discs stacked between platens
COARSE = ["-mesh_h_surface", "0.05", "-mesh_h_interior", "0.1"]
NOFIELDS = ["-output_fields_every", "100000"]
CONTRAST = ["-particles_material", "brittle,soft_ductile,soft_ductile,brittle"]
TIMEOUT = 900  # s: a run longer than this counts as a hang


def perturbed_packing(seed, amplitude=0.01, radius_spread=0.04):
    """A 2 x 2 packing in the die [0,1]^2 with centres moved by up to amplitude/2 mm in x and y and
    radii reduced by radius_spread to twice that (seeded, reproducible): each pair then starts apart
    (the radii shrink by at least 0.02 mm together, the centres approach by at most 0.014 mm)."""
    rng = np.random.default_rng(seed)
    base = np.array([[0.25, 0.25], [0.75, 0.25], [0.25, 0.75], [0.75, 0.75]])
    r = 0.25 * (1.0 - radius_spread * (1.0 + rng.random(4)))
    c = base + amplitude * (rng.random((4, 2)) - 0.5)
    c = np.clip(c, r[:, None] + 1e-4, 1.0 - r[:, None] - 1e-4)
    for i in range(4):
        for j in range(i):
            gap = np.hypot(*(c[i] - c[j])) - r[i] - r[j]
            if gap < 1e-4:
                raise ValueError(f"seed {seed}: discs {j} and {i} overlap (gap {gap:.3g})")
    return ["-particles_layout", "list", "-particles_nx", "", "-particles_ny", "", "-particles_radius", "",
            "-particles_centers", ",".join(f"{v:.6f}" for v in c.ravel()),
            "-particles_radii", ",".join(f"{v:.6f}" for v in r)]


CASES = [
    # Contact penalty k/E over three decades (halo law; the default is 1).
    ("penalty_0.1", "penalty k = 0.1 E", DIE, COARSE + ["-contact_penalty", "0.1"], "completed"),
    ("penalty_1", "penalty k = E (default)", DIE, COARSE, "completed"),
    ("penalty_10", "penalty k = 10 E", DIE, COARSE + ["-contact_penalty", "10"], "completed"),
    ("penalty_100", "penalty k = 100 E", DIE, COARSE + ["-contact_penalty", "100"], "completed"),
    # Halo thickness t over the surface element size (default 0.1).
    ("halo_0.01", "halo 1% of h", DIE, COARSE + ["-contact_halo", "0.01"], "completed"),
    ("halo_0.5", "halo 50% of h", DIE, COARSE + ["-contact_halo", "0.5"], "completed"),
    # Explicit increments around the stable limit (no mass scaling).
    ("dt_0.5", "explicit dt 0.5 x stable", BOUNCE, ["-explicit_dt_safety", "0.5"], "completed"),
    ("dt_0.9", "explicit dt 0.9 x stable", BOUNCE, ["-explicit_dt_safety", "0.9"], "completed"),
    ("dt_1.1", "explicit dt 1.1 x stable", BOUNCE, ["-explicit_dt_safety", "1.1"],
     "compax: error: explicit stage diverged"),
    ("dt_1.9", "explicit dt 1.9 x stable", BOUNCE, ["-explicit_dt_safety", "1.9"],
     "compax: error: explicit stage diverged"),
    # Deep compaction.
    ("density_0.97", "closed die to relative density 0.97", CELL,
     COARSE + ["-stop_relative_density", "0.97"], "completed"),
    # Random packings (seeded).
    ("perturbed_1", "centres +-0.005 mm, radii -4..8% (seed 1)", DIE, COARSE + perturbed_packing(1), "completed"),
    ("perturbed_2", "centres +-0.005 mm, radii -4..8% (seed 2)", DIE, COARSE + perturbed_packing(2), "completed"),
    # Nearly and initially touching particles.
    ("touching", "two stacked discs touching at t = 0", TWO, ["-mesh_h_surface", "0.01"], "completed"),
    ("nearly_touching", "two stacked discs 1e-9 mm apart", TWO,
     ["-mesh_h_surface", "0.01", "-particles_centers", "0,-0.25,0,0.250000001"], "completed"),
    # Mesh extremes.
    ("mesh_very_coarse", "disc with h_surface = R/2", HERTZ, ["-mesh_h_surface", "0.125", "-mesh_h_interior", "0.125"],
     "completed"),
    ("mesh_very_fine", "disc with h_surface = R/100", HERTZ, ["-mesh_h_surface", "0.0025"], "completed"),
    # Brittle/ductile stiffness contrast: brittle discs (E 5e5, cohesive links 10 E/h) against
    # soft ductile ones (E 1.96e5, yield 50) on the diagonals, hybrid. At f_t = 200 MPa the links
    # fail and the hybrid hands over to explicit stages and back.
    ("contrast_200", "brittle (f_t 200 MPa) and soft ductile discs", DIE, COARSE + CONTRAST
     + ["-mat_brittle_tensile_strength", "200"], "completed"),
    # At Table 1's f_t = 0.2 MPa the links soften from the first contact, the static path is lost
    # and the explicit stage advances at increments of about 4e-7 s: t = 0.068 of 1 s after 120 s
    # (docs/stability.md). The wall-time limit must end it cleanly, everything written.
    ("contrast_0.2", "brittle (f_t 0.2 MPa, Table 1) and soft ductile discs, 120 s limit", DIE,
     COARSE + CONTRAST + ["-load_max_wall_time", "120"], "stopped: wall time"),
]
# The default suite runs every case that is short (each at most about 12 s, 17 cases, about 70 s
# together on 2 cores, docs/stability.md); only the two brittle/ductile contrast cases (383 s and a
# 120 s wall-time limit) are left to the `stress` label (issue 29, item 6).
LONG = ["contrast_200", "contrast_0.2"]
QUICK = [c[0] for c in CASES if c[0] not in LONG]


def run_case(case, outdir):
    """(outcome, wall seconds, [failed checks]) of one case. outcome: "completed", the stop reason
    of a run a limit ended, the first "compax: error:" line, or "hang"/"crash (status N)"."""
    name, _, scene, opts, _ = case
    outdir = pathlib.Path(outdir)
    cmd = [str(compax_run.EXE), "-options_file_yaml", compax_run.scene(scene), "-output_dir", str(outdir)]
    cmd += [str(o) for o in opts] + NOFIELDS
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return "hang", time.perf_counter() - t0, [f"no result within {TIMEOUT} s"]
    wall = time.perf_counter() - t0
    problems = []
    if proc.returncode < 0 or proc.returncode > 1:
        return f"crash (status {proc.returncode})", wall, ["crashed: " + proc.stderr.strip()[-300:]]
    summ = outdir / "summary.json"
    if proc.returncode == 0:
        summary = json.loads(summ.read_text()) if summ.is_file() else {}
        outcome = summary["stop_reason"] if summary.get("status") == "stopped" else "completed"
    else:
        lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("compax: error:")]
        outcome = lines[0] if len(lines) == 1 else "no single error line"
        if len(lines) != 1:
            problems.append(f"{len(lines)} error lines: {proc.stderr.strip()[-300:]}")
    # Whatever the outcome, what was written must be finite.
    hist = outdir / "history.csv"
    if hist.is_file():
        h = compax_run.history(outdir)
        for k, v in h.items():
            if k != "stage" and not all(math.isfinite(x) for x in v):
                problems.append(f"history column {k} is not finite")
                break
    if summ.is_file():
        text = summ.read_text()
        if "nan" in text.lower() or "inf" in text.lower().replace("info", ""):
            problems.append("summary.json holds a non-finite number")
        json.loads(text)
    elif outcome == "completed":
        problems.append("no summary.json")
    return outcome, wall, problems


def matches(outcome, expected):
    return outcome == "completed" if expected == "completed" else outcome.startswith(expected)
