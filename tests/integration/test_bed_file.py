"""Beds from other codes (-particles_layout file, issue 25): a LAMMPS dump or a CSV written here
reads back to the same centres, radii and materials (packing.csv, exactly: 17 digits each way); an
overlapping bed is refused with both ids named, and -particles_file_shrink removes the overlaps.
The punch never reaches the bed, so each run takes a fraction of a second.
"""
import csv
import math

import pytest

import compax_run
from test_bad_input import assert_refused, outdir  # noqa: F401 (fixture)

MATERIALS = """mat_a_model: elastic
mat_a_E: 2.0e5
mat_a_nu: 0.3
mat_a_density: 7.9e-9
mat_b_model: elastic
mat_b_E: 1.0e5
mat_b_nu: 0.3
mat_b_density: 7.9e-9
"""

SCENE = """particles_layout: file
mesh_h_surface: 0.06
mesh_h_interior: 0.12
mesh_order: 1
rigid_bodies: bottom,punch
rigid_bottom_segment: -0.2,0,3.2,0
rigid_bottom_normal: 0,1
rigid_punch_segment: 3.2,3,-0.2,3
rigid_punch_normal: 0,-1
rigid_punch_times: 0,1
rigid_punch_uy: 0,-0.001
"""

# Five discs (id, type, x, y, z, radius): the last frame of the dump. z is not 0, as a 3D DEM code
# would write it; a 2D run ignores it.
BED = [(7, 1, 0.5, 0.3, 0.11, 0.3), (3, 2, 1.2345678901234567, 0.35, -0.2, 0.25),
       (12, 1, 2.0, 0.4, 0.0, 0.2), (5, 2, 0.8, 1.1, 0.3, 0.35), (9, 1, 1.9, 1.2, 0.0, 0.3)]


def dump(path, frames):
    """A LAMMPS dump of the given frames, with an extra velocity column."""
    with open(path, "w") as f:
        for step, atoms in frames:
            f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(atoms)}\n")
            f.write("ITEM: BOX BOUNDS pp pp pp\n0 3\n0 3\n-1 1\nITEM: ATOMS id type x y z vx radius\n")
            for i, t, x, y, z, r in atoms:
                f.write(f"{i} {t} {x!r} {y!r} {z!r} 0.0 {r!r}\n")


@pytest.fixture
def base(tmp_path):
    (tmp_path / "materials.yaml").write_text(MATERIALS)
    (tmp_path / "scene.yaml").write_text(SCENE)
    return ["-options_file_yaml", tmp_path / "scene.yaml", "-materials_file", tmp_path / "materials.yaml"]


def run(base, out, *extra):
    r = compax_run.run(base[1], out, *base[2:], *extra, timeout=120)
    assert r.stderr == ""
    with open(out / "packing.csv", newline="") as f:
        return list(csv.DictReader(f))


def test_lammps_dump_reads_back(base, tmp_path):
    """The last frame of a dump reads back to the same centres and radii bit for bit, in the file's
    order, with each type's material (-particles_type_materials)."""
    early = [(i, t, x, y + 1.0, z, r) for i, t, x, y, z, r in BED]
    dump(tmp_path / "bed.dump", [(0, early), (1000, BED)])
    rows = run(base, tmp_path / "run", "-particles_file", tmp_path / "bed.dump", "-particles_type_materials", "1:a,2:b")
    assert [(float(p["x"]), float(p["y"]), float(p["radius"])) for p in rows] == [(x, y, r) for _, _, x, y, _, r in BED]
    assert [p["material"] for p in rows] == ["a" if t == 1 else "b" for _, t, *_ in BED]


def test_csv_reads_back(base, tmp_path):
    """A CSV with a header, comments and a material column reads back the same way."""
    lines = ["x,y,r,material", "# from a sieve analysis"] + [f"{x!r}, {y!r}, {r!r}, {'a' if t == 1 else 'b'}"
                                                             for _, t, x, y, _, r in BED]
    (tmp_path / "bed.csv").write_text("\n".join(lines) + "\n")
    rows = run(base, tmp_path / "run", "-particles_file", tmp_path / "bed.csv")
    assert [(float(p["x"]), float(p["y"]), float(p["radius"]), p["material"]) for p in rows] == \
        [(x, y, r, "a" if t == 1 else "b") for _, t, x, y, _, r in BED]


def overlapping(tmp_path):
    """The bed with disc 12 moved 0.02 mm into disc 3 (centre distance 0.43 against radii 0.45)."""
    bed = list(BED)
    x3, y3 = bed[1][2], bed[1][3]
    bed[2] = (12, 1, x3 + 0.43, y3, 0.0, 0.2)
    dump(tmp_path / "overlap.dump", [(0, bed)])
    return tmp_path / "overlap.dump"


def test_overlap_is_refused_with_both_ids(base, tmp_path, outdir):  # noqa: F811
    path = overlapping(tmp_path)
    assert_refused(outdir, base + ["-particles_file", path, "-particles_material", "a"],
                   f"-particles_file {path}: particles 3 and 12 overlap: -particles_file_shrink 0.955555 or less "
                   f"clears every overlap")


def test_shrink_removes_the_overlaps(base, tmp_path, outdir):  # noqa: F811
    """-particles_file_shrink 0.95 scales every radius and clears the overlap; 0.96 does not."""
    path = overlapping(tmp_path)
    rows = run(base, tmp_path / "run", "-particles_file", path, "-particles_material", "a",
               "-particles_file_shrink", 0.95)
    assert [float(p["radius"]) for p in rows] == pytest.approx([0.95 * b[5] for b in BED], rel=1e-15)
    assert_refused(outdir, base + ["-particles_file", path, "-particles_material", "a", "-particles_file_shrink", "0.96"],
                   f"-particles_file {path}: particles 3 and 12 overlap after -particles_file_shrink: "
                   f"-particles_file_shrink 0.955555 or less clears every overlap")


@pytest.mark.parametrize("text,extra,message", [
    ("0.5,0.3\n", [], "-particles_file {f}, line 1: 2 fields, expected x, y, r[, material]"),
    ("0.5,0.3,0.2,a\n1.5,0.3,0.2\n", [], "-particles_file {f}, line 2: 3 fields where the first particle's line has 4"),
    ("0.5,0.3,0.2,a\n", ["-particles_material", "b"],
     "the particles' materials come from -particles_file: -particles_material has no effect"),
    ("0.5,0.3,0.2\n", ["-particles_type_materials", "1:a"],
     "-particles_type_materials has no effect: -particles_file {f} is not a LAMMPS dump"),
    ("0.5,0.3,-0.2\n", ["-particles_material", "a"], "-particles_file {f}: particle at line 1 has radius -0.2"),
])
def test_bad_csv(base, tmp_path, outdir, text, extra, message):  # noqa: F811
    f = tmp_path / "bad.csv"
    f.write_text(text)
    assert_refused(outdir, base + ["-particles_file", f, *extra], message.format(f=f))


def test_lammps_type_without_material(base, tmp_path, outdir):  # noqa: F811
    dump(tmp_path / "bed.dump", [(0, BED)])
    assert_refused(outdir, base + ["-particles_file", tmp_path / "bed.dump", "-particles_type_materials", "1:a"],
                   f"-particles_type_materials has no material for type 2 (particle 3 of {tmp_path / 'bed.dump'})")


def test_truncated_dump(base, tmp_path, outdir):  # noqa: F811
    path = tmp_path / "cut.dump"
    dump(path, [(0, BED)])
    path.write_text("".join(path.read_text().splitlines(keepends=True)[:-2]))
    assert_refused(outdir, base + ["-particles_file", path, "-particles_material", "a"],
                   f"-particles_file {path}: the last frame ends after 3 of its 5 atoms")


def test_materials_by_fraction(base, tmp_path, outdir):  # noqa: F811
    """-particles_material_fractions a:0.5,b:0.5 by number gives 5 discs 3 of one and 2 of the other
    (round(2.5) by largest remainder goes to the first listed); it cannot be given beside
    -particles_material, and its seed has no effect without it."""
    lines = [f"{x!r},{y!r},{r!r}" for _, _, x, y, _, r in BED]
    (tmp_path / "bed.csv").write_text("\n".join(lines) + "\n")
    args = ["-particles_file", tmp_path / "bed.csv"]
    rows = run(base, tmp_path / "run", *args, "-particles_material_fractions", "a:0.5,b:0.5",
               "-particles_material_basis", "number")
    assert sorted(p["material"] for p in rows) == ["a", "a", "a", "b", "b"]
    assert_refused(outdir, base + args + ["-particles_material_fractions", "a:0.5,b:0.5", "-particles_material", "a"],
                   "give either -particles_material_fractions or -particles_material, not both")
    assert_refused(outdir, base + args + ["-particles_material", "a", "-particles_material_seed", "2"],
                   "-particles_material_seed has no effect without -particles_material_fractions")
