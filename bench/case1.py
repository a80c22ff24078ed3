#!/usr/bin/env python3
"""Case study 1 (issue 4): the four mesh levels of inputs/case1_mesh_*.yaml to relative density
0.92: wall time, steps (explicit ones among them), Newton iterations, the time split (contact
search, contact laws, assembly, linear solve) and each curve's deviation from the very fine one;
the four curves in bench/results/case1.png.

  bench/case1.py [--out DIR] [--jobs N]

The runs are those of `python/case_study.py case1` (default --out out/case1, whose completed runs
are reused: delete a run's directory to time it again). --jobs 2 runs two meshes at once, which
costs each some speed (they share memory bandwidth); the table says which was used.
"""
import argparse
import json
import pathlib
import shutil
import sys

import benchlib

sys.path.insert(0, str(benchlib.ROOT / "python"))
import case_study  # noqa: E402

LEVELS = ["very_coarse", "coarse", "fine", "very_fine"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=str(benchlib.ROOT / "out" / "case1"), help="study directory")
    ap.add_argument("--jobs", type=int, default=1, help="runs at once (default 1)")
    a = ap.parse_args(argv)
    study = {r["label"]: r for r in case_study.main(["case1", "--out", a.out, "--jobs", str(a.jobs)])}
    rows = []
    for i, label in enumerate(LEVELS):
        with open(f"{a.out}/run{i}/summary.json") as f:
            s = json.load(f)
        ts, wall = s["time_split"], s["wall_time"]
        rows.append({"level": label, "dofs": s["dofs"], "steps": s["steps"], "explicit": s["explicit_steps"],
                     "switches": s["stage_switches"], "newton": s["newton_iterations"], "wall": wall,
                     "search": ts["contact_search"] / wall, "contact": ts["contact"] / wall,
                     "assembly": ts["assembly"] / wall, "solve": ts["linear_solve"] / wall,
                     "dev": study[label]["deviation_quasi_static"], "dev_all": study[label]["deviation_from_finest"]})
    cols = [("level", "mesh", ""), ("dofs", "dofs", ""), ("steps", "steps", ""), ("explicit", "explicit steps", ""),
            ("switches", "stage switches", ""), ("newton", "Newton its", ""), ("wall", "wall (s)", ".0f"),
            ("search", "contact search", ".1%"), ("contact", "contact laws", ".1%"), ("assembly", "cells", ".1%"),
            ("solve", "linear solve", ".1%"), ("dev", "deviation (quasi-static rows)", ".2%"),
            ("dev_all", "deviation (all rows)", ".2%")]
    parts = {"search": "contact search", "contact": "contact laws", "assembly": "cells", "solve": "linear solve"}
    top = sorted({parts[max(parts, key=lambda k: r[k])] for r in rows})
    where = pathlib.Path(a.out).resolve()
    where = where.relative_to(benchlib.ROOT) if benchlib.ROOT in where.parents else where
    notes = f"""Largest share of the wall time: {" / ".join(top)}. Scenes `inputs/case1_mesh_{{very_coarse,coarse,fine,very_fine}}.yaml`: 8 hard + 8 soft
ductile discs in the die, frictionless, default `-solver_mode hybrid`, to relative density 0.92.
Shares are of the run's wall time (`summary.json` `time_split`). Deviation: max |F - F_ref| over
the punch travel relative to the largest very fine force; quasi-static rows exclude explicit-stage
rows (python/curve_study.py). The paper's bounds: 10% for fine and coarse, 15% for very coarse
(asserted by tests/study/test_case1.py). Runs reused from `{where}` keep the time of the build and
load that made them: delete the run directories to time them all together (--jobs {a.jobs} now)."""
    # The four punch-force curves (the paper's Fig. 4) beside the table.
    shutil.copyfile(pathlib.Path(a.out) / "curves.png", benchlib.RESULTS / "case1.png")
    benchlib.write_study("case1", "Case study 1 (issue 4): mesh levels to density 0.92", rows, cols, notes)


if __name__ == "__main__":
    main()
