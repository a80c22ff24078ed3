"""Case study 1 (issue 4; the paper's Figs 3-4), a study (ctest label `study`): requirement "the
fine and coarse punch-force curves lie within 10% of the very fine one, and the very coarse one
within 15%", the paper's own bounds.

python/case_study.py case1 runs the four meshes of inputs/case1_mesh_*.yaml (very fine: 81.6k
dofs, the fine mesh refined by 2 everywhere) to relative density 0.92 and writes deviation.csv:
max |F - F_very_fine| over the travel, relative to the largest very fine force. The bounds are
asserted on the quasi-static rows (a hybrid run's explicit-stage rows oscillate about the
quasi-static curve: curve_study.py); the all-rows deviation is printed beside them.

Set COMPAX_CASE1_DIR to a study output directory (e.g. out/case1) to reuse its completed runs;
without it every run is repeated in a temporary directory (about an hour on two cores).
"""
import csv
import json
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "integration"))
import compax_run  # noqa: E402

BOUND = {"very_coarse": 0.15, "coarse": 0.10, "fine": 0.10}


def test_case1_mesh_deviations_within_the_papers_bounds(tmp_path):
    out = pathlib.Path(os.environ.get("COMPAX_CASE1_DIR", tmp_path / "case1"))
    proc = subprocess.run([sys.executable, str(ROOT / "python" / "case_study.py"), "case1", "--out", str(out),
                           "--exe", str(compax_run.EXE), "--jobs", "2"],
                          capture_output=True, text=True, timeout=7000)
    print(proc.stdout)
    assert proc.returncode == 0, proc.stderr
    with open(out / "deviation.csv", newline="") as f:
        rows = {r["label"]: r for r in csv.DictReader(f)}
    assert sorted(rows) == sorted(list(BOUND) + ["very_fine"])
    for i, label in enumerate(["very_coarse", "coarse", "fine", "very_fine"]):
        with open(out / f"run{i}" / "summary.json") as f:
            s = json.load(f)
        # Every mesh reaches the scene's target density (the run's stop), none stops early.
        assert s["status"] == "completed", (label, s["stop_reason"])
        h = compax_run.history(out / f"run{i}")
        assert h["relative_density"][-1] >= 0.92, label
        assert (out / f"eps_{label}.png").is_file()
    for label, bound in BOUND.items():
        dev = float(rows[label]["deviation_quasi_static"])
        print(f"{label}: {100 * dev:.2f}% (all rows {100 * float(rows[label]['deviation_from_finest']):.2f}%)")
        assert dev <= bound, f"{label}: {100 * dev:.2f}% from the very fine curve, bound {100 * bound:.0f}%"
    assert (out / "curves.png").is_file()
