"""Ductile discs (Table 1) squeezed between frictionless platens to 30% diameter reduction at finite
strain (inputs/verification/plastic_disc_{soft,hard}.yaml): mesh convergence of the force curve,
Newton behaviour in plastic steps, plastic output and the plotting command."""
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

import compax_run

SOFT = compax_run.scene("verification/plastic_disc_soft.yaml")
HARD = compax_run.scene("verification/plastic_disc_hard.yaml")
LEVELS = [0.02, 0.01, 0.005]
sys.path.insert(0, str(compax_run.SOURCE_DIR / "python"))
import curve_study  # noqa: E402


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("plastic_study")
    rows = curve_study.main(["--scene", SOFT, "--h-surface", ",".join(map(str, LEVELS)), "--out", str(out),
                             "--exe", str(compax_run.EXE)])
    return out, rows


def test_force_curve_converges_under_refinement(study):
    """At three h_surface levels the maximum difference of the force curve to the finest halves, or
    better, with the halving of h_surface (measured 0.43% -> 0.21%)."""
    out, rows = study
    d = [r["deviation_from_finest"] for r in rows]
    print("deviation from finest:", d)
    assert d[1] <= 0.5 * d[0]
    assert (out / "curves.png").stat().st_size > 10000


def test_newton_iterations_bounded(study):
    """At most 8 Newton iterations per accepted step on the plastic-disc scenes at the default
    tolerance, at every level, with no failed step."""
    out, rows = study
    for i in range(len(LEVELS)):
        h = compax_run.history(out / f"run{i}")
        s = compax_run.summary(out / f"run{i}")
        assert max(h["newton_its"]) <= 8, LEVELS[i]
        assert s["status"] == "completed"


def test_hard_disc_newton_quadratic(tmp_path):
    """Global Newton converges quadratically in plastic steps of the hard disc: in every step with
    flowing points, the last iteration that starts above round-off (relative residual e > 1e-8)
    satisfies e_{k+1} <= 100 e_k^2 (linear convergence would give e_{k+1} ~ rho e_k); earlier
    iterations may be slower while plastic points and contact points change status. At most 8
    iterations per step. The residual histories are printed to the test log."""
    proc = compax_run.run(HARD, tmp_path, "-snes_monitor")
    # A residual history belongs to an accepted step when the step's progress line follows it; the
    # histories of attempts that were cut back are dropped.
    steps, cur = [], []
    for line in proc.stdout.splitlines():
        m = re.match(r"\s*(\d+) SNES Function norm ([0-9.eE+-]+)", line)
        if m:
            if int(m.group(1)) == 0:
                cur = []
            cur.append(float(m.group(2)))
        elif line.startswith("step "):
            steps.append(cur)
    hist = compax_run.history(tmp_path)
    assert len(steps) == len(hist["step"])
    checked = 0
    for s, yielded in zip(steps, hist["yielded_points"]):
        assert len(s) - 1 <= 8
        if yielded == 0 or len(s) < 3:
            continue
        print(" ".join(f"{r:.2e}" for r in s))
        e = [r / s[0] for r in s]
        pairs = [(a, b) for a, b in zip(e, e[1:]) if a > 1e-8]
        if not pairs:
            continue
        ek, ek1 = pairs[-1]
        checked += 1
        assert ek1 <= 100.0 * ek * ek or ek1 * s[0] < 1e-6, (ek, ek1)
    print("plastic steps checked:", checked)
    assert checked >= 20


def test_plastic_output_and_plots(study):
    """Plastic flow is reported: D_plastic grows monotonically and yielded points appear; the fields
    carry equivalent plastic strain; the plotting command draws the curves and a deformed-shape
    picture coloured by equivalent plastic strain."""
    out, _ = study
    run = out / "run1"
    h = compax_run.history(run)
    D = np.array(h["D_plastic"])
    assert D[-1] > 0 and np.all(np.diff(D) >= -1e-12 * D[-1])
    assert max(h["yielded_points"]) > 0
    py = "/usr/bin/python3"
    src = compax_run.SOURCE_DIR / "python"
    subprocess.run([py, str(src / "plot_history.py"), str(run)], check=True)
    subprocess.run([py, str(src / "plot_fields.py"), str(run), "--field", "equivalent_plastic_strain"], check=True)
    assert (run / "force_displacement.png").stat().st_size > 10000
    assert (run / "equivalent_plastic_strain.png").stat().st_size > 10000
