#!/usr/bin/env python3
"""Cost against the number of particles (issue 24, item 5): the square lattices of
inputs/lattice_die.yaml at N x N = 16, 64, 144 and 256 soft ductile discs pressed to relative
density 0.85, default solver settings, one run after another.

Per run: particles, dofs, outcome, wall time and wall per particle, accepted steps (explicit steps
apart), Newton iterations, the time spent in each stage (the wall_time increments of history.csv's
rows, summed by the row's stage), the time split of summary.json, and from -log_view the time in
the factorisation (MatLUFactorNum + MatCholFctrNum, the numeric part) and in the symbolic
factorisation. Each run is capped at --max-wall seconds (-load_max_wall_time: the run stops at the
end of a step with its output written, and the table says so with the density reached).

Writes bench/results/scaling.{json,csv,md,png} (the png: wall time against particles, log-log, with
the slope-1 line through the smallest run) and the section of docs/benchmarks.md; --from-json
rewrites the table, notes and plot from scaling.json without running anything.
  /usr/bin/python3 bench/scaling.py [--sizes 4,8,12,16] [--max-wall 900] [--from-json]
"""
import argparse
import json
import pathlib
import re
import sys
import tempfile

import benchlib

sys.path.insert(0, str(benchlib.ROOT / "python"))
import lattice_die  # noqa: E402

SCENE = "lattice_die.yaml"
STAGES = ["implicit", "stabilized", "dynamic", "explicit"]
FACTOR_NUM = ("MatLUFactorNum", "MatCholFctrNum")
FACTOR_SYM = ("MatLUFactorSym", "MatCholFctrSym")


def log_view_times(path):
    """{event: max time (s)} of a -log_view file (the event lines of its summary table)."""
    times = {}
    for line in pathlib.Path(path).read_text().splitlines():
        f = line.split()
        if len(f) > 4 and re.fullmatch(r"[A-Z]\w+", f[0]) and re.fullmatch(r"\d+", f[1]):
            try:
                times[f[0]] = times.get(f[0], 0.0) + float(f[3])
            except ValueError:
                pass
    return times


def stage_times(history):
    """Wall seconds by stage: each row's wall_time increment goes to the row's stage."""
    out, last = dict.fromkeys(STAGES, 0.0), 0.0
    for t, stage in zip(history["wall_time"], history["stage"]):
        out[stage] = out.get(stage, 0.0) + t - last
        last = t
    return out


def run(n, max_wall):
    outdir = pathlib.Path(tempfile.mkdtemp(prefix=f"compax-scaling-{n}-"))
    log = outdir / "log_view.txt"
    opts = lattice_die.options(n) + ["-load_max_wall_time", str(max_wall), "-log_view", f":{log}"]
    m = benchlib.measure(SCENE, opts, outdir=outdir, allow_failure=True)
    s, h = m["summary"], m["history"]
    ev = log_view_times(log) if log.is_file() else {}
    st = stage_times(h)
    split = s.get("time_split", {})
    row = {"particles": n * n, "dofs": s["dofs"], "status": s["status"],
           "density": h["relative_density"][-1], "wall": m["wall"], "wall_per_particle": m["wall"] / (n * n),
           "steps": s["steps"], "explicit_steps": s["explicit_steps"], "newton": s["newton_iterations"],
           "newton_per_step": s["newton_iterations"] / max(1, s["steps"] - s["explicit_steps"]),
           "switches": s["stage_switches"],
           # summary.json counts quasi-static rows once the robust-paths work lands (issue 24)
           "quasi_static_share": f"{s['quasi_static_rows'] / max(1, s['rows']):.0%}" if "quasi_static_rows" in s else "n/a",
           "factor_num": sum(ev.get(e, 0.0) for e in FACTOR_NUM),
           "factor_sym": sum(ev.get(e, 0.0) for e in FACTOR_SYM),
           "assembly": split.get("assembly", 0.0), "contact": split.get("contact", 0.0) +
           split.get("contact_search", 0.0), "linear_solve": split.get("linear_solve", 0.0),
           "stop": s["stop_reason"]}
    for k in STAGES:
        row[f"t_{k}"] = st.get(k, 0.0)
    print({k: v for k, v in row.items() if k != "stop"}, "|", row["stop"], flush=True)
    return row


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    p = [r["particles"] for r in rows]
    w = [r["wall"] for r in rows]
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.loglog(p, w, "o-", label="compax (default settings)")
    for r in rows:
        if r["status"] != "completed":  # stopped by the wall-time cap: a lower bound
            ax.plot(r["particles"], r["wall"], "v", color="C3", ms=9)
            ax.annotate(f"capped at\ndensity {r['density']:.3f}", (r["particles"], r["wall"]), fontsize=7,
                        textcoords="offset points", xytext=(-20, -28))
    ax.loglog(p, [w[0] * x / p[0] for x in p], "k--", lw=0.8, label="linear in particles")
    ax.set_xlabel("particles")
    ax.set_ylabel("wall time (s)")
    ax.set_title("N x N lattice die to relative density 0.85")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def notes(rows, max_wall):
    per = [r["wall_per_particle"] for r in rows]
    capped = [r for r in rows if r["status"] != "completed"]
    big = max(rows, key=lambda r: r["particles"])
    text = f"""Runs one after another, default solver settings, each capped at {max_wall:g} s
(`-load_max_wall_time`). Wall per particle varies by {max(per) / min(per):.1f}x across the sizes (the
requirement: within 3x){'; a run the cap stopped did not reach 0.85, so its wall per particle is a lower bound' if capped else ''}.
Stage times are the wall_time increments of history.csv's rows by their stage; the factorisation
times are -log_view's. Where the time of the largest run ({big['particles']} particles) goes:
{big['steps']} steps against {rows[0]['steps']} for {rows[0]['particles']} particles ({big['explicit_steps']} of them explicit),
{big['t_stabilized']:.0f} s of {big['wall']:.0f} in stabilized stages, {big['t_explicit']:.0f} s in explicit ones; of the whole
run {big['linear_solve']:.0f} s in linear solves, {big['factor_num']:.0f} s of them numeric factorisation, and
{big['assembly']:.0f} s in assembly. Stop reasons: {'; '.join(f"{r['particles']}: {r['stop']}" for r in rows)}.
Plot: bench/results/scaling.png."""
    return text


COLUMNS = [("particles", "particles", ""), ("dofs", "dofs", ""), ("status", "outcome", ""),
           ("density", "density", ".3f"), ("wall", "wall (s)", ".1f"), ("wall_per_particle", "wall/particle (s)", ".2f"),
           ("steps", "steps", ""), ("explicit_steps", "explicit steps", ""), ("newton", "Newton its", ""),
           ("newton_per_step", "Newton/step", ".1f"), ("switches", "stage switches", ""),
           ("quasi_static_share", "quasi-static rows", ""),
           ("t_implicit", "implicit (s)", ".1f"), ("t_stabilized", "stabilized (s)", ".1f"),
           ("t_dynamic", "dynamic (s)", ".1f"), ("t_explicit", "explicit (s)", ".1f"),
           ("assembly", "assembly (s)", ".1f"), ("contact", "contact (s)", ".1f"),
           ("linear_solve", "linear solve (s)", ".1f"), ("factor_num", "numeric factor. (s)", ".1f"),
           ("factor_sym", "symbolic factor. (s)", ".1f")]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", default="4,8,12,16", help="lattice sizes N (N x N discs)")
    ap.add_argument("--max-wall", type=float, default=900.0, help="wall-time cap of each run (s)")
    ap.add_argument("--from-json", action="store_true", help="rewrite the outputs from bench/results/scaling.json")
    a = ap.parse_args(argv)
    store = benchlib.RESULTS / "scaling.json"
    if a.from_json:
        saved = json.loads(store.read_text())
        rows, max_wall = saved["rows"], saved["max_wall"]
    else:
        rows, max_wall = [run(int(n), a.max_wall) for n in a.sizes.split(",")], a.max_wall
        store.write_text(json.dumps({"max_wall": max_wall, "rows": rows}, indent=1) + "\n")
    plot(rows, benchlib.RESULTS / "scaling.png")
    benchlib.write_study("scaling", "Cost against the number of particles: lattice dies to density 0.85 (issue 24)",
                         rows, COLUMNS, notes(rows, max_wall))
    return rows


if __name__ == "__main__":
    main()
