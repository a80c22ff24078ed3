"""Two equal elastic discs stacked between rigid platens (inputs/verification/hertz_two_discs.yaml).

R = 0.25 mm, E = 2e5 MPa, nu = 0.3, frictionless, small strain, the top platen moving down by 1% of
the stack height (2D = 1 mm); P2, h_surface = 0.002.

References (Johnson, Contact Mechanics (1985), sections 4.2 and 5.6; hertz.py;
/work/shared/reference/closed-forms.md):
- disc-disc contact: Hertz line contact of two cylinders, a = sqrt(4 P R* / (pi E*)) with
  R* = R/2 and E* = E / (2 (1 - nu^2)); this is the same half-width as a disc on a rigid flat at
  the same load, hertz.half_width(P, R, E, nu);
- the disc-disc contact of equal discs has the platen contact's half-width and the same
  semi-elliptical pressure, so each disc is loaded as the single disc between two plates: the
  stack compression is 2 delta(P), delta(P) the single disc's diametral compression.

The FE stack compression is the platen travel minus the penalty penetrations of its three contacts
(top, bottom, disc-disc), as in test_hertz.py. history.csv has the platens' penetrations but no
particle-contact penetration column; max_penetration_ratio (the largest penetration over all
contact points, rigid and particle, over the halo thickness t) gives it: where it exceeds both
platens' ratios it is the disc-disc contact's own (the case here: 0.03999 against 0.03993 at the
last step), otherwise it bounds it (an error of at most 0.08% of the compression, 0.1% of P).

The scene is run as it is (one run, ~35 s): at h_surface = 0.002 the final half-width spans
a/h ~ 9 surface elements, just above the a/h >= 8 that test_hertz.py needs for its 3% bound on a
single disc; a coarser mesh would fall below it.
"""
import pytest

import compax_run
import hertz

R, E, NU = 0.25, 2.0e5, 0.3
H_SURFACE = 0.002           # the scene's mesh_h_surface
HALO = 0.1 * H_SURFACE      # halo thickness t: default -contact_halo 0.1 times h_surface (mm)
SCENE = compax_run.scene("verification/hertz_two_discs.yaml")


@pytest.fixture(scope="module")
def hist(tmp_path_factory):
    d = tmp_path_factory.mktemp("two_discs")
    compax_run.run(SCENE, d)
    return compax_run.history(d)


def disc_disc_penetration(h, i):
    """Penetration of the disc-disc contact at step i (see the module docstring)."""
    return h["max_penetration_ratio"][i] * HALO


def stack_compression(h, i):
    return (-h["top_uy"][i] - h["top_penetration"][i] - h["bottom_penetration"][i]
            - disc_disc_penetration(h, i))


def test_disc_disc_half_width_within_3_percent(hist):
    """The disc-disc contact half-width at the final load agrees with Hertz
    a = sqrt(4 P R*/(pi E*)), R* = R/2, E* = E/(2(1 - nu^2)), within 3%.

    3%: the bound test_hertz.py holds the platen contact to at a/h >= 8 (the issue tolerance); a
    converged FE width (last node in contact, interpolated) lands about 2% below Hertz
    (closed-forms.md), so 3% is that plus the discretization margin, and a contact transmitting its
    load over a visibly wrong width (a lumped or one-sided contact) fails it."""
    P = -hist["top_fy"][-1]
    # The disc-disc force is the platen force (each disc in equilibrium, frictionless). 1e-6 of P:
    # the platens balance to the Newton tolerance (1e-11 E D = 1e-6 N/mm absolute, times sqrt of
    # the node count, ~200) plus the regularizing springs (relative 1e-8); measured 2.4e-9.
    assert abs(P - hist["bottom_fy"][-1]) <= 1e-6 * P
    Rstar, Estar = R / 2.0, E / (2.0 * (1.0 - NU * NU))
    a_ref = (4.0 * P * Rstar / (3.141592653589793 * Estar)) ** 0.5
    assert abs(a_ref / hertz.half_width(P, R, E, NU) - 1.0) < 1e-12  # same as against a flat
    a = 0.5 * hist["particle_contact_width"][-1]
    a_top = 0.5 * hist["top_contact_width"][-1]
    err = a / a_ref - 1.0
    print(f"P = {P:.3f} N/mm: disc-disc a = {a:.6f} mm, Hertz {a_ref:.6f} mm, error {err:+.4f}; "
          f"a/h = {a / H_SURFACE:.1f}; platen a error {a_top / a_ref - 1.0:+.4f}")
    assert a / H_SURFACE >= 8.0
    assert abs(err) < 0.03


def test_stack_force_compression_within_2_percent(hist):
    """The stack's force-compression curve follows P(delta_stack / 2), the single disc's closed
    form (Johnson 5.6) at half the stack compression, within 2% at every step from 20% of the
    final compression on.

    2%: the issue's bound for the single disc (test_hertz.py); the closed form itself is checked
    to 0.05% (0.2% over the curve) against an independent FE code (closed-forms.md). Steps below
    20% of the final compression are skipped, as in test_hertz.py: the contacts there span fewer
    than ~4 surface elements."""
    dmax = stack_compression(hist, len(hist["step"]) - 1)
    worst, checked = 0.0, 0
    for i in range(len(hist["step"])):
        d = stack_compression(hist, i)
        if d < 0.2 * dmax:
            continue
        P = -hist["top_fy"][i]
        err = P / hertz.force(0.5 * d, R, E, NU) - 1.0
        worst = max(worst, abs(err))
        checked += 1
    last = -hist["top_fy"][-1] / hertz.force(0.5 * dmax, R, E, NU) - 1.0
    print(f"final: stack compression {dmax:.7f} mm (travel {-hist['top_uy'][-1]:.4f}), force error "
          f"{last:+.5f}; worst over {checked} steps {worst:.5f}; disc-disc penetration "
          f"{disc_disc_penetration(hist, -1):.3e} mm, platen {hist['top_penetration'][-1]:.3e} mm")
    assert checked >= 10
    assert worst < 0.02

