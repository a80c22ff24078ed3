"""Hertz line contact of an elastic disc between rigid platens (inputs/verification/hertz_disc.yaml).

Reference: Johnson, Contact Mechanics (1985), sections 4.2 and 5.6 (see hertz.py): half-width
a = sqrt(4PR/(pi E*)), peak pressure p0 = 2P/(pi a), diametral compression
delta = (2P(1-nu^2)/(pi E)) (2 ln(4R/a) - 1) for a cylinder between two rigid flat plates.
The FE compression is the platen travel minus the two contacts' penalty penetrations.
"""
import math

import pytest

import compax_run
import hertz

R, E, NU = 0.25, 2.0e5, 0.3
SCENE = compax_run.scene("verification/hertz_disc.yaml")
# Three surface resolutions, the coarsest with a/h ~ 8 at the final load (a = 0.019 mm).
LEVELS = [0.0023, 0.0016, 0.0011]
HALO = 0.1 * LEVELS[0]  # absolute halo thickness of the fixed-penalty-model sequence (mm)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """The scene's own settings (halo thickness t = 10% of h_surface, as the paper recommends)."""
    out = {}
    for h in LEVELS:
        d = tmp_path_factory.mktemp(f"hertz_{h}")
        compax_run.run(SCENE, d, "-mesh_h_surface", h)
        out[h] = compax_run.history(d)
    return out


@pytest.fixture(scope="module")
def fixed_halo_runs(tmp_path_factory, runs):
    """The same refinement with the penalty model held fixed (same absolute halo t at all levels),
    so that only the discretization changes."""
    out = {LEVELS[0]: runs[LEVELS[0]]}
    for h in LEVELS[1:]:
        d = tmp_path_factory.mktemp(f"hertz_fixed_{h}")
        compax_run.run(SCENE, d, "-mesh_h_surface", h, "-contact_halo", HALO / h)
        out[h] = compax_run.history(d)
    return out


def errors(hist):
    """Relative errors of the last step: half-width, peak pressure, force at the FE compression."""
    P = -hist["top_fy"][-1]
    delta = -hist["top_uy"][-1] - hist["top_penetration"][-1] - hist["bottom_penetration"][-1]
    a = 0.5 * hist["top_contact_width"][-1]
    return {
        "a": a / hertz.half_width(P, R, E, NU) - 1.0,
        "p0": hist["top_peak_pressure"][-1] / hertz.peak_pressure(P, R, E, NU) - 1.0,
        "P": P / hertz.force(delta, R, E, NU) - 1.0,
        "a_over_h": a,
    }


def test_half_width_and_peak_pressure_within_3_percent(runs):
    """Contact half-width and peak pressure agree with Hertz within 3% once a/h >= 8 (issue tolerance)."""
    for h, hist in runs.items():
        e = errors(hist)
        print(f"h={h}: a/h={e['a_over_h'] / h:.1f} a err {e['a']:+.4f} p0 err {e['p0']:+.4f}")
        assert e["a_over_h"] / h >= 8.0
        assert abs(e["a"]) < 0.03
        assert abs(e["p0"]) < 0.03


def test_force_compression_curve_within_2_percent(runs):
    """The whole force-compression curve follows Johnson's closed form within 2%, at every level.

    Steps below 20% of the final compression are skipped: there the contact spans fewer than
    ~4 surface elements, outside the resolution the comparison is meant for."""
    for h, hist in runs.items():
        dmax = -hist["top_uy"][-1]
        worst = 0.0
        for uy, pt, pb, fy in zip(hist["top_uy"], hist["top_penetration"], hist["bottom_penetration"], hist["top_fy"]):
            delta = -uy - pt - pb
            if delta < 0.2 * dmax:
                continue
            worst = max(worst, abs(-fy / hertz.force(delta, R, E, NU) - 1.0))
        print(f"h={h}: worst force error on the curve {worst:.4f}")
        assert worst < 0.02


def test_errors_fall_with_h_surface(runs, fixed_halo_runs):
    """Each error falls as h_surface falls.

    Force and peak pressure: with the scene's own rule (t = 10% of h_surface). The half-width is
    sensitive to the penalty stiffness k/t, which that rule raises as the mesh is refined (a
    stiffer penalty narrows the zone: -3.1% at k = 10E, +2.4% at k = 0.1E at h = 0.001), so its
    discretization error is shown with the penalty model held fixed (same absolute t)."""
    e = [errors(runs[h]) for h in LEVELS]
    for key in ("P", "p0"):
        mags = [abs(x[key]) for x in e]
        print(key, mags)
        assert mags[0] > mags[1] > mags[2], key
    a = [abs(errors(fixed_halo_runs[h])["a"]) for h in LEVELS]
    print("a (fixed halo)", a)
    assert a[0] > a[1] > a[2]


def test_equilibrium_and_newton(runs):
    """Top and bottom platen reactions sum to zero within the solver tolerance at every step, and
    Newton needs at most 6 iterations per step."""
    for h, hist in runs.items():
        for top, bottom in zip(hist["top_fy"], hist["bottom_fy"]):
            # Residual tolerance 1e-11*E*D = 1e-6 N plus the regularizing springs (relative 1e-8).
            assert abs(top + bottom) <= 2e-6 + 1e-8 * abs(top)
        for fx in hist["top_fx"] + hist["bottom_fx"]:
            assert abs(fx) <= 2e-6
        assert max(hist["newton_its"]) <= 6


def test_newton_converges_quadratically(tmp_path):
    """In every load step of the default Hertz scene the residual converges quadratically once it
    is small, with no escape above round-off: for every iteration with relative residual
    e_k = |R_k|/|R_0| <= 1e-2 whose result |R_k+1| lies above the round-off floor,
    e_k+1 <= e_k^2 (measured: at most 0.16 e_k^2), and the last iteration of every step reduces
    |R| by 1e-3 or more (measured: 4e-5 or more). Linear convergence with ratio rho would give
    e_k+1 / e_k^2 = rho / e_k, 10 for rho = 0.1 at e_k = 1e-2 and more below.

    Round-off floor: the smallest last residuals of the scene are 1.7e-12 |F| (F the platen force
    of the step; double-precision sums of ~1e4 nodal forces); a residual below 10 times that,
    2e-11 |F|, is round-off, and its ratio says nothing about the rate."""
    proc = compax_run.run(SCENE, tmp_path, "-snes_monitor")
    steps = compax_run.newton_histories(proc.stdout)
    h = compax_run.history(tmp_path)
    assert len(steps) == len(h["step"])
    checked, worst, worst_last = 0, 0.0, 0.0
    for s, F in zip(steps, h["top_fy"]):
        assert len(s) - 1 <= 6
        floor = 2e-11 * abs(F)
        e = [r / s[0] for r in s]
        for k in range(len(s) - 1):
            if e[k] <= 1e-2 and s[k + 1] > floor:
                checked += 1
                worst = max(worst, e[k + 1] / e[k] ** 2)
                assert e[k + 1] <= e[k] ** 2, (k, s)
        if len(s) >= 2:
            worst_last = max(worst_last, s[-1] / s[-2])
            assert s[-1] <= 1e-3 * s[-2], s
    print(f"{checked} iterations checked: largest e_k+1/e_k^2 {worst:.3g}; largest last reduction {worst_last:.2e}")
    assert checked >= 10
