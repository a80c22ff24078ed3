"""Hybrid implicit/explicit solution (issue 5, item 4), a study (ctest label `study`, about 20
minutes): requirement "where the quasi-static path is lost, -solver_mode hybrid switches to the
explicit stage and back to Newton and completes the run; its punch force agrees within 5% with an
always-explicit reference run, it is at least 10 times faster than that reference, and it keeps
the energy balance within 2%". The hybrid tries a stabilized stage (Newton with nodal dashpots,
-hybrid_stabilization) before an explicit one; before those stages it was 1.04 times faster
(354 s explicit, 341 s hybrid), with them about 12 times (bench/hybrid.py has the record).

Scene: inputs/verification/rearrangement.yaml (a frictionless column of three soft discs buckles and
rearranges beside a large soft disc that carries the load; see its comment block). -solver_mode
implicit stops there when the punch meets the column's top disc (travel 0.005 mm).

Reference: -solver_mode explicit at the stable increment, no mass scaling and no damping (the
physical dynamics at a punch speed of 100 mm/s). Its convergence towards the quasi-static limit is
checked against a second explicit run with 3.8x the mass (-explicit_mass_scaling_dt 4e-9, about
twice the stable increment): inertial effects scale with the mass, so the unscaled run's own error
is about the difference between the two over 2.8 (test_reference_is_converged).

The 10x figure is a wall-time ratio of two runs made back to back on the same machine, so both see
the same load; it is a study-label test (never run by ./test.sh), as timing in the default suite
would be.

Force curves are compared at matching punch travel as means over windows of 0.0025 mm (25 us at
100 mm/s): the explicit force carries elastic ringing (the large disc's fundamental period is about
2 D / c = 0.6 us, the small discs' 0.2 us) which a window of 40 or more periods averages out, while
20 windows over the 0.05 mm travel still resolve the rearrangement (6 windows, 0.005 to 0.02 mm).
Only windows whose reference mean is above 20% of the largest window mean are compared (the force
is then well above the ringing). For the hybrid run the curve of its implicit and stabilized rows
is used: they are the (dashpot-)balanced states; the explicit rows in between are transients at a
held punch position.
"""
import pathlib
import re
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "integration"))
import compax_run  # noqa: E402
from hybrid_curves import curve, deviation  # noqa: E402

SCENE = compax_run.scene("verification/rearrangement.yaml")
FAST = ["-output_fields_every", "100000"]   # fields are not needed; the same in every run
# A record every 20 explicit steps (4e-8 s) samples the ringing at a few points per period, so
# that the window means are means of the signal, not of an aliased sample of it.
EXPLICIT = ["-solver_mode", "explicit", "-explicit_output_every", "20"]


@pytest.fixture(scope="module")
def implicit(tmp_path_factory):
    out = tmp_path_factory.mktemp("rearrangement_implicit")
    proc = compax_run.run(SCENE, out, "-solver_mode", "implicit", *FAST, check=False)
    return proc, out


@pytest.fixture(scope="module")
def pair(tmp_path_factory):
    """The explicit reference and the hybrid run, back to back (the machine is shared: the speed
    ratio is measured on two runs under the same load)."""
    ref = tmp_path_factory.mktemp("rearrangement_explicit")
    compax_run.run(SCENE, ref, *EXPLICIT, *FAST, timeout=3600)
    hyb = tmp_path_factory.mktemp("rearrangement_hybrid")
    proc = compax_run.run(SCENE, hyb, "-solver_mode", "hybrid", *FAST, timeout=3600)
    return {"ref": (compax_run.history(ref), compax_run.summary(ref)),
            "hyb": (compax_run.history(hyb), compax_run.summary(hyb)), "hyb_stdout": proc.stdout}


@pytest.fixture(scope="module")
def scaled(tmp_path_factory):
    out = tmp_path_factory.mktemp("rearrangement_explicit_scaled")
    compax_run.run(SCENE, out, *EXPLICIT, "-explicit_mass_scaling_dt", "4e-9", *FAST, timeout=3600)
    return compax_run.history(out), compax_run.summary(out)


def test_implicit_alone_stops(implicit):
    """-solver_mode implicit exits non-zero with the load-step-failed error once the punch meets
    the column's top disc, before the end of the load."""
    proc, out = implicit
    assert proc.returncode != 0
    err = [line for line in proc.stderr.splitlines() if line.startswith("compax: error:")]
    assert err and err[0].startswith("compax: error: load step at t = "), proc.stderr[-2000:]
    assert "failed (" in err[0]
    t_stop = float(re.match(r"compax: error: load step at t = ([0-9.eE+-]+)", err[0]).group(1))
    print("implicit stops at t =", t_stop, err[0])
    s = compax_run.summary(out)
    assert s["status"] == "stopped"
    # The top disc is met at a travel of 0.005 mm, t = 7e-5 s (ramp to 100 mm/s over 4e-5 s):
    # the stop must come at that event, not at some other difficulty later on (bounds: the event
    # +- 10 us, 0.001 mm of travel).
    assert 6.0e-5 < t_stop < 8.0e-5


def test_hybrid_completes_and_switches(pair):
    """-solver_mode hybrid completes the run; every stage change is logged on stdout (entries to a
    stabilized or explicit stage, and the ends of stabilized stages: as many as summary.json's
    stage_switches, at least one), and the history's stage column shows the change from implicit
    to the stage that took over. Which stage that is depends on the path: since the stabilized
    stages came in, it is a stabilized one (measured: 7 switches, no explicit step)."""
    h, s = pair["hyb"]
    assert s["status"] == "completed", s["stop_reason"]
    out = pair["hyb_stdout"]
    entries = re.findall(r"compax: t = \S+: .*switching to the (stabilized|explicit) stage", out)
    ends = re.findall(r"compax: t = \S+: dashpot forces \S+ of the rigid-body forces, back to Newton", out)
    print("stage switches:", s["stage_switches"], "entries:", " ".join(entries), "stabilized ends:", len(ends),
          "explicit steps:", s["explicit_steps"])
    assert s["stage_switches"] >= 1 and len(entries) + len(ends) == s["stage_switches"]
    st = h["stage"]
    ups = [i for i in range(1, len(st)) if st[i - 1] == "implicit" and st[i] != "implicit"]
    assert ups, "no switch in the stage column"
    print("first switch at t =", h["time"][ups[0] - 1], "to", st[ups[0]])
    assert h["time"][-1] == pytest.approx(5.2e-4)


def test_reference_is_converged(pair, scaled):
    """The explicit reference's inertial error, estimated in every window from the run with k times
    its mass as |F_k - F_1| / (k - 1) (inertial forces grow in proportion to the mass; k = 3.8), is
    at most 2.5%: half the hybrid's tolerance, so that a deviation of the hybrid past 5% is the
    hybrid's."""
    ref, _ = pair["ref"]
    h, s = scaled
    k = 1.0 + s["added_mass_percent"] / 100.0
    assert k > 2.0, "the scaled run must carry clearly more mass"
    u, dev = deviation(curve(ref), curve(h))
    est = dev / (k - 1.0)
    print(f"reference vs {k:.2f}x mass, per window:", " ".join(f"{x:.3f}" for x in dev))
    assert est.max() <= 0.025, f"estimated {est.max():.3f} in the window at {u[est.argmax()]:.4f} mm"


def test_hybrid_force_matches_explicit_reference(pair):
    """The hybrid's punch force agrees within 5% with the explicit reference in every window past
    20% of the peak (the requirement's figure)."""
    ref, _ = pair["ref"]
    hyb, _ = pair["hyb"]
    u, dev = deviation(curve(ref), curve(hyb, quasi_static_only=True))
    print("hybrid vs reference, per window:", " ".join(f"{x:.3f}" for x in dev))
    assert dev.max() <= 0.05, f"max {dev.max():.3f} in the window at {u[dev.argmax()]:.4f} mm"


def test_hybrid_is_ten_times_faster(pair):
    """The explicit reference's wall time (summary.json) is at least 10 times the hybrid's (the
    requirement's figure; measured 12.5 with the two runs back to back)."""
    (_, sr), (_, sh) = pair["ref"], pair["hyb"]
    ratio = sr["wall_time"] / sh["wall_time"]
    print(f"wall time: explicit {sr['wall_time']:.1f} s, hybrid {sh['wall_time']:.1f} s, ratio {ratio:.2f}")
    assert ratio >= 10.0


def test_hybrid_energy_balance(pair):
    """The hybrid run's energy_error is below 2% at the end and at every row where W_ext exceeds 1%
    of its final value (before that both sides of the balance are round-off sized)."""
    h, _ = pair["hyb"]
    err, w = np.asarray(h["energy_error"]), np.asarray(h["W_ext"])
    rows = w > 0.01 * w[-1]
    print(f"energy_error: end {err[-1]:.4f}, max {err[rows].max():.4f} at t = "
          f"{np.asarray(h['time'])[rows][err[rows].argmax()]:.4e}")
    assert err[-1] < 0.02
    assert err[rows].max() < 0.02
