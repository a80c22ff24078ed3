#!/usr/bin/env python3
"""The paper's brittle case studies (Ransing, Lewis & Gethin 2004), end to end.

  brittle_study.py case2 [--out out/case2_brittle] [--strengths 0.2,20,200] [--jobs N] [-- options]
      runs inputs/case2_brittle_hard.yaml at each brittle tensile strength (MPa), writes
      curves.png (the punch-force curves, the paper's Fig. 6, one per strength), features.csv (per
      strength: the first peak and the drop after it, the re-rise, fragments, D_fracture, the
      largest E_kin/W_ext, wall time) and fracture_<strength>_<k>.png (fragment ids on the deformed
      particles before the peak, at the peak, at the trough and at the end: the paper's Fig. 5).
      At 0.2 MPa the runs take a fixed explicit increment of 5e-6 s (STRENGTH_OPTIONS, why there).
  brittle_study.py case3 [--out out/case3] [--counts 0,3,6,9,12,25] [--jobs N] [-- options]
      runs inputs/case3_mixture.yaml at each -n_ductile, writes curves.png (all punch-force curves,
      the paper's Fig. 10), mixture.csv (per count: ductile volume fraction, broken brittle
      particles, peak drop, wall time) and suppression.png (broken brittle particles and peak drop
      against the ductile volume fraction, with the suppression fraction marked), and prints the
      suppression fraction: the smallest ductile fraction from which on no brittle particle breaks,
      counted at the highest relative density that every run with brittle particles reaches.

A brittle particle is broken when it is in two or more pieces (summary.json, n_broken_particles).
A run that stops on an error keeps its output: its figures are those reached, and the error line
is in the tables.
The peak and drop are those of python/force_curve.py on the force averaged over --window mm of
travel. Runs go in parallel (--jobs, default: all cores); completed runs in --out are reused.
Options after -- go to every compax run (e.g. -- -mesh_h_surface 0.1 for a quick look).
"""
import argparse
import concurrent.futures
import csv
import json
import os
import pathlib
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import compax_io  # noqa: E402
import compax_runs  # noqa: E402
import force_curve  # noqa: E402
import plot_fields  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
PROG = "brittle_study.py"


def punch_curve(outdir):
    """(travel, force) of the punch (positive down), with the history."""
    h = compax_io.read_history(pathlib.Path(outdir) / "history.csv")
    return -np.asarray(h["punch_uy"]), -np.asarray(h["punch_fy"]), h


def features(outdir, window):
    """Peak, drop and re-rise of a run's punch force, and its fracture and energy figures."""
    u, f, h = punch_curve(outdir)
    c, m = force_curve.window_means(np.concatenate([[0.0], u]), np.concatenate([[0.0], f]), window)
    peak = force_curve.first_peak(c, m) or {}
    # The largest mean and the deepest drop after it, whatever its size (where the curve peaks).
    k = int(np.argmax(m))
    j = k + int(np.argmin(m[k:]))
    summ = json.load(open(pathlib.Path(outdir) / "summary.json"))
    w = np.asarray(h["W_ext"])
    late = u >= 0.1 * u.max()
    ratio = float(np.max(np.asarray(h["E_kin"])[late] / np.maximum(w[late], 1e-300))) if late.any() else 0.0
    return {"peak_travel": peak.get("peak_travel"), "peak_force": peak.get("peak_force"),
            "trough_travel": peak.get("trough_travel"), "trough_force": peak.get("trough_force"),
            "drop": peak.get("drop"), "rerise_travel": peak.get("rerise_travel"),
            "max_travel": float(c[k]), "max_force": float(m[k]), "min_after_max_travel": float(c[j]),
            "drop_after_max": float(1.0 - m[j] / m[k]) if m[k] > 0 else 0.0,
            "final_travel": float(u.max()), "final_density": float(h["relative_density"][-1]),
            "n_fragments": summ.get("n_fragments"), "n_broken_particles": summ.get("n_broken_particles"),
            "D_fracture": summ.get("D_fracture"), "max_kinetic_over_work": ratio,
            "status": summ.get("status"), "wall_time": summ.get("wall_time"), "steps": summ.get("steps")}


def run_case(exe, scene, options, outdir):
    """One compax run into outdir, unless a run of the same options finished there (completed, or
    stopped: a run that stopped on an error is reported, not repeated; compax_runs.py). Returns
    compax's error line."""
    outdir = pathlib.Path(outdir)
    if compax_runs.reusable(exe, scene, options, outdir, ("completed", "stopped")):
        return (outdir / "error.txt").read_text().strip() if (outdir / "error.txt").is_file() else ""
    cmd = [str(exe), "-options_file_yaml", str(scene), "-output_dir", str(outdir)] + options
    print("running:", " ".join(cmd), flush=True)
    proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    err = proc.stderr.strip().splitlines()[-1] if proc.returncode != 0 and proc.stderr.strip() else ""
    if proc.returncode != 0 and not (outdir / "summary.json").is_file():
        sys.exit(f"{PROG}: error: {' '.join(cmd)} failed: {err}")
    if err:
        (outdir / "error.txt").write_text(err + "\n")
    elif (outdir / "error.txt").is_file():
        (outdir / "error.txt").unlink()  # an earlier run's
    return err


def run_all(exe, cases, jobs):
    """Run (scene, options, outdir) cases, `jobs` at a time; their error lines ('' if none)."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        return [f.result() for f in [pool.submit(run_case, exe, s, o, d) for s, o, d in cases]]


def save(fig, path):
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=140)
    plt.close(fig)
    os.replace(tmp, path)


def write_csv(path, rows):
    tmp = path.with_suffix(".tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)


def plot_curves(runs, labels, out, title, window):
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    for d, label in zip(runs, labels):
        u, f, _ = punch_curve(d)
        c, m = force_curve.window_means(np.concatenate([[0.0], u]), np.concatenate([[0.0], f]), window)
        line, = ax.plot(c, m, label=label)
        ax.plot(u, f, color=line.get_color(), alpha=0.2, lw=0.6)
    ax.set_xlabel("punch travel [mm]")
    ax.set_ylabel("punch force [N/mm]")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    save(fig, out / "curves.png")


def fracture_sequence(outdir, feat, out, stem):
    """fragment_id pictures at four instants (frames nearest in time)."""
    u, _, h = punch_curve(outdir)
    _, _, steps = compax_io.read_series(pathlib.Path(outdir) / "fields.xdmf")
    times = np.array([s[0] for s in steps])
    top = feat["peak_travel"] if feat["peak_travel"] is not None else feat["max_travel"]
    low = feat["trough_travel"] if feat["trough_travel"] is not None else feat["min_after_max_travel"]
    marks = [("before", 0.5 * top), ("peak", top), ("trough", low), ("end", u.max())]
    for k, (name, travel) in enumerate(marks):
        if travel is None:
            continue
        t = np.interp(travel, u, h["time"])
        frame = int(np.argmin(np.abs(times - t)))
        png = out / f"{stem}_{k}_{name}.png"
        if plot_fields.main([str(outdir), "--field", "fragment_id", "--step", str(frame), "--out", str(png)]) != 0:
            sys.exit(f"{PROG}: error: could not draw {png}")


# Solver options per strength, before the command line's (which can override them). At Table 1's
# 0.2 MPa the links soften at once and clap shut through δn = 0, where their stiffness jumps from
# the secant to K0; the central-difference work of each clap misses its potential's change by an
# amount that grows with the link nodes' ω Δt, 0.9 at the scene's increment (about 1.1e-5 s). A
# fixed 5e-6 s (ω Δt 0.4) keeps energy_error within 5.2% to density 0.95, where the scene's
# increment meets the energy guard at 0.851 (docs/fracture.md, strength study).
STRENGTH_OPTIONS = {"0.2": ["-explicit_dt", "5e-6"]}


def case2(a, extra, jobs):
    out = pathlib.Path(a.out or ROOT / "out" / "case2_brittle")
    strengths = a.strengths.split(",")
    scene = ROOT / "inputs" / "case2_brittle_hard.yaml"
    runs = [out / f"ft{s}" for s in strengths]
    errors = run_all(a.exe, [(scene, ["-mat_brittle_tensile_strength", s] + STRENGTH_OPTIONS.get(s, []) + extra, d)
                             for s, d in zip(strengths, runs)], jobs)
    rows = []
    for s, d, e in zip(strengths, runs, errors):
        feat = features(d, a.window)
        rows.append({"tensile_strength": float(s), **feat, "error": e})
        fracture_sequence(d, feat, out, f"fracture_ft{s}")
    write_csv(out / "features.csv", rows)
    plot_curves(runs, [f"f_t = {s} MPa" for s in strengths], out,
                "Case 2: hard ductile + brittle, by tensile strength", a.window)
    for r in rows:
        print(f"f_t {r['tensile_strength']:g} MPa: largest force {r['max_force']:.1f} N/mm at "
              f"{r['max_travel']:.4f} mm, then down by {100 * r['drop_after_max']:.1f}%; first peak with a 30% "
              f"drop: {r['peak_travel']} mm; {r['n_fragments']} fragments; to density {r['final_density']:.3f}"
              f" in {r['wall_time']:.0f} s" + (f" ({r['error']})" if r["error"] else ""))
    return rows


def broken_at(outdir, density):
    """Broken brittle particles at the first record at or above a relative density (the last
    record if the run stopped below it)."""
    h = compax_io.read_history(pathlib.Path(outdir) / "history.csv")
    if "n_broken_particles" not in h:
        return 0  # no brittle particles in the run
    rd, nb = np.asarray(h["relative_density"]), np.asarray(h["n_broken_particles"])
    i = np.nonzero(rd >= density)[0]
    return int(nb[i[0]] if len(i) else nb[-1])


def suppression_fraction(rows, key="broken_at_reference"):
    """Smallest ductile fraction from which on (in every run at or above it) no brittle particle broke."""
    found = None
    for r in sorted(rows, key=lambda r: -r["ductile_fraction"]):
        if r[key] != 0:
            break
        found = r["ductile_fraction"]
    return found


def case3(a, extra, jobs):
    out = pathlib.Path(a.out or ROOT / "out" / "case3")
    counts = [int(c) for c in a.counts.split(",")]
    scene = ROOT / "inputs" / "case3_mixture.yaml"
    runs = [out / f"n{c}" for c in counts]
    errors = run_all(a.exe, [(scene, ["-n_ductile", str(c)] + extra, d) for c, d in zip(counts, runs)], jobs)
    rows = []
    for c, d, e in zip(counts, runs, errors):
        feat = features(d, a.window)
        # All discs have one radius, so the ductile volume fraction is the count over 25.
        rows.append({"n_ductile": c, "ductile_fraction": c / 25.0, **feat, "error": e})
    # Runs stop at different densities (the end density, or an error), and brittle particles keep
    # breaking as the powder densifies: they are compared at the highest density every run with
    # brittle particles reaches.
    brittle = [r for r in rows if r["n_ductile"] < 25]
    reference = min(r["final_density"] for r in brittle)
    for r, d in zip(rows, runs):
        r["reference_density"] = reference
        r["broken_at_reference"] = broken_at(d, reference)
    write_csv(out / "mixture.csv", rows)
    plot_curves(runs, [f"{c} ductile" for c in counts], out, "Case 3: soft ductile among brittle", a.window)
    frac = suppression_fraction(brittle)
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    x = [r["ductile_fraction"] for r in rows]
    ax.plot(x, [r["broken_at_reference"] for r in rows], "o-",
            label=f"broken brittle particles at density {reference:.3f}")
    ax.plot(x, [r["n_broken_particles"] for r in rows], "^:", color="C0", alpha=0.5,
            label="broken at the end of each run")
    ax.set_xlabel("ductile volume fraction")
    ax.set_ylabel("broken brittle particles")
    ax2 = ax.twinx()
    ax2.plot(x, [100 * (r["drop"] or 0.0) for r in rows], "s--", color="C1", label="peak-force drop")
    ax2.set_ylabel("peak-force drop [%]")
    if frac is not None:
        ax.axvline(frac, color="k", ls=":", label=f"suppressed from {frac:.2f}")
    ax.grid(alpha=0.3)
    fig.legend(loc="upper right")
    fig.tight_layout()
    save(fig, out / "suppression.png")
    for r in rows:
        print(f"n_ductile {r['n_ductile']:2d} ({100 * r['ductile_fraction']:.0f}%): {r['broken_at_reference']} "
              f"broken at density {reference:.3f}, {r['n_broken_particles']} at its end (density "
              f"{r['final_density']:.3f}), {r['wall_time']:.0f} s" + (f" ({r['error']})" if r["error"] else ""))
    print(f"suppression fraction (at density {reference:.3f}):", "none found" if frac is None else f"{frac:.2f}")
    return rows, frac


def main(argv=None):
    ap = argparse.ArgumentParser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", choices=["case2", "case3"], help="which study")
    ap.add_argument("--out", help="output directory (default out/case2_brittle or out/case3)")
    ap.add_argument("--strengths", default="0.2,20,200", help="case2: tensile strengths (MPa)")
    ap.add_argument("--counts", default="0,3,6,9,12,25", help="case3: numbers of ductile particles")
    ap.add_argument("--window", type=float, default=0.004, help="travel window of the force means (mm)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="runs at a time (default: all cores)")
    ap.add_argument("--exe", default=str(ROOT / "build" / "compax"), help="compax executable")
    argv = sys.argv[1:] if argv is None else list(argv)
    # Everything after "--" goes to compax unparsed (its options start with '-' too).
    cut = argv.index("--") if "--" in argv else len(argv)
    a = ap.parse_args(argv[:cut])
    extra = argv[cut + 1:]
    if a.jobs < 1:
        ap.error("--jobs must be at least 1")
    return case2(a, extra, a.jobs) if a.case == "case2" else case3(a, extra, a.jobs)


if __name__ == "__main__":
    main()
