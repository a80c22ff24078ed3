"""Explicit dynamic stage (-solver_mode explicit: central differences, HRZ-lumped mass): requirement
"the explicit stage conserves energy and momentum, its stable increment estimate is sharp, and with
mass scaling it reproduces the quasi-static (implicit) solution"; plus the implicit energy balance.

Scenes: inputs/verification/bouncing_disc.yaml (one elastic disc bouncing between fixed platens,
15 impacts), inputs/verification/head_on_collision.yaml (two equal elastic discs at -/+v),
inputs/verification/plastic_disc_soft.yaml (a J2 disc squeezed by 30% of D, coarsened here).
An impact is a row where a platen force becomes non-zero after being zero.
"""
import math
import sys

import numpy as np
import pytest

import compax_run

sys.path.insert(0, str(compax_run.SOURCE_DIR / "python"))
import compax_io  # noqa: E402

BOUNCE = compax_run.scene("verification/bouncing_disc.yaml")
COLLISION = compax_run.scene("verification/head_on_collision.yaml")
PLASTIC = compax_run.scene("verification/plastic_disc_soft.yaml")

R = 0.25                 # disc radius (mm), all scenes
RHO = 7.9e-9             # steel_elastic density (t/mm^3), inputs/materials.yaml
V = 5000.0               # launch speed (mm/s) in bouncing_disc.yaml and head_on_collision.yaml
H_SURFACE = 0.03         # mesh_h_surface of both elastic scenes (mm)
MASS = RHO * math.pi * R * R          # mass of one disc per mm of thickness (t/mm)
E0 = 0.5 * MASS * V * V               # its kinetic energy 1/2 rho pi R^2 v^2 (N.mm/mm)

# Plastic disc coarsened for run time (h_surface 0.04 = 40 P2 edges on the circle); the travel of
# the top platen is 0.15 mm over the load time 1 s.
PLASTIC_MESH = ["-mesh_h_surface", 0.04, "-mesh_h_interior", 0.08]
TRAVEL = 0.15
MASS_SCALING_DT = 2e-5
NO_FIELDS = ["-output_fields_every", 1000000]   # fields only at the end (output time)


def impacts(h, body):
    f = np.array(h[f"{body}_fy"]) != 0.0
    return int(f[0]) + int(np.sum(f[1:] & ~f[:-1]))


def total_energy(h):
    return np.array(h["E_kin"]) + np.array(h["E_strain"]) + np.array(h["E_contact"])


@pytest.fixture(scope="module")
def bounce(tmp_path_factory):
    d = tmp_path_factory.mktemp("bouncing_disc")
    compax_run.run(BOUNCE, d)
    return compax_run.history(d)


@pytest.fixture(scope="module")
def collision(tmp_path_factory):
    d = tmp_path_factory.mktemp("head_on_collision")
    compax_run.run(COLLISION, d)
    return d, compax_run.history(d)


@pytest.fixture(scope="module")
def plastic_implicit(tmp_path_factory):
    # -load_dt_max 0.002 (>= 500 steps, <= 0.0003 mm of travel per step): the comparison below
    # interpolates this curve linearly between its steps, and at each surface node that enters
    # contact the curve has a kink (on this mesh the force rises ~1 N within 0.0005 mm). With the
    # adaptive default (152 steps, up to 0.0005 mm at those kinks) the interpolation alone is off
    # by up to 1.3%, which is the reference's error, not the explicit stage's.
    d = tmp_path_factory.mktemp("plastic_implicit")
    compax_run.run(PLASTIC, d, *PLASTIC_MESH, "-solver_mode", "implicit", "-load_dt_max", 0.002, *NO_FIELDS)
    return compax_run.history(d)


@pytest.fixture(scope="module")
def plastic_explicit(tmp_path_factory):
    d = tmp_path_factory.mktemp("plastic_explicit")
    compax_run.run(PLASTIC, d, *PLASTIC_MESH, "-solver_mode", "explicit",
                   "-explicit_mass_scaling_dt", MASS_SCALING_DT, "-explicit_output_every", 50, *NO_FIELDS)
    return d, compax_run.history(d)


def test_bouncing_disc_conserves_energy(bounce):
    """An undamped elastic disc bouncing between fixed platens keeps E_kin + E_strain + E_contact
    within 1% of its initial 1/2 m v^2 over at least 10 impacts, starting from the exact mass of
    its mesh."""
    h = bounce
    n_top, n_bottom = impacts(h, "top"), impacts(h, "bottom")
    print("impacts top, bottom:", n_top, n_bottom)
    assert n_top + n_bottom >= 10
    # Initial kinetic energy (first row, step 20, in free flight: the disc reaches the bottom
    # platen at t = 1e-6 s, step ~700) against 1/2 rho pi R^2 v^2. HRZ lumping keeps the total
    # mass, which is rho times the mesh area (the P2 Jacobian is quadratic, integrated exactly),
    # so the only error is the area of the curved P2 boundary: each quadratic arc through 3 points
    # of the circle lies inside it, by x^2 (a^2 - x^2) / (8 R^3) (a: half chord), a deficit of
    # theta^4/480 of pi R^2 with theta = 2 pi / n_edges (straight edges would lose theta^2/6,
    # 2.4e-3). The mesher puts ~2 pi R / h_surface edges on the circle (52 here: theta = 0.121,
    # measured deficit 4.44e-7 = theta^4/480); theta <= 1.1 h/R allows 10% in its rounding.
    theta = 1.1 * H_SURFACE / R
    deficit = 1.0 - h["E_kin"][0] / E0
    print(f"initial E_kin {h['E_kin'][0]:.10g}, 1/2 rho pi R^2 v^2 {E0:.10g}, deficit {deficit:.3g}")
    assert 0.0 <= deficit <= theta ** 4 / 480.0 + 1e-12
    # Energy: central differences are symplectic, so with a fixed increment the energy oscillates
    # without drift; each impact changes the increment (contact stiffness) and leaves an error of
    # order (omega dt)^2 of the contact mode's energy. Measured: 0.07% over 15 impacts; the 1% is
    # the requirement's bound (an increment above the stable limit exceeds it within an impact:
    # see test_stable_dt_estimate).
    drift = np.abs(total_energy(h) - h["E_kin"][0]) / h["E_kin"][0]
    print(f"max |E_kin + E_strain + E_contact - E0| / E0 = {drift.max():.3g}, "
          f"max energy_error = {max(h['energy_error']):.3g}")
    assert drift.max() < 0.01
    # The solver's own balance (W_ext = 0, no dissipation: the same quantity): the same bound.
    assert max(h["energy_error"]) < 0.01
    assert max(h["D_damping"]) == 0.0 and max(h["W_ext"]) == 0.0


def test_head_on_collision_conserves_momentum(collision):
    """Two equal elastic discs colliding head-on at -/+v keep their total momentum (zero) to round-off
    and separate after an elastic impact."""
    d, h = collision
    # No external force: the far platens are never touched.
    for b in ("top", "bottom"):
        assert not np.any(h[f"{b}_fx"]) and not np.any(h[f"{b}_fy"])
    # Momentum: element internal forces sum to zero and the balanced contact weighting makes
    # action = reaction exact, so each step changes the momentum only by round-off of the force
    # sums, ~eps |f| dt; over N ~ 8e3 steps and an impulse of ~2 m v that is at most ~N eps ~ 1e-12
    # of m|v| (measured 2e-15). 1e-10 stays far above round-off and far below any real imbalance
    # (a contact that is not action = reaction changes the momentum by O(1e-3) of m|v| or more).
    scale = MASS * V
    px = np.abs(h["momentum_x"]).max() / scale
    py = np.abs(h["momentum_y"]).max() / scale
    print(f"max |momentum_x|, |momentum_y| / m|v|: {px:.3g}, {py:.3g}")
    assert px < 1e-10 and py < 1e-10
    # They collide (contact energy stored) and separate: the contact is over well before the end
    # and does not return.
    Ec = np.array(h["E_contact"])
    touching = np.where(Ec > 0)[0]
    assert len(touching) > 0
    t = np.array(h["time"])
    last = touching[-1]
    print(f"in contact from t = {t[touching[0]]:.4g} to {t[last]:.4g} s")
    assert t[last] < 0.5 * t[-1]
    # Elastic: after the impact the kinetic energy is back near its initial value. A few per cent
    # stay in the discs' vibrations (measured min 0.950, end 0.989 of E_kin(0), the rest in
    # E_strain); 0.9 leaves room for that, while discs that stuck together (or a lossy contact)
    # would keep ~half or less of it (the energy equipartitioned in vibrations).
    Ek = np.array(h["E_kin"])
    after = Ek[last + 1:] / Ek[0]
    print(f"E_kin / E_kin(0) after the impact: min {after.min():.4f}, end {after[-1]:.4f}")
    assert after.min() > 0.9
    assert abs(h["E_kin"][0] / (2 * E0) - 1.0) < 1e-6  # both discs at 1/2 m v^2 (see above)
    # The discs have moved apart beyond their start: the gap between their facing surfaces at the
    # end exceeds the initial 0.02 mm (measured 0.074 mm, a rebound speed ~0.95 v).
    points, cells, steps = compax_io.read_series(d / "fields.xdmf")
    _, point_data, cell_data = steps[-1]
    x = points[:, 0] + point_data["displacement"][:, 0]
    pid = np.asarray(cell_data["particle_id"]).ravel()
    conn = cells[0][1]
    centre = [x[np.unique(conn[pid == p])].mean() for p in (0, 1)]
    left, right = (0, 1) if centre[0] < centre[1] else (1, 0)
    gap = x[np.unique(conn[pid == right])].min() - x[np.unique(conn[pid == left])].max()
    print(f"final gap between the discs: {gap:.4g} mm")
    assert gap > 0.02


def bounce_run(d, *options):
    """The full bouncing disc with options: (history, number of impacts, relative energy drift)."""
    compax_run.run(BOUNCE, d, *NO_FIELDS, *options)
    h = compax_run.history(d)
    n = impacts(h, "top") + impacts(h, "bottom")
    return h, n, np.abs(total_energy(h) - h["E_kin"][0]) / h["E_kin"][0]


def test_stable_dt_estimate(tmp_path):
    """The stable increment estimate is sharp: 1.1 times it diverges (reported as such), 0.9 times
    it runs through several impacts with the energy conserved within 1%."""
    # The bouncing disc shortened to 1e-5 s: 4 impacts, with contact stiffness in the estimate.
    # Measured: 1.1 diverges in free flight at t = 8.6e-8 s (~50 steps, as the amplification
    # factor ~2.4 per step of omega dt = 2.2 predicts from round-off), i.e. the power-iteration
    # estimate is within 10% of the true omega_max; 1.05 diverges too (t = 1.2e-7 s).
    short = ["-load_t_end", 1e-5, *NO_FIELDS]
    proc = compax_run.run(BOUNCE, tmp_path / "s1.1", *short, "-explicit_dt_safety", 1.1, check=False)
    print("safety 1.1:", proc.returncode, proc.stderr.strip())
    assert proc.returncode != 0
    assert "explicit stage diverged" in proc.stderr or "-explicit_dt_safety" in proc.stderr
    # 0.9: the full run (15 impacts) completes with the energy within the 1% of
    # test_bouncing_disc_conserves_energy (measured 0.44%). It needed two fixes this test found:
    # open points near a platen are probed at the touch stiffness k/t (with the law's smaller slope
    # at the opening, the energy reached +67% by the 15th impact), and the estimate is renewed
    # every 10 steps (every 25: +3%).
    h, n, drift = bounce_run(tmp_path / "s0.9", "-explicit_dt_safety", 0.9)
    print(f"safety 0.9: {n} impacts, max energy drift {drift.max():.3g}")
    assert n >= 10
    assert drift.max() < 0.01
    assert max(h["energy_error"]) < 0.01


def test_gershgorin_estimate_is_safe(tmp_path):
    """-explicit_dt_estimate gershgorin bounds omega_max from above: from the same state its first
    increment is at most the power iteration's, and at the full limit (safety 1.0, where the power
    estimate needs 0.9) the bouncing disc runs through all its impacts with the energy within 1%."""
    short = ["-load_t_end", 1e-6, *NO_FIELDS]
    first = {}
    for est in ("power", "gershgorin"):
        d = tmp_path / est
        compax_run.run(BOUNCE, d, *short, "-explicit_dt_estimate", est)
        first[est] = compax_run.history(d)["load_dt"][0]
    print(f"first increment: power {first['power']:.4g} s, gershgorin {first['gershgorin']:.4g} s")
    # The power iteration approaches omega_max from below to 1e-4 (StableTimeStep.cc).
    assert first["gershgorin"] <= first["power"] * (1 + 1e-4)
    h, n, drift = bounce_run(tmp_path / "full", "-explicit_dt_estimate", "gershgorin", "-explicit_dt_safety", 1.0)
    print(f"gershgorin, safety 1.0: {n} impacts, max energy drift {drift.max():.3g}")
    assert n >= 10
    assert drift.max() < 0.01


def test_explicit_matches_implicit_on_plastic_disc(plastic_implicit, plastic_explicit):
    """With mass scaling slow enough to be quasi-static (E_kin below 1% of E_strain + D_plastic over
    the last 80% of the run), the explicit top-platen force follows the implicit curve within 3%
    past the first 20% of travel."""
    hi = plastic_implicit
    d, he = plastic_explicit
    s = compax_run.summary(d)
    print(f"explicit: {s['explicit_steps']} steps, {s['wall_time']:.1f} s, "
          f"added mass {s['added_mass_percent']:.3g}%")
    assert set(he["stage"]) == {"explicit"} and set(hi["stage"]) == {"implicit"}
    # Quasi-static: the kinetic energy of the (scaled) mass moving with the platen, against the
    # energy put into the disc. It is largest early (E_kin of the steady motion ~ m v^2 / 6 while
    # E_strain + D_plastic grows with the travel); measured max 0.24% at t = 0.2 s, 0.02% at the
    # end with -explicit_mass_scaling_dt 2e-5 (3e-5: 0.5%, 1e-4: 37%, all undamped).
    t = np.array(he["time"])
    ratio = np.array(he["E_kin"]) / (np.array(he["E_strain"]) + np.array(he["D_plastic"]))
    late = t >= 0.2 * t[-1]
    print(f"max E_kin / (E_strain + D_plastic) over the last 80%: {ratio[late].max():.3g}")
    assert ratio[late].max() < 0.01
    # Force: the implicit curve interpolated at the explicit rows' top_uy (the same prescribed
    # motion), compared row by row past 20% of travel. The 3% is the requirement; measured max
    # 1.3%, at s = 0.037 mm where a surface node enters contact and the explicit force jumps a
    # fraction of a step earlier; 0.05% at the end. Mass damping does not help: its force
    # alpha M v acts on the disc's motion with the platen and biases the force.
    si = np.concatenate([[0.0], -np.array(hi["top_uy"])])
    fi = np.concatenate([[0.0], np.array(hi["top_fy"])])
    se = -np.array(he["top_uy"])
    fe = np.array(he["top_fy"])
    assert se[-1] == pytest.approx(TRAVEL) and si[-1] == pytest.approx(TRAVEL)
    ref = np.interp(se, si, fi)
    past = se > 0.2 * TRAVEL
    dev = np.abs(fe[past] - ref[past]) / np.abs(ref[past])
    k = int(np.argmax(dev))
    print(f"max |top_fy explicit - implicit| / |implicit| past 20% travel: {dev[k]:.3g} at "
          f"top_uy = {-se[past][k]:.4g}; at the end {fe[-1]:.4g} vs {fi[-1]:.4g} N/mm")
    assert dev.max() < 0.03


def test_quasi_static_energy_balance(plastic_implicit):
    """An implicit run balances its energy, W_ext = E_strain + E_contact + D_plastic + D_contact,
    within 2% at every step where W_ext exceeds 1% of its final value."""
    h = plastic_implicit
    W = np.array(h["W_ext"])
    err = np.array(h["energy_error"])
    rows = W > 0.01 * W[-1]
    # 2%: W_ext is integrated by the trapezoidal rule over the load steps, D_plastic at the Gauss
    # points, so the balance closes to O(dt^2) of the step (measured max 4e-4 on this scene). Rows
    # below 1% of the final work are dominated by the first contact's relative round-off (the
    # first row has W_ext ~ 1e-12 N.mm/mm, energy_error ~1).
    print(f"max energy_error where W_ext > 1% of final: {err[rows].max():.3g} ({rows.sum()} rows)")
    assert rows.sum() > 0.5 * len(W)
    assert err[rows].max() < 0.02
    assert max(h["E_kin"]) == 0.0


@pytest.fixture(scope="module")
def mixed_collision(tmp_path_factory):
    """The head-on collision with the right disc brittle (cohesive links that never fail here,
    f_t = 1e4 MPa): its links are ~50x stiffer than its elements, the stiffest part of the system.
    Mass-scaled to 1e-9 s, once with one factor for all masses and once per node."""
    out = {}
    common = ["-particles_material", "steel_elastic,brittle", "-mat_brittle_tensile_strength", "1e4",
              "-mat_brittle_fracture_energy", "1e3", "-explicit_mass_scaling_dt", "1e-9"]
    for name, extra in (("uniform", []), ("local", ["-explicit_mass_scaling_local"])):
        d = tmp_path_factory.mktemp(f"mixed_{name}")
        compax_run.run(COLLISION, d, *common, *extra)
        out[name] = (compax_run.history(d), compax_run.summary(d))
    return out


def test_local_mass_scaling_adds_less_mass(mixed_collision):
    """-explicit_mass_scaling_local gives each node the mass its own stiffness needs (Gershgorin row
    sum): the steel disc keeps nearly its mass while the brittle one takes what its links need, so
    less mass is added than by one factor set by the links (measured: see the printed values). The
    increment still reaches at least half the target (the power-iteration estimate of the scaled
    system), momentum is conserved to round-off and energy within the explicit bound of 1%."""
    (hu, su), (hl, sl) = mixed_collision["uniform"], mixed_collision["local"]
    print(f"added mass: uniform {su['added_mass_percent']:.4g}%, local {sl['added_mass_percent']:.4g}%; "
          f"max energy_error uniform {max(hu['energy_error']):.3g}, local {max(hl['energy_error']):.3g}")
    assert 0 < sl["added_mass_percent"] < 0.5 * su["added_mass_percent"]
    assert sl["status"] == "completed"
    dts = [dt for dt, st in zip(hl["load_dt"], hl["stage"]) if st == "explicit" and dt > 0]
    assert min(dts[:-1]) >= 0.5e-9
    px = hl["momentum_x"]
    assert max(abs(p - px[0]) for p in px) <= 1e-9 * max(abs(p) for p in px) + 1e-15
    assert max(hl["energy_error"]) < 0.01


def test_bouncing_disc_rows_are_not_quasi_static(bounce):
    """An elastic disc bouncing between fixed platens is the opposite of a quasi-static state: its
    rows say so. kinetic_ratio is E_kin / (E_strain + E_contact), recomputed from the columns; in
    free flight the disc touches nothing, and at an impact's deepest point the platen force is
    balanced by inertia, not by the other platen, so no row is marked quasi-static."""
    h = bounce
    stored = np.asarray(h["E_strain"]) + np.asarray(h["E_contact"])
    ek = np.asarray(h["E_kin"])
    has = stored > 1e-12 * ek.max()
    ratio = np.asarray(h["kinetic_ratio"])
    # 10 significant digits in the file; the ratio is recomputed to 1e-8 relative where it is defined.
    assert np.allclose(ratio[has], ek[has] / stored[has], rtol=1e-8, atol=0)
    assert max(h["quasi_static"]) == 0
    # One platen at a time is touched: the force sum equals the force, imbalance 1 in every loaded row.
    loaded = (np.abs(h["top_fy"]) + np.abs(h["bottom_fy"])) > 0
    assert loaded.any() and np.allclose(np.asarray(h["force_imbalance"])[loaded], 1.0, atol=1e-9)
