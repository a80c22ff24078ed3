#!/usr/bin/env python3
"""Yield surface of a powder by triaxial emulation (Ransing, Lewis & Gethin 2004, Figs 12-14).

Runs inputs/case5_triaxial.yaml along loading paths x hardening moduli x target densities, each as
an independent compax process, over all local cores; then writes

  yield_points.csv   one row per run: path, theta_deg, H, density, density_reached,
                     mapped_density, sigma_x, sigma_y, sigma_z, p, q, q_paper, converged,
                     wall_time, message (stresses at the target density, interpolated between
                     the two steps that bracket it)
  yield_loci.png     the points in the p-q plane, one panel per density, one curve per H (Fig. 14)
  fits.json          per density and H: modified Cam-Clay (M, p_c) and Drucker-Prager cap
                     (d, beta, R, p_a), each with its residual
  sweep.slurm        the same sweep as a Slurm job array (one run per task; then --collect)

A path is the direction theta of the punch motion in the plane of the two strain rates: the top
punch moves down at cos(theta), the right punch left at sin(theta) (theta = 0: closed die, only y;
45: isostatic, equal rates; 90: only x). Two definitions of the yield point (docs/yield_surface.md):
  --definition density (default): each path compacts to the target density; its stress state
      there is the point;
  --definition reload: the cell is compacted along --preload-path to the target density, unloaded
      by --unload-travel, and reloaded along each path (a probe direction); the point is the stress
      state where plastic flow resumes (--onset-fraction of the Gauss points that flowed at the
      target density flow again). Finished runs (runs/<name>/summary.json
completed, same options) are not repeated, so an interrupted sweep resumes where it stopped, and a
rerun of a finished one rewrites identical files. A failed run is a row with converged = 0 and
its message; the command then exits with status 1 after writing everything. A run that reaches its
density inside an explicit stage (not a balanced state) counts as failed, with its stresses kept.

  /usr/bin/python3 python/yield_sweep.py --out out/yield_sweep
  /usr/bin/python3 python/yield_sweep.py --paths 0,45,90 --hardening 0,500 --densities 0.85,0.9
  /usr/bin/python3 python/yield_sweep.py --out out/ys --slurm-only     # write sweep.slurm, run nothing
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import pathlib
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cap_fit  # noqa: E402
import compax_io  # noqa: E402
import compax_runs  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
COLUMNS = ["path", "theta_deg", "H", "density", "density_reached", "mapped_density", "sigma_x",
           "sigma_y", "sigma_z", "p", "q", "q_paper", "converged", "wall_time", "message"]
# Punch travel along the path direction at t = 1: beyond what any target below 0.97 needs (closed
# die to density 0.97 takes 0.19 mm), so every run ends at its density, not at t = 1.
TRAVEL = 0.4


def numbers(text, name, cast=float):
    try:
        values = [cast(v) for v in text.split(",") if v.strip()]
    except ValueError:
        sys.exit(f"yield_sweep.py: error: --{name} '{text}' is not a comma-separated list of numbers")
    if not values:
        sys.exit(f"yield_sweep.py: error: --{name} is empty")
    return values


def mapped_density(d2, d2_initial, d3_initial):
    """The paper's 2D -> 3D mapping by equal degree of deformation: the fraction of the way from
    the initial packing to full density is the same, (d2 - d2_0)/(1 - d2_0) = (d3 - d3_0)/(1 - d3_0)."""
    return d3_initial + (d2 - d2_initial) / (1.0 - d2_initial) * (1.0 - d3_initial)


def direction(theta):
    """(x, y) rates of the right and top punches for path theta (both moving inwards, >= 0), with
    exact zeros on the axis paths (cos 90 deg is 6e-17 in floating point)."""
    c, s = math.cos(math.radians(theta)), math.sin(math.radians(theta))
    return (0.0 if abs(s) < 1e-12 else s), (0.0 if abs(c) < 1e-12 else c)


def density_run(theta, H, dens, extra):
    """(name, theta, H, density, options) of a run compacting along theta to density dens."""
    sx, sy = direction(theta)
    opts = ["-rigid_top_times", "0,1", "-rigid_top_uy", f"0,{-TRAVEL * sy:.12g}",
            "-rigid_right_times", "0,1", "-rigid_right_ux", f"0,{-TRAVEL * sx:.12g}",
            "-mat_iron_powder_hardening_modulus", f"{H:g}",
            "-stop_relative_density", f"{dens:g}", "-output_fields_every", "100000"]
    return (f"theta{theta:g}_H{H:g}_D{dens:g}", theta, H, dens, opts + extra)


def plan(args):
    """The runs of the sweep, in a fixed order: (name, theta, H, density, options). For the reload
    definition the options are those of the preload run; reload_options() gives the probe's."""
    runs = []
    for theta in args.paths:
        for H in args.hardening:
            for dens in args.densities:
                if args.definition == "density":
                    runs.append(density_run(theta, H, dens, args.extra))
                else:
                    pre = density_run(args.preload_path, H, dens, args.extra)
                    runs.append((f"probe{theta:g}_H{H:g}_D{dens:g}", theta, H, dens, pre))
    return runs


def preload_time(outdir, dens):
    """Load time at which the preload run reached density dens (linear between the bracketing rows)."""
    h = compax_io.read_history(pathlib.Path(outdir) / "history.csv")
    d, t = np.asarray(h["relative_density"]), np.asarray(h["time"])
    if d[-1] < dens:
        raise ValueError(f"the preload run stopped at relative density {d[-1]:.6g} below {dens:g}")
    k = int(np.argmax(d >= dens))
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (dens - d[k - 1]) / (d[k] - d[k - 1]) * (t[k] - t[k - 1]))


# Load-time axis of a probe run: the preload in [0, 1], the unloading in [1, 2], the reload in
# [2, 2 + RELOAD_SPAN] with steps of at most RELOAD_SPAN / --reload-steps, a bound that the preload
# (about 200 steps of its own) does not feel.
RELOAD_START, RELOAD_SPAN = 2.0, 4.0


def reload_options(args, theta, H, tstar):
    """Options of a probe run: the preload path to its state at t* (the target density), back along
    it by --unload-travel, then along theta by --reload-travel."""
    px, py = direction(args.preload_path)
    qx, qy = direction(theta)
    ux = [0.0, -TRAVEL * px * tstar, -TRAVEL * px * tstar + args.unload_travel * px]
    uy = [0.0, -TRAVEL * py * tstar, -TRAVEL * py * tstar + args.unload_travel * py]
    ux.append(ux[-1] - args.reload_travel * qx)
    uy.append(uy[-1] - args.reload_travel * qy)
    tend = RELOAD_START + RELOAD_SPAN
    times = ",".join(f"{v:.12g}" for v in (0.0, 1.0, RELOAD_START, tend))
    return ["-rigid_top_times", times, "-rigid_top_uy", ",".join(f"{v:.12g}" for v in uy),
            "-rigid_right_times", times, "-rigid_right_ux", ",".join(f"{v:.12g}" for v in ux),
            "-mat_iron_powder_hardening_modulus", f"{H:g}", "-stop_relative_density", "0",
            "-load_t_end", f"{tend:.12g}", "-load_dt_max", f"{RELOAD_SPAN / args.reload_steps:.6g}",
            "-output_fields_every", "100000"] + args.extra


def run_one(exe, scene, outdir, opts):
    """Runs compax unless a completed run with the same options is there. Returns the message of a
    failure ('' on success)."""
    outdir = pathlib.Path(outdir)
    stamp = outdir / "options.json"
    key = {"scene": str(scene), "options": opts}
    summary = outdir / "summary.json"
    if summary.is_file() and stamp.is_file():
        try:
            # The stamp says which sweep point this is; compax's options hash that the scene and
            # the options behind it are unchanged (compax_runs.py).
            done = json.load(open(stamp)) == key and compax_runs.reusable(exe, scene, opts, outdir)
        except (OSError, ValueError, RuntimeError):
            done = False
        if done:
            return ""
    outdir.mkdir(parents=True, exist_ok=True)
    if stamp.exists():
        stamp.unlink()
    # An interrupted run of these options continues from its checkpoint (compax_runs.py).
    cmd = [str(exe), "-options_file_yaml", str(scene), "-output_dir", str(outdir)] + opts + \
        compax_runs.resume_options(exe, scene, opts, outdir)
    proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                          env=dict(os.environ, OMP_NUM_THREADS="1"))
    if proc.returncode != 0:
        lines = [ln for ln in proc.stderr.strip().splitlines() if ln.strip()]
        return lines[-1] if lines else f"compax exited with status {proc.returncode}"
    tmp = stamp.with_suffix(".json.tmp")
    json.dump(key, open(tmp, "w"))
    os.replace(tmp, stamp)
    return ""


def collect(args, runs, failures):
    rows = []
    for name, theta, H, dens, _ in runs:
        d = args.out / "runs" / name
        row = {"path": name, "theta_deg": theta, "H": H, "density": dens, "converged": 0,
               "message": failures.get(name, "")}
        try:
            s = json.load(open(d / "summary.json"))
            h = compax_io.read_history(d / "history.csv")
        except (OSError, ValueError, compax_io.OutputError) as e:
            row["message"] = row["message"] or f"no result: {e}"
            rows.append(row)
            continue
        if args.definition == "reload":
            ok = s.get("status") == "completed" and not row["message"]
            ctx = args.reload_ctx.get(name)
            k = onset_row(h, ctx, args.onset_fraction) if ok and ctx else None
            if k is None:
                row["message"] = row["message"] or "no renewed plastic flow within --reload-travel"
                rows.append(row)
                continue
            reached = float(h["relative_density"][k])
            row.update({"density_reached": reached, "wall_time": float(s["wall_time"]),
                        "mapped_density": mapped_density(reached, args.fill_2d, args.fill_3d)})
            row.update({c: float(h[c][k]) for c in ("sigma_x", "sigma_y", "sigma_z", "p", "q", "q_paper")})
            row["converged"] = 1
            rows.append(row)
            continue
        reached = float(h["relative_density"][-1])
        row.update({"density_reached": reached, "wall_time": float(s["wall_time"]),
                    "mapped_density": mapped_density(min(reached, dens), args.fill_2d, args.fill_3d)})
        row.update(state_at(h, dens))
        ok = s.get("status") == "completed" and reached >= dens and not row["message"]
        # A yield point is a balanced state. A run that reaches its density inside an explicit
        # stage (the hybrid carrying a lost path dynamically, mass-scaled) has stresses that carry
        # inertia and damping: measured on the mixture cell's closed-die path at H = 0, q = 75 MPa
        # against 12 on the neighbouring 15-degree path and 53 at H = 500. It is reported, not used.
        explicit = "explicit" in h["stage"][-2:]
        if ok and explicit:
            row["message"] = ("the target density was reached in an explicit stage, not in a balanced "
                              "state: no yield point")
        ok = ok and not explicit
        row["converged"] = int(ok)
        if not ok and not row["message"]:
            row["message"] = f"stopped at relative density {reached:.6g} ({s.get('stop_reason', '')})"
        rows.append(row)
    return rows


def state_at(h, dens):
    """The stress state at relative density `dens`: linear in density between the two history rows
    that bracket it (the run stops at the first step past it, overshooting by up to a step's
    density change, 1e-3 on the default mesh); the last row if the run stopped short."""
    d = np.asarray(h["relative_density"])
    keys = ("sigma_x", "sigma_y", "sigma_z", "p", "q", "q_paper")
    if len(d) >= 2 and d[-2] < dens <= d[-1]:
        w = (dens - d[-2]) / (d[-1] - d[-2])
        return {k: float((1 - w) * h[k][-2] + w * h[k][-1]) for k in keys}
    return {k: float(h[k][-1]) for k in keys}


def onset_row(h, ctx, fraction):
    """Index of the first reload row (past the load time ctx[0] where the punches stop moving back)
    at which at least `fraction` of the Gauss points that flowed at the target density (ctx[1])
    flow again, or None."""
    start, ref = ctx
    t, n = np.asarray(h["time"]), np.asarray(h["yielded_points"])
    for k in range(len(t)):
        if t[k] > start * (1 + 1e-12) and n[k] >= max(fraction * ref, 1):
            return k
    return None


def write_csv(path, rows):
    tmp = path.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{r[k]:.10g}" if isinstance(r.get(k), float) else r.get(k, "")) for k in COLUMNS})
    os.replace(tmp, path)


def fits(rows):
    out = {}
    for dens in sorted({r["density"] for r in rows}):
        for H in sorted({r["H"] for r in rows}):
            pts = [r for r in rows if r["density"] == dens and r["H"] == H and r["converged"]]
            entry = {"points": len(pts)}
            p = np.array([r["p"] for r in pts])
            q = np.array([r["q"] for r in pts])
            try:
                M, pc, rms = cap_fit.fit_cam_clay(p, q)
                entry["cam_clay"] = {"M": M, "p_c": pc, "rms_relative": rms}
            except ValueError as e:
                entry["cam_clay"] = {"error": str(e)}
            try:
                d, beta, R, pa, rms, cond = cap_fit.fit_drucker_prager_cap(p, q)
                entry["drucker_prager_cap"] = {"d": d, "beta_deg": math.degrees(beta), "R": R, "p_a": pa,
                                               "rms_relative": rms, "condition": cond}
            except (ValueError, np.linalg.LinAlgError) as e:
                entry["drucker_prager_cap"] = {"error": str(e)}
            out.setdefault(f"{dens:g}", {})[f"{H:g}"] = entry
    return out


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    dens = sorted({r["density"] for r in rows})
    fig, axes = plt.subplots(1, len(dens), figsize=(5.2 * len(dens), 4.4), squeeze=False)
    for ax, D in zip(axes[0], dens):
        for H in sorted({r["H"] for r in rows}):
            pts = sorted((r for r in rows if r["density"] == D and r["H"] == H and r["converged"]),
                         key=lambda r: r["theta_deg"])
            if pts:
                ax.plot([r["p"] for r in pts], [r["q"] for r in pts], "o-", label=f"H = {H:g} MPa")
        ax.set_xlabel("p, mean stress (MPa, compression positive)")
        ax.set_ylabel("q, von Mises (MPa)")
        ax.set_title(f"relative density {D:g}")
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend()
    fig.tight_layout()
    tmp = path.with_name(path.stem + ".tmp.png")
    fig.savefig(tmp, dpi=130)
    os.replace(tmp, path)


def write_slurm(args, runs, path):
    me = pathlib.Path(__file__).resolve()
    common = (f"--out {args.out.resolve()} --scene {args.scene.resolve()} --exe {pathlib.Path(args.exe).resolve()} "
              f"--paths {','.join(f'{v:g}' for v in args.paths)} "
              f"--hardening {','.join(f'{v:g}' for v in args.hardening)} "
              f"--densities {','.join(f'{v:g}' for v in args.densities)} --definition {args.definition}")
    if args.definition == "reload":
        common += (f" --preload-path {args.preload_path:g} --unload-travel {args.unload_travel:g}"
                   f" --reload-travel {args.reload_travel:g} --reload-steps {args.reload_steps}"
                   f" --onset-fraction {args.onset_fraction:g}")
    extra = (" -- " + " ".join(args.extra)) if args.extra else ""
    text = f"""#!/bin/bash
# The yield-surface sweep as a Slurm job array: one compax run per task. When all tasks are done:
#   /usr/bin/python3 {me} {common} --collect{extra}
#SBATCH --job-name=compax-yield
#SBATCH --array=0-{len(runs) - 1}
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
export OMP_NUM_THREADS=1
/usr/bin/python3 {me} {common} --task $SLURM_ARRAY_TASK_ID{extra}
"""
    tmp = path.with_suffix(".slurm.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def execute(a, jobs, what):
    """Runs (name, options) jobs --jobs at a time with a progress bar; returns {name: message} of
    the failed ones."""
    failures, t0, done = {}, time.perf_counter(), 0
    if not jobs:
        return failures
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futs = {pool.submit(run_one, a.exe, a.scene, a.out / "runs" / n, o): n for n, o in jobs}
        for fut in concurrent.futures.as_completed(futs):
            done += 1
            msg = fut.result()
            if msg:
                failures[futs[fut]] = msg
            bar = "#" * (30 * done // len(jobs))
            print(f"\r{what}: [{bar:<30}] {done}/{len(jobs)}, {len(failures)} failed, "
                  f"{time.perf_counter() - t0:.0f} s", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    return failures


def set_reload_context(a, runs):
    """What onset_row needs per run: the load time where the reload starts, and the number of
    Gauss points flowing in the preload run's last step (at the target density)."""
    a.reload_ctx = {}
    for name, theta, H, dens, pre in runs:
        d = a.out / "runs" / (name + "_preload")  # a Slurm task's own preload
        d = d if d.is_dir() else a.out / "runs" / pre[0]
        try:
            tstar = preload_time(d, dens)
            h = compax_io.read_history(d / "history.csv")
            a.reload_ctx[name] = (RELOAD_START, float(h["yielded_points"][-1]))
        except (ValueError, OSError, compax_io.OutputError):
            pass


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", type=pathlib.Path, default=ROOT / "inputs" / "case5_triaxial.yaml",
                    help="triaxial cell scene (default inputs/case5_triaxial.yaml)")
    ap.add_argument("--paths", default="0,15,30,45,60,75,90",
                    help="path directions theta in degrees (0 closed die in y, 45 isostatic, 90 only x)")
    ap.add_argument("--hardening", default="0,250,500", help="hardening moduli H (MPa)")
    ap.add_argument("--densities", default="0.85", help="target relative densities")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="parallel compax processes")
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "out" / "yield_sweep", help="output directory")
    ap.add_argument("--exe", default=str(ROOT / "build" / "compax"), help="compax executable")
    ap.add_argument("--fill-2d", type=float, default=math.pi / 4,
                    help="2D initial relative density of the mapping (default pi/4)")
    ap.add_argument("--fill-3d", type=float, default=0.48,
                    help="3D fill density it corresponds to (default 0.48, a ferrous powder)")
    ap.add_argument("--definition", choices=["density", "reload"], default="density",
                    help="yield point: state at the target density, or onset of flow on reloading")
    ap.add_argument("--preload-path", type=float, default=0.0,
                    help="reload definition: path (deg) of the compaction to the target density")
    ap.add_argument("--unload-travel", type=float, default=2e-4,
                    help="reload definition: punch travel back along the preload path (mm)")
    ap.add_argument("--reload-travel", type=float, default=0.002,
                    help="reload definition: punch travel along each probe path (mm)")
    ap.add_argument("--reload-steps", type=int, default=200,
                    help="reload definition: load steps at least over the reload (resolution of the onset)")
    ap.add_argument("--onset-fraction", type=float, default=0.1,
                    help="reload definition: onset when this fraction of the Gauss points that flowed at "
                         "the target density flow again")
    ap.add_argument("--task", type=int, help="run only the run with this index (Slurm array task)")
    ap.add_argument("--collect", action="store_true", help="run nothing; gather, plot and fit what is there")
    ap.add_argument("--slurm-only", action="store_true", help="write sweep.slurm and stop")
    ap.add_argument("extra", nargs=argparse.REMAINDER, help="compax options for every run, after --")
    a = ap.parse_args(argv)
    a.paths = numbers(a.paths, "paths")
    a.hardening = numbers(a.hardening, "hardening")
    a.densities = numbers(a.densities, "densities")
    a.extra = [o for o in a.extra if o != "--"]
    if any(not 0.0 <= t <= 90.0 for t in a.paths):
        sys.exit("yield_sweep.py: error: --paths must lie in [0, 90] degrees")
    if any(not 0.0 < d < 1.0 for d in a.densities):
        sys.exit("yield_sweep.py: error: --densities must lie in (0, 1)")
    if a.jobs < 1:
        sys.exit(f"yield_sweep.py: error: --jobs {a.jobs} must be at least 1")
    if not a.scene.is_file():
        sys.exit(f"yield_sweep.py: error: scene file '{a.scene}' does not exist")
    if a.definition == "reload" and not 0.0 <= a.preload_path <= 90.0:
        sys.exit("yield_sweep.py: error: --preload-path must lie in [0, 90] degrees")
    if a.definition == "reload" and not (a.unload_travel > 0 and a.reload_travel > 0 and 0 < a.onset_fraction <= 1):
        sys.exit("yield_sweep.py: error: --unload-travel, --reload-travel and --onset-fraction must be positive "
                 "(the fraction at most 1)")
    a.out.mkdir(parents=True, exist_ok=True)
    runs = plan(a)
    write_slurm(a, runs, a.out / "sweep.slurm")
    if a.slurm_only:
        print(f"yield_sweep.py: {a.out / 'sweep.slurm'} ({len(runs)} tasks)")
        return 0
    failures = {}
    if a.task is not None:
        if not 0 <= a.task < len(runs):
            sys.exit(f"yield_sweep.py: error: --task {a.task} is not in [0, {len(runs) - 1}]")
        name, theta, H, dens, opts = runs[a.task]
        if a.definition == "reload":
            # Its own preload: array tasks run at once, and two writing one directory would clash.
            pre = a.out / "runs" / (name + "_preload")
            msg = run_one(a.exe, a.scene, pre, opts[4])
            if not msg:
                try:
                    opts = reload_options(a, theta, H, preload_time(pre, dens))
                except (ValueError, OSError, compax_io.OutputError) as e:
                    msg = f"preload: {e}"
        else:
            msg = ""
        msg = msg or run_one(a.exe, a.scene, a.out / "runs" / name, opts)
        if msg:
            print(f"yield_sweep.py: {name} failed: {msg}", file=sys.stderr)
        return 1 if msg else 0
    if not a.collect:
        if a.definition == "reload":
            # Phase 1: the preload runs (one per H and density, shared by all probes).
            pre = {r[4][0]: r[4] for r in runs}
            for name, msg in execute(a, [(n, o) for n, (_, _, _, _, o) in pre.items()], "preload").items():
                failures.update({r[0]: f"preload {name}: {msg}" for r in runs if r[4][0] == name})
        jobs = []
        for name, theta, H, dens, opts in runs:
            if name in failures:
                continue
            if a.definition == "reload":
                try:
                    opts = reload_options(a, theta, H, preload_time(a.out / "runs" / opts[0], dens))
                except (ValueError, OSError, compax_io.OutputError) as e:
                    failures[name] = f"preload: {e}"
                    continue
            jobs.append((name, opts))
        failures.update(execute(a, jobs, "runs"))
    if a.definition == "reload":
        set_reload_context(a, runs)
    rows = collect(a, runs, failures)
    write_csv(a.out / "yield_points.csv", rows)
    tmp = a.out / "fits.json.tmp"
    json.dump(fits(rows), open(tmp, "w"), indent=1, sort_keys=True)
    os.replace(tmp, a.out / "fits.json")
    plot(rows, a.out / "yield_loci.png")
    bad = [r for r in rows if not r["converged"]]
    for r in bad:
        print(f"yield_sweep.py: {r['path']} failed: {r['message']}", file=sys.stderr)
    print(f"yield_sweep.py: {len(rows) - len(bad)} of {len(rows)} runs converged; results in {a.out}/")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
