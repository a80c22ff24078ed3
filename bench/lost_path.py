#!/usr/bin/env python3
"""Which stage where the static path is lost (issue 24, item 2): each scene of the robust-paths
issue run with -hybrid_lost_path stabilized (the default), dynamic and explicit, one run after
another; per run the status, how far the load got, the wall time, the steps by stage, the share of
quasi-static rows and their largest force_imbalance, and for the rearrangement scene the largest
window deviation from its explicit reference (tests/integration/hybrid_curves.py).

  /usr/bin/python3 bench/lost_path.py                 # stack, hexagonal bed, rearrangement (~4 min)
  /usr/bin/python3 bench/lost_path.py --long          # also the jittered 5 x 5 bed (up to 3 x --max-wall)

Writes bench/results/lost_path.{csv,md}; docs/design.md ("Where the static path is lost") quotes it.
"""
import argparse
import csv
import json
import pathlib
import platform
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "integration"))
sys.path.insert(0, str(ROOT / "python"))
import compax_run  # noqa: E402
import die_beds  # noqa: E402
import hybrid_curves  # noqa: E402
import numpy as np  # noqa: E402

STAGES = ("stabilized", "dynamic", "explicit")


def scenes(long):
    s = [("two-disc stack to 30%", "verification/two_disc_stack.yaml", [], "top_uy"),
         ("hexagonal 4 x 4 bed to 0.97", "lattice_die.yaml", die_beds.bed("hex", 4) + ["-stop_relative_density", "0.97"],
          "relative_density"),
         ("rearrangement", "verification/rearrangement.yaml", ["-solver_mode", "hybrid"], "punch_uy")]
    if long:
        s.append(("jittered 5 x 5 bed to 0.90", "lattice_die.yaml",
                  die_beds.bed("jittered", 5) + ["-stop_relative_density", "0.90"], "relative_density"))
    return s


def deviation(h):
    ref = json.loads((ROOT / "bench" / "results" / "rearrangement_explicit_reference.json").read_text())
    _, dev = hybrid_curves.deviation_from_means(ref["window_means"], hybrid_curves.curve(h, True))
    return float(dev.max())


def measure(name, scene, opts, progress, stage, max_wall, work):
    out = work / f"{len(list(work.iterdir()))}"
    compax_run.run(compax_run.scene(scene), out, *opts, "-hybrid_lost_path", stage, "-output_fields_every", "100000",
                   "-load_max_wall_time", str(max_wall), check=False, timeout=max_wall + 600)
    try:
        h, s = compax_run.history(out), compax_run.summary(out)
    except (FileNotFoundError, StopIteration, IndexError):
        return {"scene": name, "stage": stage, "status": "no output"}
    qs = np.asarray(h["quasi_static"]) == 1
    imb = np.asarray(h["force_imbalance"])
    return {"scene": name, "stage": stage, "status": s["status"], "progress": f"{progress} {h[progress][-1]:.4g}",
            "wall": round(s["wall_time"], 1), "steps": s["steps"], "explicit_steps": s["explicit_steps"],
            "dynamic_steps": s.get("dynamic_steps", 0), "quasi_static_rows": f"{qs.sum()}/{len(qs)}",
            "max_imbalance_quasi_static": f"{imb[qs].max():.2g}" if qs.any() else "",
            "window_deviation": f"{deviation(h):.2%}" if name == "rearrangement" else "",
            "stop_reason": s["stop_reason"][:120]}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--long", action="store_true", help="also the jittered 5 x 5 bed")
    p.add_argument("--max-wall", type=float, default=900.0, help="wall-time cap of each run (s)")
    a = p.parse_args()
    rows = []
    with tempfile.TemporaryDirectory(prefix="compax-lost-path-") as tmp:
        for name, scene, opts, progress in scenes(a.long):
            for stage in STAGES:
                rows.append(measure(name, scene, opts, progress, stage, a.max_wall, pathlib.Path(tmp)))
                print(rows[-1], flush=True)
    res = ROOT / "bench" / "results"
    keys = list(dict.fromkeys(k for r in rows for k in r))
    with open(res / "lost_path.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    lines = ["## Which stage where the static path is lost (issue 24)", "",
             f"Measured {time.strftime('%Y-%m-%d')} on {platform.processor() or platform.machine()} "
             "(`/usr/bin/python3 bench/lost_path.py`; data: `bench/results/lost_path.csv`).", "",
             "| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    lines += ["| " + " | ".join(str(r.get(k, "")) for k in keys) + " |" for r in rows]
    (res / "lost_path.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
