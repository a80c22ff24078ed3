"""Random beds (-particles_layout random, issue 25): what a run writes about its bed, and how bad
requests are refused.

- packing.csv lists every particle; the initial density in summary.json equals the one recomputed
  here from packing.csv and the region (to 1e-6); no two particles overlap and every one lies in the
  region; the same seed writes the same file byte for byte, another seed a different one.
- A bad request stops with exactly one line naming the option and the reason (test_bad_input.py's
  rules: exit 1, no load step, an earlier run's files untouched).

The scenes are tiny (a coarse P1 mesh) and the punch never reaches the bed, so each run takes a
fraction of a second.
"""
import csv
import json
import math

import pytest

import compax_run
from test_bad_input import assert_refused, outdir, materials  # noqa: F401 (fixtures)

BED = """particles_layout: random
particles_region: 0,0,3,3
particles_count: 15
particles_seed: 1
particles_material: steel_elastic
mesh_h_surface: 0.06
mesh_h_interior: 0.12
mesh_order: 1
rigid_bodies: left,right,bottom,punch
rigid_left_segment: 0,3.4,0,-0.2
rigid_left_normal: 1,0
rigid_right_segment: 3,-0.2,3,3.4
rigid_right_normal: -1,0
rigid_bottom_segment: -0.2,0,3.2,0
rigid_bottom_normal: 0,1
rigid_punch_segment: 3.2,3,-0.2,3
rigid_punch_normal: 0,-1
rigid_punch_times: 0,1
rigid_punch_uy: 0,-0.001
die_walls: left,right,bottom,punch
"""


LOGNORMAL = ["-particles_radius_distribution", "lognormal", "-particles_radius_mean", "0.25",
             "-particles_radius_std", "0.05"]


@pytest.fixture
def scene_file(tmp_path):
    path = tmp_path / "bed.yaml"
    path.write_text(BED)
    return path


@pytest.fixture
def base(scene_file, materials):  # noqa: F811
    """The bed's options without its radii."""
    return ["-options_file_yaml", scene_file, "-materials_file", materials]


@pytest.fixture
def bed(base):
    """The bed's options: lognormal radii, mean 0.25 mm, std 0.05."""
    return base + LOGNORMAL


def run_bed(bed, out, *extra):
    r = compax_run.run(bed[1], out, *bed[2:], *extra, timeout=120)
    assert r.stderr == ""
    return out


def packing(out):
    with open(out / "packing.csv", newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("fill", ["rsa", "deposition"])
def test_packing_matches_summary(bed, tmp_path, fill):
    """The initial density of summary.json is the particles' exact area over the region's, as
    recomputed from packing.csv (to 1e-6); the bed keeps inside the region without overlaps (to
    round-off: deposited discs touch); the top of the bed is its highest particle's top."""
    out = run_bed(bed, tmp_path / fill, "-particles_fill", fill)
    rows = packing(out)
    assert len(rows) == 15
    x, y, r = ([float(p[k]) for p in rows] for k in ("x", "y", "radius"))
    assert all(p["shape"] == "disc" and p["material"] == "steel_elastic" for p in rows)
    s = json.loads((out / "summary.json").read_text())["packing"]
    assert s["region"] == [0, 0, 3, 3] and s["seed"] == 1 and s["region_volume"] == pytest.approx(9.0)
    assert s["initial_density"] == pytest.approx(sum(math.pi * q * q for q in r) / 9.0, rel=1e-6)
    assert s["top"] == pytest.approx(max(b + q for b, q in zip(y, r)), rel=1e-9)
    for i in range(15):
        assert r[i] <= x[i] <= 3 - r[i] and r[i] - 1e-12 <= y[i] <= 3 - r[i]
        for j in range(i):
            assert math.hypot(x[i] - x[j], y[i] - y[j]) >= (r[i] + r[j]) * (1 - 1e-12), (i, j)


def test_seed_gives_the_same_file(bed, tmp_path):
    """The same seed writes packing.csv byte for byte again; another seed writes another bed."""
    a = run_bed(bed, tmp_path / "a")
    b = run_bed(bed, tmp_path / "b")
    c = run_bed(bed, tmp_path / "c", "-particles_seed", 2)
    assert (a / "packing.csv").read_bytes() == (b / "packing.csv").read_bytes()
    assert (a / "packing.csv").read_bytes() != (c / "packing.csv").read_bytes()


def test_clearance_is_kept(bed, tmp_path):
    """-particles_clearance 0.02: every gap, between particles and to the region's sides, is at
    least 0.02 mm (to 1e-12 of a radius)."""
    rows = packing(run_bed(bed, tmp_path / "c", "-particles_clearance", 0.02))
    x, y, r = ([float(p[k]) for p in rows] for k in ("x", "y", "radius"))
    tol = 1e-12
    for i in range(len(rows)):
        assert min(x[i] - r[i], 3 - x[i] - r[i], y[i] - r[i], 3 - y[i] - r[i]) >= 0.02 - tol
        for j in range(i):
            assert math.hypot(x[i] - x[j], y[i] - y[j]) - r[i] - r[j] >= 0.02 - tol


@pytest.mark.parametrize("args,message", [
    (["-particles_region", "0,0,3"],
     "-particles_region has 3 numbers: give 4 (lower corner, then upper corner)"),
    (["-particles_region", "0,0,-3,3"],
     "-particles_region 0,0,-3,3: the upper corner must lie above the lower one on every axis"),
    (["-particles_initial_density", "0.4"],
     "-particles_layout random needs one of -particles_count and -particles_initial_density, not both"),
    (["-particles_count", "0"], "-particles_count = 0 must be positive"),
    (["-particles_radius_distribution", "uniform"],
     "-particles_radius_distribution uniform: -particles_radius_mean has no effect (it sets the normal and "
     "lognormal distributions)"),
    (["-particles_radius_std", "-0.1"], "-particles_radius_std = -0.1 must be non-negative and finite"),
    (["-particles_radius_min", "0.3", "-particles_radius_max", "0.2"],
     "-particles_radius_min = 0.3 is larger than -particles_radius_max = 0.2"),
    (["-particles_radius_min", "1", "-particles_radius_max", "2"],
     "-particles_radius_min 1 and -particles_radius_max 2 hold 6.28275e-13 of the distribution (mean 0.25, std 0.05): "
     "widen them"),
    (["-particles_radius", "0.2"],
     "give either -particles_radius (one size) or -particles_radius_distribution, not both"),
    (["-particles_nx", "3"], "-particles_layout random places its own particles: -particles_nx has no effect"),
    (["-particles_fill", "deposition", "-particles_count", "60"],
     "-particles_fill deposition: particle 28 of 60 comes to rest at y = 2.78006, above the top of "
     "-particles_region (3): ask for fewer particles or a taller region"),
    (["-particles_count", "60"],
     "-particles_layout random: particle 15 of 60 (radius 0.292546) found no place in 100000 attempts at "
     "density 0.494481 (random sequential addition jams near 0.55 in 2D and 0.38 in 3D): ask for a lower "
     "-particles_initial_density or -particles_count, or a larger -particles_region"),
])
def test_bad_random_bed(bed, outdir, args, message):  # noqa: F811
    assert_refused(outdir, bed + args, message)


def test_random_option_with_another_layout(outdir, materials):  # noqa: F811
    """An option of the random layout given to a lattice has no effect, and says so."""
    assert_refused(outdir, ["-options_file_yaml", compax_run.scene("lattice_die.yaml"), "-materials_file", materials,
                            "-particles_material", "steel_elastic", "-particles_seed", "3"],
                   "-particles_seed has no effect with -particles_layout rect (it sets -particles_layout random)")


def test_radii_file(base, tmp_path, outdir):  # noqa: F811
    """-particles_radius_distribution file draws the file's radii; a line that is not a positive
    radius is refused with the file and the line; a mean given with a file has no effect."""
    good = tmp_path / "radii.txt"
    good.write_text("# measured radii\n0.2\n\n0.3\n")
    rows = packing(run_bed(base, tmp_path / "f", "-particles_radius_distribution", "file",
                           "-particles_radii_file", good))
    assert {float(p["radius"]) for p in rows} == {0.2, 0.3}
    bad = tmp_path / "bad.txt"
    bad.write_text("0.2\n-0.1\n")
    assert_refused(outdir, base + ["-particles_radius_distribution", "file", "-particles_radii_file", bad],
                   f"-particles_radii_file {bad}, line 2: '-0.1' is not a positive radius")
    assert_refused(outdir, base + ["-particles_radius_distribution", "file", "-particles_radii_file", good,
                                   "-particles_radius_mean", "0.25"],
                   "-particles_radius_distribution file: -particles_radius_mean has no effect (it sets the normal "
                   "and lognormal distributions)")


def test_particle_wider_than_region(base, outdir):  # noqa: F811
    assert_refused(outdir, base + ["-particles_radius", "1.6"],
                   "-particles_region is 3 mm wide along axis 0: the largest particle (radius 1.6) and its clearance "
                   "do not fit")


def test_radii_needed(base, outdir):  # noqa: F811
    """A random bed without sizes says what it needs."""
    assert_refused(outdir, base, "-particles_layout random needs its radii: -particles_radius (one size) or "
                   "-particles_radius_distribution uniform, normal, lognormal or file")


def test_deposition_is_2d(base, outdir):  # noqa: F811
    assert_refused(outdir, base + ["-dimension", "3", "-particles_fill", "deposition", "-particles_radius", "0.2",
                                   "-particles_region", "0,0,0,3,3,3"],
                   "-particles_fill deposition places discs (2D): use -particles_fill rsa with -dimension 3")


DIE_3D = """dimension: 3
particles_layout: random
particles_region: 0,0,0,1.2,1.2,1.2
particles_count: 6
particles_radius_distribution: uniform
particles_radius_min: 0.15
particles_radius_max: 0.25
particles_clearance: 0.01
particles_material: steel_elastic
mesh_h_surface: 0.1
mesh_h_interior: 0.15
mesh_order: 1
rigid_bodies: left,right,front,back,bottom,punch
rigid_left_rectangle: 0,-0.2,-0.2,0,1.4,-0.2,0,-0.2,1.4
rigid_left_normal: 1,0,0
rigid_right_rectangle: 1.2,-0.2,-0.2,1.2,-0.2,1.4,1.2,1.4,-0.2
rigid_right_normal: -1,0,0
rigid_front_rectangle: -0.2,0,-0.2,-0.2,0,1.4,1.4,0,-0.2
rigid_front_normal: 0,1,0
rigid_back_rectangle: -0.2,1.2,-0.2,1.4,1.2,-0.2,-0.2,1.2,1.4
rigid_back_normal: 0,-1,0
rigid_bottom_rectangle: -0.2,-0.2,0,1.4,-0.2,0,-0.2,1.4,0
rigid_bottom_normal: 0,0,1
rigid_punch_rectangle: -0.2,-0.2,1.2,-0.2,1.4,1.2,1.4,-0.2,1.2
rigid_punch_normal: 0,0,-1
rigid_punch_times: 0,1
rigid_punch_uz: 0,-0.001
die_walls: left,right,front,back,bottom,punch
"""


def test_random_spheres_3d(tmp_path, materials):  # noqa: F811
    """In 3D the random layout places spheres in a box: packing.csv has x, y, z; the density of
    summary.json is Σ 4/3 π r³ over the box's volume (to 1e-6); the spheres keep the clearance."""
    (tmp_path / "die3d.yaml").write_text(DIE_3D)
    out = run_bed(["-options_file_yaml", tmp_path / "die3d.yaml", "-materials_file", materials], tmp_path / "run")
    rows = packing(out)
    assert list(rows[0]) == ["id", "x", "y", "z", "shape", "radius", "aspect", "orientation", "sides", "corner_radius",
                            "material"]
    c = [(float(p["x"]), float(p["y"]), float(p["z"])) for p in rows]
    r = [float(p["radius"]) for p in rows]
    assert all(p["shape"] == "sphere" for p in rows) and all(0.15 <= q <= 0.25 for q in r)
    s = json.loads((out / "summary.json").read_text())["packing"]
    assert s["region_volume"] == pytest.approx(1.728)
    assert s["initial_density"] == pytest.approx(sum(4 / 3 * math.pi * q ** 3 for q in r) / 1.728, rel=1e-6)
    for i in range(6):
        assert all(r[i] + 0.01 - 1e-12 <= c[i][d] <= 1.2 - r[i] - 0.01 + 1e-12 for d in range(3))
        for j in range(i):
            assert math.dist(c[i], c[j]) - r[i] - r[j] >= 0.01 - 1e-12


def test_shipped_polydisperse_scene_builds_its_bed(tmp_path):
    """inputs/random_polydisperse_2d.yaml pours its 200 discs into the die without overlap, below
    the die's top, with the reported density (its compaction is not carried yet: docs/benchmarks.md,
    "Random beds"; here the run stops after its first step)."""
    out = tmp_path / "run"
    r = compax_run.run(compax_run.scene("random_polydisperse_2d.yaml"), out, "-load_max_steps", "1",
                       timeout=300)
    assert "stopped: -load_max_steps 1" in r.stdout
    rows = packing(out)
    x, y, r = ([float(p[k]) for p in rows] for k in ("x", "y", "radius"))
    assert len(rows) == 200 and all(p["material"] == "soft_ductile" for p in rows)
    s = json.loads((out / "summary.json").read_text())["packing"]
    assert s["initial_density"] == pytest.approx(sum(math.pi * q * q for q in r) / 63.0, rel=1e-6)
    assert max(b + q for b, q in zip(y, r)) <= 9.0
    worst = min(math.hypot(x[i] - x[j], y[i] - y[j]) - r[i] - r[j] for i in range(200) for j in range(i))
    assert worst >= -1e-12


def test_random_ellipses(bed, tmp_path):
    """A random bed of ellipses (aspect 1.5, random orientations): packing.csv names each one's
    shape, aspect and orientation; the density is Σ πab over the region (to 1e-6); the same
    orientation seed gives the same file, another seed other orientations at other places."""
    shape = ["-particles_shape", "ellipse", "-particles_aspect", "1.5", "-particles_orientation_random"]
    a = run_bed(bed, tmp_path / "a", *shape, "-particles_count", "12")
    rows = packing(a)
    assert all(p["shape"] == "ellipse" and float(p["aspect"]) == 1.5 for p in rows)
    t = [float(p["orientation"]) for p in rows]
    assert all(0 <= x < math.pi for x in t) and len(set(t)) == 12
    r = [float(p["radius"]) for p in rows]
    s = json.loads((a / "summary.json").read_text())["packing"]
    assert s["initial_density"] == pytest.approx(sum(math.pi * q * q / 1.5 for q in r) / 9.0, rel=1e-6)
    b = run_bed(bed, tmp_path / "b", *shape, "-particles_count", "12")
    c = run_bed(bed, tmp_path / "c", *shape, "-particles_count", "12", "-particles_orientation_seed", "2")
    assert (a / "packing.csv").read_bytes() == (b / "packing.csv").read_bytes()
    assert [float(p["orientation"]) for p in packing(c)] != t


@pytest.mark.parametrize("args,message", [
    (["-particles_fill", "deposition"], "-particles_fill deposition places discs: ellipses need -particles_fill rsa"),
    (["-particles_orientation", "0,30"],
     "-particles_layout random: give one -particles_orientation for all, or -particles_orientation_random"),
    (["-particles_orientation", "30", "-particles_orientation_random"],
     "give either -particles_orientation or -particles_orientation_random, not both"),
    (["-particles_orientation_seed", "3"],
     "-particles_orientation_seed has no effect without -particles_orientation_random"),
])
def test_bad_random_ellipses(bed, outdir, args, message):  # noqa: F811
    assert_refused(outdir, bed + ["-particles_shape", "ellipse", "-particles_aspect", "1.5", *args], message)


def test_shipped_irregular_mixture_builds_its_bed(tmp_path):
    """inputs/irregular_mixture_2d.yaml draws its 100 particles as ellipses (aspect 1.5) and rounded
    hexagons (corner radius 0.04 mm) at random, half each by number (within 4 binomial standard
    deviations, ±20), hard and soft ductile each within one particle's area of half the solid area,
    with random orientations over each shape's period; summary.json's density is the exact areas
    (πab; Steiner's formula, written here) over the die's 30 mm² (to 1e-6). Its compaction is
    not carried yet (docs/benchmarks.md, "Random beds"); here the run stops after its first step."""
    out = tmp_path / "run"
    r = compax_run.run(compax_run.scene("irregular_mixture_2d.yaml"), out, "-load_max_steps", "1",
                       timeout=300)
    assert "stopped: -load_max_steps 1" in r.stdout
    rows = packing(out)
    assert len(rows) == 100 and {p["shape"] for p in rows} == {"ellipse", "polygon"}
    assert abs(sum(p["shape"] == "ellipse" for p in rows) - 50) <= 20

    def area(p):
        R = float(p["radius"])
        if p["shape"] == "ellipse":
            return math.pi * R * R / 1.5
        rp, c = R - 0.04, 0.04
        return 1.5 * math.sqrt(3) * rp * rp + 6 * rp * c + math.pi * c * c

    areas = [area(p) for p in rows]
    hard = sum(a for a, p in zip(areas, rows) if p["material"] == "hard_ductile")
    assert abs(hard - 0.5 * sum(areas)) <= max(areas)
    for p in rows:
        period = math.pi if p["shape"] == "ellipse" else math.pi / 3
        assert 0 <= float(p["orientation"]) < period
        assert p["shape"] == "ellipse" or (p["sides"], float(p["corner_radius"])) == ("6", 0.04)
    s = json.loads((out / "summary.json").read_text())["packing"]
    assert s["initial_density"] == pytest.approx(sum(areas) / 30.0, rel=1e-6)
