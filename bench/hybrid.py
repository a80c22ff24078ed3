#!/usr/bin/env python3
"""Solution stages (issue 5, item 4): run time against force error for -solver_mode implicit,
explicit (several -explicit_mass_scaling_dt) and hybrid, on two scenes:

- the soft plastic disc (inputs/verification/plastic_disc_soft.yaml, coarse mesh), where Newton never
  loses the path; reference: implicit with fine load steps;
- the rearrangement (inputs/verification/rearrangement.yaml), where it does (implicit stops);
  reference: the finest explicit run (stable increment, no mass scaling).

Writes bench/results/hybrid.csv, hybrid.md and hybrid.png (wall time against the force deviation).
"""
import os
import pathlib
import subprocess
import tempfile
import time

import numpy as np

import benchlib
import compax_run  # noqa: E402  (tests/integration is on the path through benchlib)

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

EXE = pathlib.Path(os.environ.get("COMPAX_EXE", benchlib.EXE))
NOFIELDS = ["-output_fields_every", "100000"]

# Plastic disc in physical time: 0.15 mm of platen travel in T = 5e-4 s (about 300 mm/s), reached
# through a velocity ramp over the first 10% (the explicit runs then start without an impact).
T_DISC = 5e-4
RAMP = [0.0, 0.025, 0.05, 0.075, 0.1]
V_DISC = 0.15 / (T_DISC * (1.0 - RAMP[-1] / 2.0))
DISC_TIMES = [f * T_DISC for f in RAMP] + [T_DISC]
DISC_UY = [-V_DISC * t * t / (2.0 * RAMP[-1] * T_DISC) for t in DISC_TIMES[:-1]] + [-0.15]
DISC = ["-mesh_h_surface", "0.02", "-mesh_h_interior", "0.05", "-load_t_end", T_DISC,
        "-rigid_top_times", ",".join(f"{t:.6g}" for t in DISC_TIMES),
        "-rigid_top_uy", ",".join(f"{u:.6g}" for u in DISC_UY)] + NOFIELDS
DISC_MASS_SCALING = (3e-9, 1e-8, 3e-8, 1e-7)
REAR_MASS_SCALING = (4e-9, 8e-9, 1.6e-8)
WINDOW = {"disc": 0.0075, "rearrangement": 0.0025}   # force-comparison windows (mm of travel)


def run(scene, options, check=True):
    """One compax run (benchlib.measure's measurement, but history.csv through compax_run, which
    keeps the text column `stage`, and a non-zero exit allowed with check=False)."""
    outdir = pathlib.Path(tempfile.mkdtemp(prefix="compax-bench-"))
    cmd = [str(EXE), "-options_file_yaml", str(benchlib.ROOT / "inputs" / scene), "-output_dir", str(outdir)]
    cmd += [str(o) for o in options]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          env=dict(os.environ, OMP_NUM_THREADS="1"))
    wall = time.perf_counter() - t0
    if check and proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stderr}")
    print(f"  {wall:7.1f} s  {' '.join(str(o) for o in options[:4])} ...", flush=True)
    return {"wall": wall, "summary": compax_run.summary(outdir), "history": compax_run.history(outdir),
            "returncode": proc.returncode, "stdout": proc.stdout, "stderr": proc.stderr}


def curve(h, body, quasi_static_only=False):
    """(travel, force); quasi_static_only keeps the implicit and stabilized rows (the balanced
    states), not the explicit transients between them."""
    u = -np.asarray(h[f"{body}_uy"])
    f = -np.asarray(h[f"{body}_fy"])
    if quasi_static_only:
        keep = np.array([s != "explicit" for s in h["stage"]])
        u, f = u[keep], f[keep]
    return np.concatenate([[0.0], u]), np.concatenate([[0.0], f])


def deviations(ref, other, window):
    """(pointwise, windowed) force deviation of `other` from `ref` over the travel both reached:
    pointwise max |F - F_ref| / max F_ref (curve_study.deviation), and the largest relative
    deviation of the means over windows of `window` mm whose reference mean exceeds 20% of the
    largest (as in tests/study/test_hybrid.py: explicit curves carry elastic ringing)."""
    (ur, fr), (uo, fo) = ref, other
    reach = min(ur.max(), uo.max())
    mask = ur <= reach
    point = float(np.max(np.abs(np.interp(ur[mask], uo, fo) - fr[mask])) / np.max(np.abs(fr)))
    edges = np.arange(0.0, ur.max() + 1e-12, window)
    means = lambda u, f, e: np.array([np.mean(np.interp(np.linspace(a, b, 401), u, f))  # noqa: E731
                                      for a, b in zip(e[:-1], e[1:])])
    mr = means(ur, fr, edges)
    n = int((reach + 1e-12) // window)
    mo = means(uo, fo, edges[:n + 1])
    keep = mr[:n] > 0.2 * mr.max()
    win = float(np.max(np.abs(mo[keep] - mr[:n][keep]) / mr[:n][keep])) if keep.any() else float("nan")
    return point, win


def energy_error(h):
    err, w = np.asarray(h["energy_error"]), np.asarray(h["W_ext"])
    rows = w > 0.01 * w[-1]
    return float(err[rows].max()) if rows.any() else float("nan")


def row(scene, label, m, ref_curve, body, window, quasi_static_only=False):
    s, h = m["summary"], m["history"]
    c = curve(h, body, quasi_static_only)
    point, win = deviations(ref_curve, c, window)
    return {"scene": scene, "run": label, "status": s["status"], "travel": float(c[0].max()),
            "steps": s["steps"], "explicit_steps": s.get("explicit_steps", 0),
            "switches": s.get("stage_switches", 0), "newton": s["newton_iterations"],
            "added_mass": s.get("added_mass_percent", 0.0), "wall": m["wall"],
            "dev_point": point, "dev_window": win, "energy_error": energy_error(h)}


def disc_study():
    print("plastic disc", flush=True)
    scene = "verification/plastic_disc_soft.yaml"
    ref = run(scene, DISC + ["-solver_mode", "implicit", "-load_dt_max", T_DISC / 500])
    rc = curve(ref["history"], "top")
    rows = [row("plastic disc", "implicit, load_dt_max T/500 (reference)", ref, rc, "top", WINDOW["disc"])]
    m = run(scene, DISC + ["-solver_mode", "implicit"])
    rows.append(row("plastic disc", "implicit", m, rc, "top", WINDOW["disc"]))
    m = run(scene, DISC + ["-solver_mode", "hybrid"])
    rows.append(row("plastic disc", "hybrid", m, rc, "top", WINDOW["disc"], quasi_static_only=True))
    for dt in DISC_MASS_SCALING:
        m = run(scene, DISC + ["-solver_mode", "explicit", "-explicit_mass_scaling_dt", dt,
                               "-explicit_output_every", 20])
        rows.append(row("plastic disc", f"explicit, mass_scaling_dt {dt:g}", m, rc, "top", WINDOW["disc"]))
    return rows


def rearrangement_study():
    print("rearrangement", flush=True)
    scene = "verification/rearrangement.yaml"
    # Reference and hybrid back to back: the ratio of their wall times is the speed-up.
    ref = run(scene, NOFIELDS + ["-solver_mode", "explicit", "-explicit_output_every", 20])
    hyb = run(scene, NOFIELDS + ["-solver_mode", "hybrid"])
    rc = curve(ref["history"], "punch")
    w = WINDOW["rearrangement"]
    rows = [row("rearrangement", "explicit, no mass scaling (reference)", ref, rc, "punch", w),
            row("rearrangement", "hybrid", hyb, rc, "punch", w, quasi_static_only=True)]
    m = run(scene, NOFIELDS + ["-solver_mode", "implicit"], check=False)
    rows.append(row("rearrangement", "implicit", m, rc, "punch", w))
    m = run(scene, NOFIELDS + ["-solver_mode", "implicit", "-solver_stabilization", "1e-6"])
    rows.append(row("rearrangement", "implicit, stabilization 1e-6", m, rc, "punch", w))
    m = run(scene, NOFIELDS + ["-solver_mode", "hybrid", "-hybrid_stabilization", "0"])
    rows.append(row("rearrangement", "hybrid, no stabilized stages", m, rc, "punch", w, quasi_static_only=True))
    for dt in REAR_MASS_SCALING:
        m = run(scene, NOFIELDS + ["-solver_mode", "explicit", "-explicit_mass_scaling_dt", dt,
                                   "-explicit_output_every", 20])
        rows.append(row("rearrangement", f"explicit, mass_scaling_dt {dt:g}", m, rc, "punch", w))
    return rows, ref["wall"] / hyb["wall"]


def plot(rows, path):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, scene in zip(axes, ("plastic disc", "rearrangement")):
        for r in rows:
            if r["scene"] != scene or "reference" in r["run"] or not np.isfinite(r["dev_window"]):
                continue
            mode = r["run"].split(",")[0]
            style = {"implicit": "s", "hybrid": "D", "explicit": "o"}[mode]
            ax.loglog(max(r["dev_window"], 1e-5), r["wall"], style, color={"s": "C0", "D": "C3", "o": "C2"}[style])
            ax.annotate(r["run"].replace("explicit, mass_scaling_dt ", "ms ") +
                        ("" if r["status"] == "completed" else f" (stops at {r['travel']:.4f} mm)"),
                        (max(r["dev_window"], 1e-5), r["wall"]), fontsize=7, xytext=(4, 3),
                        textcoords="offset points")
        ref = next(r for r in rows if r["scene"] == scene and "reference" in r["run"])
        ax.axhline(ref["wall"], color="0.6", lw=0.8, ls="--")
        ax.annotate("reference", (ax.get_xlim()[0], ref["wall"]), fontsize=7, color="0.4",
                    xytext=(2, 2), textcoords="offset points")
        ax.set_xlabel("max force deviation from the reference (window means)")
        ax.set_ylabel("wall time (s)")
        ax.set_title(scene)
        ax.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    rows = disc_study()
    rear, speedup = rearrangement_study()
    rows += rear
    cols = [("scene", "scene", ""), ("run", "run", ""), ("status", "status", ""),
            ("travel", "travel reached (mm)", ".4f"), ("steps", "steps", ""),
            ("explicit_steps", "explicit steps", ""), ("switches", "stage switches", ""),
            ("newton", "Newton its", ""), ("added_mass", "added mass (%)", ".0f"), ("wall", "wall (s)", ".1f"),
            ("dev_point", "max deviation (pointwise, of peak)", ".2%"),
            ("dev_window", "max deviation (window means)", ".2%"), ("energy_error", "max energy_error", ".2%")]
    notes = f"""Plastic disc: `verification/plastic_disc_soft.yaml` with `-mesh_h_surface 0.02
-mesh_h_interior 0.05`, the platen history in physical time (0.15 mm in {T_DISC:g} s, about
{V_DISC:.0f} mm/s, velocity ramp over the first 10%); reference: implicit with `-load_dt_max` T/500.
Rearrangement: `verification/rearrangement.yaml` (implicit stops when the column buckles);
reference: explicit at the stable increment without mass scaling. Deviations over the travel each
run reached: pointwise max |F - F_ref| / max F_ref, and the largest relative deviation of the force
means over windows of {WINDOW['disc']} mm (disc) / {WINDOW['rearrangement']} mm (rearrangement) of
travel past 20% of the peak (the measure of tests/study/test_hybrid.py; the explicit curves
carry elastic ringing). Hybrid curves: the implicit and stabilized rows (balanced states). Max energy_error: over
the rows where W_ext exceeds 1% of its final value. Rearrangement speed-up of the hybrid over the
explicit reference, measured back to back: {speedup:.2f}x (requirement: 10x). Plot:
`bench/results/hybrid.png`."""
    benchlib.write_study("hybrid", "Solution stages (issue 5): implicit, explicit, hybrid", rows, cols, notes)
    plot(rows, benchlib.RESULTS / "hybrid.png")


if __name__ == "__main__":
    main()
