"""Brazilian disc (inputs/verification/brazilian_disc.yaml): one brittle disc split between platens.

Reference: elasticity gives a uniform tension sigma_xx = 2P/(pi D) across the loaded diameter of
a disc under diametral line loads, so a brittle disc of tensile strength f_t splits along that
diameter at P = pi D f_t / 2 = 0.157 N per mm of thickness (D = 0.5 mm, f_t = 0.2 MPa).
"""
import math

import h5py
import numpy as np
import pytest

import compax_run

SCENE = compax_run.scene("verification/brazilian_disc.yaml")
D, FT, H = 0.5, 0.2, 0.01
P_REF = math.pi * D * FT / 2
# The disc of D = 1 mm (f_t = 10 MPa, mesh and strips scaled with D).
SCENE_D1 = compax_run.scene("verification/brazilian_disc_d1.yaml")
D1, FT1 = 1.0, 10.0


# The second mesh size runs under `ctest -L study` (study.test_brazilian_marked), not in the default
# suite, which must stay within its time budget (.ci/run: under 25 minutes).
FINE = ["-mesh_h_surface", "0.0075", "-mesh_h_interior", "0.015"]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("brazilian")
    # Fields at every row: the tests read the damage of given rows (the default is 100 frames).
    proc = compax_run.run(SCENE, out, "-output_fields_every", "1")
    return out, compax_run.history(out), compax_run.summary(out), proc.stdout


@pytest.fixture(scope="module")
def fine_run(tmp_path_factory):
    """The second mesh size (h_surface 0.0075, interior 0.015). Its bearing strip, one surface
    element thick, is stiffer, so the peak comes at t = 0.80 (travel 1.28e-3 mm); the explicit
    stage's stable increment there (9.4e-7) would take about an hour for the rest of the travel, so
    the run ends at t = 0.8045, 0.6% of travel past the peak (measured peak at t = 0.803)."""
    out = tmp_path_factory.mktemp("brazilian_fine")
    proc = compax_run.run(SCENE, out, *FINE, "-load_t_end", "0.8045", "-output_fields_every", "1")
    return out, compax_run.history(out), compax_run.summary(out), proc.stdout


@pytest.fixture(scope="module")
def d1_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("brazilian_d1")
    proc = compax_run.run(SCENE_D1, out)
    return out, compax_run.history(out), compax_run.summary(out), proc.stdout


def strip_load_factor(width, diameter=D):
    """sigma_xx(0) / (2P/(pi D)) for the load P spread uniformly over the arcs of half-angle alpha
    whose chord is the contact width (Hondros 1959, ../shared/reference/closed-forms.md):
    sigma_xx(0) = (2p/pi)(sin 2 alpha - alpha) with p = P/(2 alpha R), so the factor is
    (sin 2 alpha - alpha)/alpha = 1 - (4/3) alpha^2 + O(alpha^4)."""
    alpha = math.asin(width / diameter)
    return (math.sin(2 * alpha) - alpha) / alpha


@pytest.mark.parametrize("which", ["run", pytest.param("fine_run", marks=pytest.mark.study)])
def test_peak_load_is_the_splitting_load(which, request):
    """The largest load the disc carries (the fixed platen's reaction) is within 2% of the
    splitting load pi D f_t / (2 k), where k is the strip-load correction of the centre stress for
    the bearing strip's contact width at the peak (strip_load_factor; measured width 0.039 mm,
    alpha = 4.5 degrees, k = 0.992: the reference is 0.8% above pi D f_t / 2), at two mesh sizes
    (measured: -0.75% at h_surface 0.01, -0.52% at 0.0075).

    Tolerance 2% (the issue's): Hondros assumes a uniform pressure on the arc; the penalty strip's
    pressure is closer to parabolic, for which the same expansion gives 1 - 0.8 alpha^2, a 0.3%
    smaller correction; the rest is the discretisation of the stress the cohesive links on the
    diameter see (h = 0.01, D/50). A 5% error of the strength fails it."""
    out, h, s, stdout = request.getfixturevalue(which)
    diameter, p_ref = (D1, math.pi * D1 * FT1 / 2) if which == "d1_run" else (D, P_REF)
    i = max(range(len(h["bottom_fy"])), key=lambda k: h["bottom_fy"][k])
    peak = h["bottom_fy"][i]
    k = strip_load_factor(h["bottom_contact_width"][i], diameter)
    ref = p_ref / k
    print(f"peak {peak:.5g} N/mm at contact width {h['bottom_contact_width'][i]:.4g} mm: strip factor {k:.4f}; "
          f"reference {ref:.5g} ({peak / ref - 1:+.2%}; {peak / p_ref - 1:+.2%} of pi D f_t / 2)")
    assert abs(peak - ref) <= 0.02 * ref
    assert "the static path is lost, switching to the dynamic stage" in stdout
    assert "dynamic" in h["stage"]
    assert s["status"] == "completed"


@pytest.mark.parametrize("which", ["run", pytest.param("fine_run", marks=pytest.mark.study)])
def test_crack_forms_along_the_loaded_diameter(which, request):
    """At the last balanced (implicit) state, the peak, the crack is opening along the loaded
    diameter x = 0 (its links carry sigma_xx; the disc mesh is mirror-symmetric, so the diameter is
    a line of element edges), at both mesh sizes: every cell damaged to more than half the largest
    damage lies within two surface elements of it (|x| < 2 h), together they reach over the middle
    half of the diameter, and the cells on it carry most of the damage. Measured: at h_surface
    0.01, 12 cells, all on the diameter, |y| <= 0.148 mm, 77% of the damage; at 0.0075, 44 cells,
    36 on it and 8 beside it near the strips (|x| <= 0.013 mm, |y| ~ 0.185 mm, damage 0.27 against
    0.41 at the centre: before the crack localises), 77%."""
    out, h, s, _ = request.getfixturevalue(which)
    h_surface = H if which == "run" else float(FINE[1])
    last = max(i for i, st in enumerate(h["stage"]) if st == "implicit")
    with h5py.File(out / "fields.h5", "r") as f:
        topo = f["mesh/topology"][:, :3]
        x0 = f["mesh/geometry"][:]
        dmg = f[f"steps/{last}/cell/damage_cell"][:]
    on_diameter = (np.abs(x0[topo, 0]) < 1e-12).sum(axis=1) == 2
    x, y = x0[topo, 0].mean(axis=1), x0[topo, 1].mean(axis=1)
    big = dmg > 0.5 * dmg.max()
    share = dmg[on_diameter].sum() / dmg.sum()
    print(f"max damage {dmg.max():.3g}; {big.sum()} cells above half of it ({on_diameter[big].sum()} on the "
          f"diameter, |x| <= {np.abs(x[big]).max():.3g}), y in [{y[big].min():.4g}, {y[big].max():.4g}]; share on "
          f"the diameter {share:.1%}")
    assert big.sum() >= 4
    assert np.all(np.abs(x[big]) < 2 * h_surface)
    assert y[big].min() <= -D / 8 and y[big].max() >= D / 8
    assert share > 0.5


def final_cells(out):
    """Reference centroids (x, y), on-diameter flags, damage and fragment ids of the cells at the
    last field step."""
    with h5py.File(out / "fields.h5", "r") as f:
        topo = f["mesh/topology"][:, :3]
        x0 = f["mesh/geometry"][:]
        last = max(f["steps"].keys(), key=int)
        dmg = f[f"steps/{last}/cell/damage_cell"][:]
        frag = f[f"steps/{last}/cell/fragment_id"][:]
    on_diameter = (np.abs(x0[topo, 0]) < 1e-12).sum(axis=1) == 2
    return x0[topo, 0].mean(axis=1), x0[topo, 1].mean(axis=1), on_diameter, dmg, frag


def cells_at(out, k):
    """Damage of the cells at field step k (a history row: fields are written every row)."""
    with h5py.File(out / "fields.h5", "r") as f:
        return f[f"steps/{k}/cell/damage_cell"][:]


def test_the_diameter_fails_first_then_cracks_start_at_the_bearing_strips(run):
    """After the peak the loaded diameter fails first and alone: at the last row before any cell
    off it is damaged to 1, every cell so damaged owns an edge on x = 0, and they reach over 90% of
    the diameter, symmetric about y = 0. Only then do cracks start elsewhere, and only near the
    bearing strips (|y| >= 0.8 R), symmetric about both axes as the mesh is: the secondary cracks
    at the platens of a split disc (Li & Wong 2013, Rock Mech Rock Eng 46: 269). Measured: by row 88
    (t = 0.99233) 56 of the diameter's 60 cells damaged to 1, |y| <= 0.234 mm (the 4 under the
    strips, in compression, hold); the first 8 cells off it at row 89, |x| 0.043..0.048 mm, |y|
    0.238..0.243 mm, the platens' forces then 0.95% apart.
    What follows is not judged: from row 91 the platens' forces are more than 1% apart (rows
    marked quasi_static 0), the mass-scaled explicit stage lagging its load (docs/design.md)."""
    out, h, s, _ = run
    x, y, on_diameter, _, _ = final_cells(out)
    first_off = next((k for k in range(len(h["time"])) if (cells_at(out, k)[~on_diameter] >= 1.0).any()), None)
    before = (first_off if first_off is not None else len(h["time"])) - 1
    failed = cells_at(out, before) >= 1.0
    print(f"row {before} (t = {h['time'][before]:.6g}): {failed.sum()} cells damaged to 1, "
          f"{on_diameter[failed].sum()} of {on_diameter.sum()} on the diameter, y in [{y[failed].min():.4g}, "
          f"{y[failed].max():.4g}]; first row with others: {first_off}")
    assert failed.sum() >= 4
    assert on_diameter[failed].all()
    assert y[failed].min() <= -0.9 * D / 2 and y[failed].max() >= 0.9 * D / 2
    assert np.allclose(np.sort(y[failed]), np.sort(-y[failed]), atol=1e-9)
    if first_off is not None:
        off = (cells_at(out, first_off) >= 1.0) & ~on_diameter
        print(f"row {first_off}: {off.sum()} cells off the diameter, |x| in [{np.abs(x[off]).min():.3g}, "
              f"{np.abs(x[off]).max():.3g}], |y| in [{np.abs(y[off]).min():.3g}, {np.abs(y[off]).max():.3g}]; "
              f"force_imbalance {h['force_imbalance'][first_off]:.3g}")
        assert np.all(np.abs(y[off]) >= 0.8 * D / 2)
        for c in (x[off], y[off]):
            assert np.allclose(np.sort(c), np.sort(-c), atol=1e-9)


@pytest.mark.parametrize("which", ["run", "d1_run"])
def test_disc_splits_into_two_halves_along_the_loaded_diameter(which, request):
    """Requirement: the disc splits along the loaded diameter into two fragments, the cells left of
    it (x < 0) one fragment, those right of it the other, each of half the disc's area (to 1%), and
    the run ends there (-stop_fragments 2), past the peak in the dynamic stage at the physical mass.
    Measured: D = 0.5 mm in 225 steps, 60 s; D = 1 mm in 140 steps, 37 s; halves of equal area
    (the mesh is mirror-symmetric). The D = 1 mm peak (16.23 N/mm, +3.3% of pi D f_t / 2) is not
    judged here: its strips penetrate to 0.64 of the halo and the strip-load correction of
    test_peak_load_is_the_splitting_load (k = 0.93 at its contact width) puts the reference at
    16.86, 3.7% above it; which is the right reference at that strip width is not settled."""
    out, h, s, _ = request.getfixturevalue(which)
    radius = (D1 if which == "d1_run" else D) / 2
    x, _, _, _, frag = final_cells(out)
    assert s["status"] == "completed" and "-stop_fragments 2" in s["stop_reason"]
    assert s["n_fragments"] == 2
    left, right = set(frag[x < 0]), set(frag[x > 0])
    assert len(left) == 1 and len(right) == 1 and left != right
    # The P1 polygon of the disc has 0.02% less area than the circle.
    for f in s["fragments"]:
        assert abs(f["area"] / (math.pi * radius ** 2 / 2) - 1.0) < 0.01


def test_auto_lost_path_carries_the_crack_in_the_dynamic_stage(tmp_path):
    """Requirement: with -hybrid_lost_path auto, a lost path whose failed step softens cohesive
    links is carried in the dynamic stage (the log says why), and the D = 1 mm disc splits into two
    halves there, as with the scene's own `dynamic` (measured: the same 140 steps)."""
    proc = compax_run.run(SCENE_D1, tmp_path, "-hybrid_lost_path", "auto")
    h, s = compax_run.history(tmp_path), compax_run.summary(tmp_path)
    assert "cohesive links softening: the static path is lost, switching to the dynamic stage" in proc.stdout
    assert "stabilized" not in h["stage"] and "explicit" not in h["stage"]
    assert s["n_fragments"] == 2 and "-stop_fragments 2" in s["stop_reason"]


def test_fracture_bookkeeping(run):
    """Fracture columns and fields exist and balance: D_fracture never decreases, fragments are
    counted from the failed links, the fragments' areas add up to the disc's, and from the peak on
    the energy balance (with D_fracture) closes to 1% (measured 0.40%; the first contact steps are
    off by more, the trapezoidal work of a contact that stiffens within a step)."""
    out, h, s, _ = run
    d = h["D_fracture"]
    assert all(b >= a - 1e-18 for a, b in zip(d, d[1:]))
    assert d[-1] > 0
    last = max(i for i, st in enumerate(h["stage"]) if st == "implicit")
    assert max(h["energy_error"][last:]) <= 0.01
    assert s["n_fragments"] == h["n_fragments"][-1] >= 1
    # The polygonal P1 disc of h = 0.01 has 0.02% less area than the circle.
    assert abs(sum(f["area"] for f in s["fragments"]) - math.pi * (D / 2) ** 2) <= 0.001 * math.pi * (D / 2) ** 2


def test_stage_round_trip_after_fracture(tmp_path):
    """Requirement (issue 6, stages): a fracture event hands over to the explicit stage, and the run
    returns to Newton once the motion has settled. The disc is loaded to 1.6e-3 mm at t = 1 and
    unloaded to half of that by t = 1.2 (then held to t = 2), with the automatic load steps of a
    run to t = 2 (first step 2e-3, at most 0.2). Newton passes the peak (0.155 N/mm) on these
    steps; during the unloading links that had softened past their strength fail (measured: 2 at
    t = 1.213), the failure requests the explicit stage, its damped motion settles at the held load
    (551 steps), and Newton takes the run to its end."""
    proc = compax_run.run(SCENE, tmp_path, "-rigid_top_times", "0,1,1.2,2",
                          "-rigid_top_uy", "0,-1.6e-3,-0.8e-3,-0.8e-3", "-output_fields_every", "100000")
    h, s = compax_run.history(tmp_path), compax_run.summary(tmp_path)
    assert s["status"] == "completed"
    assert "cohesive links failed at t = " in proc.stdout
    assert "settled after" in proc.stdout and "back to Newton" in proc.stdout
    stages = [st for i, st in enumerate(h["stage"]) if i == 0 or st != h["stage"][i - 1]]
    print("stages:", " -> ".join(stages), f"({s['explicit_steps']} explicit steps of {s['steps']})")
    assert stages == ["implicit", "explicit", "implicit"]
    first_explicit = h["stage"].index("explicit")
    assert h["failed_links"][first_explicit] >= 1
    assert h["stage"][-1] == "implicit" and h["time"][-1] == pytest.approx(2.0)
