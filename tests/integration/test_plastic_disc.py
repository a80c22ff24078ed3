"""Ductile discs (Table 1) squeezed between frictionless platens to 30% diameter reduction at finite
strain (inputs/verification/plastic_disc_{soft,hard}.yaml): mesh convergence of the force curve,
the soft disc's curve against CalculiX's, Newton behaviour in plastic steps, plastic output and the
plotting command."""
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import compax_run

SOFT = compax_run.scene("verification/plastic_disc_soft.yaml")
HARD = compax_run.scene("verification/plastic_disc_hard.yaml")
LEVELS = [0.02, 0.01, 0.005]
CALCULIX = compax_run.SOURCE_DIR / "tests" / "data" / "calculix" / "plastic_disc_soft" / "force.csv"
EXPECTED_ORDER = 0.5  # of the force curve's self-convergence, see the test
sys.path.insert(0, str(compax_run.SOURCE_DIR / "python"))
import curve_study  # noqa: E402


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("plastic_study")
    rows = curve_study.main(["--scene", SOFT, "--h-surface", ",".join(map(str, LEVELS)), "--out", str(out),
                             "--exe", str(compax_run.EXE)])
    return out, rows


def test_force_curve_converges_at_the_expected_order(study):
    """Self-convergence is a rate check only (the plastic response itself is checked against the
    closed form of unit.solver_plane_strain_block). At three h_surface levels halving each time,
    with the finest as reference, an error C h^p gives d0/d1 = 2^p + 1 for the differences d_i of
    the force curves to the finest (max over the curve, relative to the peak force), so the
    observed order is p = log2(d0/d1 - 1). Expected: first order, because the contact halo scales
    with the mesh (t = 0.1 h_surface), so the penalty's compliance is an O(h) term beside the
    elements' O(h^2); asserted p >= 0.5 (measured 0.76% -> 0.28%, p = 0.78; the former check
    d1 <= d0/2 held for any p > 0). The final force alone is not in an asymptotic range
    (114.006, 114.054, 114.210 N/mm: changes of 0.04% and 0.14%, the larger at the finer pair) and
    is printed, not asserted."""
    out, rows = study
    d = [r["deviation_from_finest"] for r in rows]
    F = [-compax_run.history(out / f"run{i}")["top_fy"][-1] for i in range(len(LEVELS))]
    p = math.log2(d[0] / d[1] - 1.0) if d[0] > d[1] else float("-inf")
    print(f"curve deviation from finest {d[0]:.4%}, {d[1]:.4%}: observed order {p:.2f}; final force {F}")
    assert p >= EXPECTED_ORDER, p
    assert (out / "curves.png").stat().st_size > 10000


def test_force_curve_against_calculix(study):
    """The soft disc's force curve at the finest level lies within 1% of CalculiX's mesh-converged
    curve for the same problem at every reference point past 10% of the stroke."""
    # Reference: tests/data/calculix/plastic_disc_soft (bench/vs_calculix.py: quarter disc, CPE8R,
    # node-to-surface penalty, finest of four meshes), about 0.5% from its own converged curve past
    # 10% of the stroke by a sum of estimates (mesh trend 0.19% assuming first order, penalty
    # 0.11%, time steps 0.07%, the saw-tooth of node-to-surface contact 0.14%; its README).
    # Pointwise, relative to the reference force at each point, not to the peak: 1% of the peak
    # (1.1 N/mm) would let the first third of the curve, at 10-30 N/mm, be off by 4-10%. The first
    # 10% of the stroke (0.015 mm) is left out: the contact patch spans only a few elements of
    # either mesh there, and the curves still move with the mesh by 1-4% (past 2% of the stroke:
    # CalculiX's three coarser meshes +3.0%, -2.5%, +1.2% from its finest; compax's h_surface 0.01
    # and 0.02 +1.6% and +4.2% from its 0.005; compax 0.005 +2.0% from CalculiX).
    # Tolerance 1% (issue 29) against a measured +0.48% (at 0.017 mm; +0.16% at the end, 114.21
    # against 114.03 N/mm; 0.22% between the trends of the curves). A hardening modulus 5% higher
    # (-mat_soft_ductile_hardening_modulus 525) measures +3.93% and fails.
    out, _ = study
    ref = np.loadtxt(CALCULIX, delimiter=",", skiprows=1)
    h = compax_run.history(out / f"run{len(LEVELS) - 1}")
    stroke, force = -np.array(h["top_uy"]), -np.array(h["top_fy"])
    keep = ref[:, 0] > 0.1 * ref[-1, 0]
    dev = np.interp(ref[keep, 0], stroke, force) / ref[keep, 1] - 1.0
    k = int(np.argmax(np.abs(dev)))
    print(f"largest deviation from CalculiX past 10% of the stroke: {dev[k]:+.3%} at {ref[keep, 0][k]:.4f} mm; "
          f"at the end {force[-1]:.3f} against {ref[-1, 1]:.3f} N/mm")
    assert abs(dev[k]) <= 0.01, (dev[k], ref[keep, 0][k])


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
    """Global Newton converges quadratically in plastic steps of the hard disc, with no escape above
    round-off: in every step with flowing points the last iteration, which always starts above the
    tolerance, reduces the residual by 5e-3 or more (measured: 6.3e-4 or more), and where its result
    lies above the round-off floor it satisfies e_n <= 20 e_n-1^2 for the relative residuals
    e = |R|/|R_0| (measured: at most 8.3). Earlier iterations may be slower while plastic points
    and contact points change status (measured down to a reduction of 0.83 per iteration). At most
    8 iterations per step. Linear convergence with ratio 0.1 fails the reduction bound at every
    step.

    Round-off floor: the smallest last residuals are 1.5e-12 |F| (F the platen force of the step);
    below 10 times that, 2e-11 |F|, a residual is round-off and its ratio says nothing about the
    rate. The residual histories are printed to the test log."""
    proc = compax_run.run(HARD, tmp_path, "-snes_monitor")
    steps = compax_run.newton_histories(proc.stdout)
    hist = compax_run.history(tmp_path)
    assert len(steps) == len(hist["step"])
    plastic, checked, worst, worst_last = 0, 0, 0.0, 0.0
    for s, yielded, F in zip(steps, hist["yielded_points"], hist["top_fy"]):
        assert len(s) - 1 <= 8
        if yielded == 0 or len(s) < 2:
            continue
        print(" ".join(f"{r:.2e}" for r in s))
        plastic += 1
        worst_last = max(worst_last, s[-1] / s[-2])
        assert s[-1] <= 5e-3 * s[-2], s
        if s[-1] > 2e-11 * abs(F):
            checked += 1
            c = (s[-1] / s[0]) / (s[-2] / s[0]) ** 2
            worst = max(worst, c)
            assert c <= 20.0, s
    print(f"plastic steps {plastic}, last iterations above round-off {checked}: largest e_n/e_n-1^2 "
          f"{worst:.3g}, largest last reduction {worst_last:.2e}")
    assert plastic >= 100 and checked >= 50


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
