"""Bad input: compax refuses it before it writes anything.

Every case asserts the exact one-line message `compax: error: <reason>` (stderr holds that line and
nothing else: no PETSc traceback), exit status 1 (an error, not a crash or a signal), no load step
taken, no hang (a timeout fails the test), and an output directory from an earlier run left
byte-identical. The scene is the Hertz disc made tiny and coarse, so each run takes a fraction of a
second. Requirements: issue "Foundation", items on bad input and unknown options.
"""
import json
import re
import shutil
import subprocess

import pytest

from compax_run import EXE, SOURCE_DIR as ROOT

HERTZ = ROOT / "inputs" / "verification" / "hertz_disc.yaml"
COARSE = ["-mesh_h_surface", "0.02", "-mesh_h_interior", "0.05", "-mesh_order", "1"]
HALO = 0.1 * 0.02  # -contact_halo (default 0.1) x -mesh_h_surface, mm

# Contents of a finished earlier run; a refused run must leave every byte of them in place.
SENTINELS = {
    "history.csv": b"step,time,newton_its\n1,0.5,3\n",
    "summary.json": b'{"status": "completed", "sentinel": true}\n',
    "fields.xdmf": b'<?xml version="1.0"?>\n<Xdmf Version="3.0"/>\n',
    "fields.h5": b"\x89HDF\r\n\x1a\nsentinel data\x00\x01\x02",
    "force_displacement.png": b"\x89PNG\r\n\x1a\nsentinel",
}

# A materials table with exactly one material, so messages listing the defined ones are stable.
MATERIALS = """mat_steel_elastic_model: elastic
mat_steel_elastic_E: 2.0e5
mat_steel_elastic_nu: 0.3
mat_steel_elastic_density: 7.9e-9
"""

RIGID = """rigid_bodies: top,bottom
rigid_top_segment: 0.3,0.25,-0.3,0.25
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.005
rigid_bottom_segment: -0.3,-0.25,0.3,-0.25
rigid_bottom_normal: 0,1
"""
PARTICLES = """particles_layout: list
particles_centers: 0,0
particles_radii: 0.25
particles_material: steel_elastic
"""


@pytest.fixture
def outdir(tmp_path):
    """An output directory holding the files of an earlier run."""
    d = tmp_path / "out"
    d.mkdir()
    for name, data in SENTINELS.items():
        (d / name).write_bytes(data)
    return d


@pytest.fixture
def materials(tmp_path):
    path = tmp_path / "materials.yaml"
    path.write_text(MATERIALS)
    return path


def is_option(token):
    return len(token) > 1 and token[0] == "-" and token[1].isalpha() and token.lower() not in ("-inf", "-nan")


def merged(args):
    """The arguments with each option once: a later value replaces an earlier one in place (the
    cases override the base scene's options, and compax refuses an option given twice)."""
    out, where = [], {}
    i = 0
    while i < len(args):
        token = args[i]
        has_value = is_option(token) and i + 1 < len(args) and not is_option(args[i + 1])
        if is_option(token) and token in where and not token.startswith("-options_file"):
            if has_value:
                out[where[token] + 1] = args[i + 1]
            i += 2 if has_value else 1
            continue
        if is_option(token):
            where[token] = len(out)
        out.append(token)
        if has_value:
            out.append(args[i + 1])
            i += 1
        i += 1
    return out


def compax(*args, timeout=60, merge=True):
    args = [str(a) for a in args]
    return subprocess.run([str(EXE), *(merged(args) if merge else args)], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT)


def assert_untouched(outdir):
    assert sorted(p.name for p in outdir.iterdir()) == sorted(SENTINELS), "files added or removed"
    for name, data in SENTINELS.items():
        assert (outdir / name).read_bytes() == data, f"{name} was modified"


def assert_refused(outdir, args, message, merge=True):
    """compax with -output_dir outdir and args (which may override it) stops with exactly `message`."""
    r = compax("-output_dir", outdir, *args, merge=merge)
    assert r.stderr == f"compax: error: {message}\n", r.stderr
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert not re.search(r"^step\s", r.stdout, re.M), "a load step was taken"
    assert "nan" not in r.stdout.lower()
    assert_untouched(outdir)


def scene(tmp_path, text, name="scene.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def hertz(*extra, materials=None):
    """Arguments of the coarse Hertz scene with extra options."""
    args = ["-options_file_yaml", HERTZ, *COARSE]
    if materials:
        args += ["-materials_file", materials]
    return args + list(extra)


# --- scene files -------------------------------------------------------------------------------

def test_missing_scene_file(tmp_path, outdir):
    """A scene file that does not exist is named in the error."""
    missing = tmp_path / "nowhere.yaml"
    assert_refused(outdir, ["-options_file_yaml", missing, *COARSE],
                   f"scene file '{missing}': No such file or directory")


def test_scene_file_is_a_directory(tmp_path, outdir):
    """A directory given as the scene file is reported as such, not as malformed YAML."""
    assert_refused(outdir, ["-options_file_yaml", tmp_path],
                   f"scene file '{tmp_path}': is a directory, not a file")


def test_malformed_yaml_unclosed_list(tmp_path, outdir):
    """Malformed YAML (an unclosed '[') is reported with the file, the line and where the list began."""
    path = scene(tmp_path, "particles_layout: [list\n")
    assert_refused(outdir, ["-options_file_yaml", path],
                   f"scene file '{path}': malformed YAML at line 2, column 1: did not find expected "
                   "',' or ']' (while parsing a flow sequence at line 1, column 19)")


def test_malformed_yaml_bad_indentation(tmp_path, outdir):
    """A wrongly indented key is reported with the file, line and column."""
    path = scene(tmp_path, "particles_layout: list\n  particles_radii: 0.25\nmesh_order: 1\n")
    assert_refused(outdir, ["-options_file_yaml", path],
                   f"scene file '{path}': malformed YAML at line 2, column 18: mapping values are not "
                   "allowed in this context")


def test_yaml_top_level_not_a_mapping(tmp_path, outdir):
    """A scene that is a YAML list instead of a mapping of options is refused."""
    path = scene(tmp_path, "- particles_layout\n- list\n")
    assert_refused(outdir, ["-options_file_yaml", path],
                   f"scene file '{path}': line 1: the top level must be a mapping of option names to values")


def test_missing_materials_file(tmp_path, outdir):
    """A -materials_file that does not exist is named in the error."""
    missing = tmp_path / "nomaterials.yaml"
    assert_refused(outdir, hertz(materials=missing),
                   f"materials file '{missing}': No such file or directory")


# --- unknown options ---------------------------------------------------------------------------

@pytest.mark.parametrize("args,message", [
    (["-mesh_h_surfce", "0.001"],
     "unknown option -mesh_h_surfce (no compax or PETSc component uses it; see -help)"),
    (["-mat_steel_elastic_youngs", "1"],
     "unknown option -mat_steel_elastic_youngs (no compax or PETSc component uses it; see -help)"),
    (["-mat_steel_elastc_E", "1"],
     "unknown option -mat_steel_elastc_E (no compax or PETSc component uses it; see -help)"),
    (["-contact_hallo", "0.2", "-load_tend", "1"],
     "unknown options -contact_hallo, -load_tend (no compax or PETSc component uses them; see -help)"),
], ids=["mesh_typo", "material_parameter_typo", "material_name_typo", "two_typos"])
def test_unknown_option_on_command_line(outdir, materials, args, message):
    """A misspelt compax option or material parameter is an error naming it (all of them at once)."""
    assert_refused(outdir, hertz(*args, materials=materials), message)


def test_unknown_option_in_scene_file(tmp_path, outdir, materials):
    """A misspelt key in the scene file is as much an error as on the command line."""
    path = scene(tmp_path, PARTICLES + RIGID + "mesh_h_surfce: 0.02\n")
    assert_refused(outdir, ["-options_file_yaml", path, "-materials_file", materials, *COARSE],
                   "unknown option -mesh_h_surfce (no compax or PETSc component uses it; see -help)")


@pytest.mark.parametrize("option", ["-snes_rtl", "-ksp_rtoll", "-pc_factor_mat_solver_typ"])
def test_misspelt_petsc_solver_option(outdir, materials, option):
    """A misspelt PETSc solver option (snes_/ksp_/pc_, not a viewer) is an error, not silently ignored."""
    assert_refused(outdir, hertz(option, "1e-3", materials=materials),
                   f"unknown option {option} (no compax or PETSc component uses it; see -help)")


def test_petsc_option_without_effect(outdir, materials):
    """A PETSc option that the configured solver never reads (-mat_type: compax sets the matrix type)
    is refused rather than silently doing nothing."""
    assert_refused(outdir, hertz("-mat_type", "baij", materials=materials),
                   "unknown option -mat_type (no compax or PETSc component uses it; see -help)")


def test_lazily_read_petsc_options_are_accepted(tmp_path, materials):
    """PETSc options read only during or after the solve (viewers, reasons, logging, MUMPS controls,
    sub-solver options) are accepted and the run completes; one never read is a warning at the end."""
    out = tmp_path / "lazy"
    r = compax(*hertz("-load_t_end", "0.2", "-snes_view", "-ksp_converged_reason", "-snes_converged_reason",
                      "-log_view", "-mat_mumps_icntl_14", "50", "-mat_mumps_icntl_144", "1",
                      materials=materials), "-output_dir", out)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    assert "SNES Object:" in r.stdout                     # -snes_view
    assert "Linear solve converged due to" in r.stdout    # -ksp_converged_reason
    assert "Nonlinear solve converged due to" in r.stdout  # -snes_converged_reason
    assert "Performance Summary" in r.stdout              # -log_view
    assert "option -mat_mumps_icntl_14 was never used" not in r.stdout
    assert "compax: warning: option -mat_mumps_icntl_144 was never used" in r.stdout
    assert '"status": "completed"' in (out / "summary.json").read_text()


def test_sub_solver_options_are_accepted(tmp_path, materials):
    """Options of sub-solvers that PETSc creates at the first solve (-sub_pc_type under block Jacobi)
    are accepted and take effect."""
    out = tmp_path / "sub"
    r = compax(*hertz("-load_t_end", "0.2", "-pc_type", "bjacobi", "-sub_pc_type", "lu", "-ksp_view",
                      materials=materials), "-output_dir", out)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    assert "type: bjacobi" in r.stdout and "type: lu" in r.stdout
    assert "never used" not in r.stdout


# --- values ------------------------------------------------------------------------------------

@pytest.mark.parametrize("args,message", [
    (["-mat_steel_elastic_E", "abc"], "option -mat_steel_elastic_E: 'abc' is not a number"),
    (["-output_fields_every", "two"], "option -output_fields_every: 'two' is not an integer"),
    (["-mesh_symmetric", "maybe"],
     "option -mesh_symmetric: 'maybe' is not a boolean (true/false, yes/no, 1/0)"),
    (["-particles_centers", "0,zero"], "option -particles_centers: 'zero' is not a number"),
    (["-rigid_top_uy", "0,nan"], "-rigid_top_uy = 0,nan: value 2 is not a finite number"),
    (["-load_t_end", "inf"], "-load_t_end = inf must be non-negative and finite (0: automatic)"),
    (["-load_t_end", "-1"], "-load_t_end = -1 must be non-negative and finite (0: automatic)"),
    (["-load_max_steps", "0"], "-load_max_steps = 0 must be at least 1"),
    (["-load_max_steps", "99999999999999999999"],
     "-load_max_steps = 99999999999999999999 is out of range: an integer from -2147483648 to 2147483647"),
    (["-explicit_dt_every", "-3000000000"],
     "-explicit_dt_every = -3000000000 is out of range: an integer from -2147483648 to 2147483647"),
    (["-load_max_wall_time", "-5"], "-load_max_wall_time = -5 must be non-negative and finite"),
    (["-output_fields_every", "0"], "-output_fields_every = 0 must be >= 1"),
    (["-contact_halo", "1.5"], "-contact_halo = 1.5 must be at most 1 (one surface element, -mesh_h_surface): a "
     "thicker halo pushes across gaps wider than the mesh resolves the surfaces"),
    (["-output_fields_frames", "0"], "-output_fields_frames = 0 must be >= 1"),
    (["-output_fields_every", "2", "-output_fields_frames", "5"],
     "-output_fields_frames has no effect with -output_fields_every (clear the scene's with -output_fields_every '')"),
    (["-contact_quadrature", "1000"], "-contact_quadrature = 1000 must be 0 (automatic) or 1..6"),
    (["-mesh_grading_distance", "-1"],
     "-mesh_grading_distance = -1 must be non-negative and finite (0: R/2)"),
    (["-mesh_order", "3"], "-mesh_order = 3 must be 1 or 2"),
    (["-mesh_symmetric", "false", "-mesh_diagonal_symmetry", "true"],
     "-mesh_diagonal_symmetry needs -mesh_symmetric true"),
    (["-contact_law", "hallo"],
     "Unknown option hallo for -contact_law. Available options: halo linear"),
    (["-output_dir", ""], "-output_dir must not be empty"),
    (["-contact_damping", "-1"], "-contact_damping = -1 must be non-negative and finite"),
    (["-contact_damping", "inf"], "-contact_damping = inf must be non-negative and finite"),
    (["-contact_tangent_regularization", "-1e-3"],
     "-contact_tangent_regularization = -0.001 must be non-negative and finite"),
    (["-solver_mode", "dynamic"],
     "Unknown option dynamic for -solver_mode. Available options: implicit explicit hybrid"),
    (["-explicit_dt_safety", "3"], "-explicit_dt_safety = 3 must be in (0, 2]"),
    (["-explicit_dt", "-1e-9"], "-explicit_dt = -1e-09 must be non-negative"),
    (["-explicit_damping_local", "1.5"], "-explicit_damping_local = 1.5 must be below 1"),
    (["-explicit_energy_tolerance", "1"], "-explicit_energy_tolerance = 1 must be in [0, 1) (0: no check)"),
    (["-explicit_energy_tolerance", "-0.1"], "-explicit_energy_tolerance = -0.1 must be in [0, 1) (0: no check)"),
    (["-explicit_dt_estimate", "guess"],
     "Unknown option guess for -explicit_dt_estimate. Available options: power gershgorin"),
    (["-hybrid_advance_steps", "0"], "-hybrid_advance_steps = 0 must be at least 1"),
    (["-hybrid_span_growth", "0.5"], "-hybrid_span_growth = 0.5 must be at least 1 and finite"),
    (["-hybrid_recurrence_steps", "-1"], "-hybrid_recurrence_steps = -1 must be non-negative"),
    (["-solver_stabilization", "-1e-6"], "-solver_stabilization = -1e-06 must be non-negative and finite"),
    (["-hybrid_stabilization", "nan"], "-hybrid_stabilization = nan must be non-negative and finite"),
    (["-hybrid_settle_damping", "-1"], "-hybrid_settle_damping = -1 must be non-negative and finite"),
    (["-stop_fragments", "-1"], "-stop_fragments = -1 must be >= 0 (0: off)"),
    (["-stop_fragments", "2"], "-stop_fragments needs brittle particles (a material with model rankine)"),
    (["-particles_velocity", "1,2,3"],
     "-particles_velocity has 3 numbers for 1 particles (give 2, or 2 per particle)"),
], ids=["not_a_number", "not_an_integer", "not_a_boolean", "array_item", "nan_in_array", "infinite_time",
        "negative_time", "no_steps", "steps_beyond_int", "prefixed_int_beyond_int", "negative_wall_time", "fields_every_zero", "halo_above_one_element", "fields_frames_zero", "fields_every_and_frames", "quadrature", "grading", "order", "diagonal_without_symmetric",
        "elist", "empty_output_dir",
        "negative_damping", "infinite_damping", "negative_tangent_regularization", "solver_mode",
        "explicit_safety", "explicit_dt", "local_damping", "energy_tolerance_one", "energy_tolerance_negative", "dt_estimate", "advance_steps", "span_growth", "recurrence_steps",
        "solver_stabilization", "hybrid_stabilization", "settle_damping", "stop_fragments", "stop_fragments_ductile", "velocity_count"])
def test_bad_values(outdir, materials, args, message):
    """A value that does not parse or is out of range is refused with the option named, never run
    (an infinite -load_t_end used to hang, nan displacements to run to a garbage result)."""
    assert_refused(outdir, hertz(*args, materials=materials), message)


# --- particles and materials -------------------------------------------------------------------

def test_negative_radius(outdir, materials):
    """A negative particle radius is refused, naming the particle."""
    assert_refused(outdir, hertz("-particles_radii", "-0.25", materials=materials),
                   "particle 0: radius -0.25 must be positive and finite")


def test_lattice_without_radius(outdir, materials):
    """A rect/hex lattice without -particles_radius names that option."""
    assert_refused(outdir, hertz("-particles_layout", "rect", "-particles_nx", "2", "-particles_ny", "1",
                                 materials=materials),
                   "-particles_radius = 0 must be positive and finite (required by -particles_layout rect)")


def test_overlapping_particles(outdir, materials):
    """Two particles that overlap are refused with their distance and radii."""
    assert_refused(outdir, hertz("-particles_centers", "0,0,0.3,0", materials=materials),
                   "particles 0 and 1 overlap (centre distance 0.3 < sum of radii 0.5)")


def test_undefined_material(outdir, materials):
    """A particle whose material is not defined is refused, listing the defined materials."""
    assert_refused(outdir, hertz("-particles_material", "unobtainium", materials=materials),
                   "particle 0: material 'unobtainium' is not defined (no -mat_unobtainium_model; "
                   "defined: steel_elastic)")


def test_material_missing_required_parameter(outdir, materials):
    """A material that lacks a required parameter (nu, density) is refused, naming the parameter."""
    assert_refused(outdir, hertz("-mat_foo_model", "elastic", "-mat_foo_E", "1e5", materials=materials),
                   "material 'foo': -mat_foo_nu is required")
    assert_refused(outdir, hertz("-mat_foo_model", "elastic", "-mat_foo_E", "1e5", "-mat_foo_nu", "0.3",
                                 "-particles_material", "foo", materials=materials),
                   "material 'foo': -mat_foo_density is required")


VON_MISES = ["-mat_duct_model", "von_mises", "-mat_duct_E", "2e5", "-mat_duct_nu", "0.3",
             "-mat_duct_density", "7.9e-9", "-mat_duct_yield_stress", "240", "-mat_duct_hardening_modulus",
             "500", "-particles_material", "duct"]


@pytest.mark.parametrize("override,message", [
    (("-mat_duct_yield_stress", "-5"), "material 'duct': -mat_duct_yield_stress = -5 must be positive"),
    (("-mat_duct_yield_stress", "0"), "material 'duct': -mat_duct_yield_stress = 0 must be positive"),
    (("-mat_duct_nu", "0.5"), "material 'duct': -mat_duct_nu = 0.5 must be in (-1, 0.5)"),
    (("-mat_duct_nu", "0.7"), "material 'duct': -mat_duct_nu = 0.7 must be in (-1, 0.5)"),
    (("-mat_duct_hardening_modulus", "-1"),
     "material 'duct': -mat_duct_hardening_modulus = -1 must be non-negative"),
])
def test_bad_ductile_parameters(outdir, materials, override, message):
    """A ductile material with a non-positive yield stress, nu >= 0.5 or a negative hardening modulus
    is refused with the material and the parameter named."""
    assert_refused(outdir, hertz(*VON_MISES, *override, materials=materials), message)


RANKINE = ["-mat_rock_model", "rankine", "-mat_rock_E", "5e5", "-mat_rock_nu", "0.2", "-mat_rock_density", "2e-9",
           "-mat_rock_tensile_strength", "0.2", "-mat_rock_fracture_energy", "0.002", "-particles_material", "rock"]


def without(args, option):
    i = args.index(option)
    return args[:i] + args[i + 2:]


@pytest.mark.parametrize("args,message", [
    (without(RANKINE, "-mat_rock_tensile_strength"), "material 'rock': -mat_rock_tensile_strength is required"),
    (without(RANKINE, "-mat_rock_fracture_energy"), "material 'rock': -mat_rock_fracture_energy is required"),
    (RANKINE + ["-mat_rock_tensile_strength", "0"], "material 'rock': -mat_rock_tensile_strength = 0 must be positive"),
    (RANKINE + ["-mat_rock_tensile_strength", "-0.2"],
     "material 'rock': -mat_rock_tensile_strength = -0.2 must be positive"),
    (RANKINE + ["-mat_rock_fracture_energy", "0"], "material 'rock': -mat_rock_fracture_energy = 0 must be positive"),
    (RANKINE + ["-mat_rock_fracture_energy", "-1"], "material 'rock': -mat_rock_fracture_energy = -1 must be positive"),
    (RANKINE + ["-mat_rock_fracture_energy", "1e-12"],
     "particle 0: fracture energy 1e-12 N mm/mm^2 is below f_t^2/(2 K0) = 1.28633e-11, the elastic energy of its "
     "stiffest link at the tensile strength: raise it or lower -fracture_stiffness"),
    (RANKINE + ["-fracture_stiffness", "0"], "-fracture_stiffness = 0 must be positive and finite"),
], ids=["no_strength", "no_fracture_energy", "zero_strength", "negative_strength", "zero_fracture_energy",
        "negative_fracture_energy", "fracture_energy_below_elastic", "zero_link_stiffness"])
def test_bad_brittle_parameters(outdir, materials, args, message):
    """A brittle material without tensile strength or fracture energy, or with non-positive values,
    or with too little fracture energy for the links to soften, is refused naming the parameter."""
    assert_refused(outdir, hertz(*args, materials=materials), message)


def test_empty_scene(tmp_path, outdir, materials):
    """A scene without particles is refused, saying how to place them."""
    path = scene(tmp_path, RIGID)
    assert_refused(outdir, ["-options_file_yaml", path, "-materials_file", materials, *COARSE],
                   "the scene has no particles (set -particles_layout with -particles_centers, or "
                   "-particles_nx/-particles_ny)")


def test_empty_scene_file(tmp_path, outdir, materials):
    """An empty scene file is an empty scene."""
    path = scene(tmp_path, "")
    assert_refused(outdir, ["-options_file_yaml", path, "-materials_file", materials],
                   "the scene has no particles (set -particles_layout with -particles_centers, or "
                   "-particles_nx/-particles_ny)")


# --- rigid bodies ------------------------------------------------------------------------------

def test_no_rigid_bodies(tmp_path, outdir, materials):
    """A scene without rigid bodies is refused: nothing would load the particles."""
    path = scene(tmp_path, PARTICLES)
    assert_refused(outdir, ["-options_file_yaml", path, "-materials_file", materials, *COARSE],
                   "the scene has no rigid bodies (-rigid_bodies): nothing loads the particles")


def test_rigid_body_listed_twice(outdir, materials):
    """A rigid body named twice in -rigid_bodies is refused as such."""
    assert_refused(outdir, hertz("-rigid_bodies", "top,top", materials=materials),
                   "-rigid_bodies names 'top' twice")


def test_rigid_body_without_segment(outdir, materials):
    """A listed rigid body without its face is refused, naming the option to set."""
    assert_refused(outdir, hertz("-rigid_bodies", "top,bottom,side", materials=materials),
                   "rigid body 'side': -rigid_side_segment x0,y0,x1,y1 is required (4 numbers)")


@pytest.mark.parametrize("normal,message", [
    ("0,-2", "rigid body 'top': -rigid_top_normal must be a unit vector"),
    ("0,0", "rigid body 'top': -rigid_top_normal must be a unit vector"),
    ("1,0", "rigid body 'top': -rigid_top_normal must be perpendicular to the segment"),
    ("0,-1,0", "rigid body 'top': -rigid_top_normal needs 2 numbers"),
    ("0,1", "particle 0 (centre 0,0) is behind rigid body 'top': -rigid_top_normal 0,1 must point from "
            "the face towards the particles"),
], ids=["not_unit", "zero", "not_perpendicular", "three_numbers", "pointing_away"])
def test_bad_rigid_body_normal(outdir, materials, normal, message):
    """A rigid-body normal that is not a unit vector perpendicular to the face and pointing towards
    the particles is refused, naming the body and the option."""
    assert_refused(outdir, hertz("-rigid_top_normal", normal, materials=materials), message)


def test_particle_starts_beyond_halo(outdir, materials):
    """A particle that starts deeper inside a platen than the halo thickness is refused with the
    particle, the body and both depths."""
    assert_refused(outdir, hertz("-rigid_top_segment", "0.3,0.2,-0.3,0.2", materials=materials),
                   "particle 0 (centre 0,0, radius 0.25) starts 0.05 mm inside rigid body 'top', more than "
                   "the halo thickness 0.002 mm (-contact_halo x -mesh_h_surface): move the body or the "
                   "particle")


def test_particle_starting_within_halo_runs(tmp_path, materials):
    """A particle that starts inside a platen by less than the halo thickness is a valid scene."""
    out = tmp_path / "ok"
    y = 0.25 - 0.5 * HALO
    r = compax(*hertz("-rigid_top_segment", f"0.3,{y},-0.3,{y}", "-load_t_end", "0.1",
                      materials=materials), "-output_dir", out)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    assert (out / "history.csv").is_file()


# --- run.sh ------------------------------------------------------------------------------------

def test_run_sh_missing_scene(tmp_path):
    """run.sh with a scene file that does not exist says so and exits 2 without creating any output."""
    # run.sh first sources .ci/setup.sh, which installs packages and rebuilds build/: slow, and it
    # races with other builds of build/. So the repository's run.sh runs from a copy next to a stub
    # set-up; what is tested is run.sh's own argument handling.
    (tmp_path / ".ci").mkdir()
    (tmp_path / ".ci" / "setup.sh").write_text("# stub: the real set-up is exercised by ./test.sh\n")
    shutil.copy(ROOT / "run.sh", tmp_path / "run.sh")
    r = subprocess.run(["bash", str(tmp_path / "run.sh"), "inputs/nowhere.yaml", "-mesh_order", "1"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert r.stderr == "run.sh: error: scene file 'inputs/nowhere.yaml' does not exist\n"
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("count,message", [
    ("2", "-n_ductile = 2 must be between 0 and the number of particles (1)"),
    ("-3", "-n_ductile = -3 must be between 0 and the number of particles (1)"),
], ids=["too_many", "negative"])
def test_bad_mixture_count(outdir, materials, count, message):
    """A mixture count outside 0 to the number of particles is refused naming -n_ductile."""
    assert_refused(outdir, hertz("-n_ductile", count, materials=materials), message)


def test_mixture_material_must_exist(outdir, materials):
    """A mixture material that is not defined is refused like any undefined particle material."""
    r = compax("-output_dir", outdir, *hertz("-n_ductile", "1", "-n_ductile_material", "chalk",
                                            materials=materials))
    assert r.returncode == 1, r.stderr
    assert r.stderr.startswith("compax: error: particle 0: material 'chalk' is not defined (no -mat_chalk_model;")
    assert_untouched(outdir)


def test_explicit_run_reports_no_solver_defaults_as_unused(tmp_path, materials):
    """The formulation's own MUMPS defaults (-mat_mumps_icntl_7/8) are not reported as unused
    options by a run that never factorizes (explicit only), while a user's unused option still is."""
    out = tmp_path / "explicit"
    r = compax(*hertz("-load_t_end", "1e-6", "-solver_mode", "explicit", "-mat_mumps_icntl_144", "1",
                      materials=materials), "-output_dir", out)
    assert r.returncode == 0, r.stderr
    assert "mat_mumps_icntl_7" not in r.stdout and "mat_mumps_icntl_8" not in r.stdout
    assert "compax: warning: option -mat_mumps_icntl_144 was never used" in r.stdout


# --- three dimensions --------------------------------------------------------------------------

SPHERE = ROOT / "inputs" / "verification" / "hertz_sphere_3d.yaml"
SPHERE_COARSE = ["-mesh_h_surface", "0.1", "-mesh_h_interior", "0.1", "-mesh_h_pole", "0", "-mesh_order", "1"]


@pytest.mark.parametrize("scene_args,message", [
    (hertz("-dimension", "4"), "-dimension = 4 must be 2 or 3"),
    (hertz("-mesh_h_pole", "0.001", "-mesh_pole_radius", "0.05"),
     "-mesh_h_pole refines the poles of spheres: it needs -dimension 3"),
    (["-options_file_yaml", SPHERE, *SPHERE_COARSE, "-particles_layout", "hex", "-particles_nx", "1",
      "-particles_ny", "1", "-particles_radius", "0.25"],
     "-particles_layout hex places discs in 2D: use -particles_layout rect (simple cubic) or list with -dimension 3"),
    (hertz("-particles_nz", "2"), "-particles_nz stacks layers of spheres: it needs -dimension 3"),
    (["-options_file_yaml", SPHERE, *SPHERE_COARSE, "-particles_layout", "rect", "-particles_nx", "1",
      "-particles_ny", "1", "-particles_nz", "0", "-particles_radius", "0.25"],
     "-particles_nz = 0 must be at least 1"),
    (["-options_file_yaml", SPHERE, *SPHERE_COARSE, "-mesh_h_pole", "0.01", "-mesh_pole_radius", "0.2"],
     "-mesh_pole_radius = 0.2 must be positive and at most half the smallest radius (0.125) with -mesh_h_pole"),
    (["-options_file_yaml", SPHERE, *SPHERE_COARSE, "-rigid_top_rectangle", "-0.3,-0.3,0.25,0.3,-0.3,0.25"],
     "rigid body 'top': -rigid_top_rectangle x0,y0,z0,x1,y1,z1,x2,y2,z2 is required (9 numbers)"),
    (["-options_file_yaml", SPHERE, *SPHERE_COARSE, "-die_walls", "top,bottom"],
     "-die_walls top,bottom: the walls do not bound a finite region (a 3D die needs a wall on each side along "
     "x, y and z)"),
    (hertz("-solver_linear", "fast"), "Unknown option fast for -solver_linear. Available options: auto direct iterative"),
    (hertz("-solver_iterative_min_dofs", "-5"), "-solver_iterative_min_dofs = -5 must be non-negative"),
], ids=["dimension", "pole_in_2d", "hex_in_3d", "nz_in_2d", "nz_zero", "pole_radius", "rectangle", "die_in_3d",
        "linear_solver", "min_dofs"])
def test_3d_scene_errors(outdir, scene_args, message):
    """3D settings that are wrong, or not implemented yet in 3D, are refused naming the option."""
    assert_refused(outdir, scene_args, message)


# --- inputs that could mislead (issue 27, item 5) ------------------------------------------------

DIE = ROOT / "inputs" / "verification" / "die_2x2_soft.yaml"


def test_load_step_bounds_must_be_ordered(outdir, materials):
    """-load_dt_max below -load_dt_min leaves no admissible load step: refused, both named."""
    assert_refused(outdir, hertz("-load_dt_min", "0.1", "-load_dt_max", "0.01", materials=materials),
                   "-load_dt_max = 0.01 is below -load_dt_min = 0.1: no load step could be taken")


def test_friction_pair_given_twice_in_both_orders(outdir):
    """A material pair's friction is one value whichever order names it; both orders at once are refused."""
    assert_refused(outdir, ["-options_file_yaml", DIE, "-contact_friction_soft_ductile_hard_ductile", "0.1",
                            "-contact_friction_hard_ductile_soft_ductile", "0.2"],
                   "-contact_friction_hard_ductile_soft_ductile and -contact_friction_soft_ductile_hard_ductile name "
                   "the same pair: give one")


def test_particle_outside_the_die(outdir):
    """A particle beyond the die walls would count in the relative density without being pressed:
    refused, naming the particle and the wall it is behind."""
    assert_refused(outdir, ["-options_file_yaml", DIE, "-particles_layout", "list", "-particles_nx", "",
                            "-particles_ny", "", "-particles_radius", "",
                            "-particles_centers", "0.25,0.25,0.75,0.25,10,10", "-particles_radii", "0.25",
                            "-die_walls", "left,right,bottom,punch"],
                   "particle 2 (centre 10,10) is outside the die: behind die wall 'right' (-die_walls counts the "
                   "particles inside the walls)")


def test_shape_fractions_must_match_the_shapes(outdir, materials):
    """-particles_shape_fractions gives one number fraction per shape, adding up to 1."""
    shapes = ["-particles_shape", "ellipse,polygon", "-particles_aspect", "1.5", "-particles_sides", "6",
              "-particles_corner_radius", "0.05"]
    assert_refused(outdir, hertz(*shapes, "-particles_shape_fractions", "1", materials=materials),
                   "-particles_shape_fractions has 1 values for 2 shapes (give one per -particles_shape, at least two)")
    assert_refused(outdir, hertz(*shapes, "-particles_shape_fractions", "0.5,0.6", materials=materials),
                   "-particles_shape_fractions add up to 1.1, not 1")


def test_friction_pair_in_either_order(tmp_path, outdir):
    """-contact_friction_<b>_<a> sets the same pair as -contact_friction_<a>_<b>: it is read (a
    negative value is refused under its own name), and two runs of a mixed die that differ only in
    the order give identical histories (but for wall_time)."""
    mixed = ["-options_file_yaml", DIE, "-particles_material_pattern", "soft_ductile,hard_ductile",
             "-particles_material", "", "-load_max_steps", "6"]
    runs = {}
    assert_refused(outdir, [*mixed, "-contact_friction_hard_ductile_soft_ductile", "-1"],
                   "-contact_friction_hard_ductile_soft_ductile = -1 must be non-negative")
    for name, extra in (("ab", ["-contact_friction_soft_ductile_hard_ductile", "0.3"]),
                        ("ba", ["-contact_friction_hard_ductile_soft_ductile", "0.3"])):
        r = compax(*mixed, *extra, "-output_dir", tmp_path / name)
        assert r.returncode == 0, r.stderr
        lines = (tmp_path / name / "history.csv").read_text().splitlines()
        col = lines[0].split(",").index("wall_time")
        runs[name] = [",".join(v for i, v in enumerate(ln.split(",")) if i != col) for ln in lines]
    assert runs["ab"] == runs["ba"]


def test_mesh_too_fine_for_memory(outdir, materials):
    """An element size that would exhaust the memory (gmsh used to abort after 67 s and 5.4 GB) is
    refused at once, before meshing, with the estimated cell count: 2.3 (πR²/h_i² + 2πR g /
    (h_s h_i)) = 9e9 for R 0.25, g 0.125, h_s 1e-9, h_i 0.05 (meshing/MeshSettings.hh; the estimate
    is within 15% of gmsh's count on the 2D scenes, a factor 3 in 3D)."""
    assert_refused(outdir, ["-options_file_yaml", HERTZ, "-mesh_h_surface", "1e-9", "-mesh_h_interior", "0.05",
                            "-materials_file", materials],
                   "-mesh_h_surface 1e-09 and -mesh_h_interior 0.05 would make about 9e+09 cells (1 particles), "
                   "more than -mesh_max_cells 4e+06: use larger sizes, or raise -mesh_max_cells if the memory allows")


def test_cell_estimate_follows_the_mesh(tmp_path, outdir, materials):
    """The guard's estimate is of the mesh gmsh makes: the coarse Hertz disc (512 cells in fact,
    estimated 2.3 (πR²/h_i² + 2πR g/(h_s h_i)) = 630) passes a limit of 700 and is refused at 500."""
    r = compax(*hertz("-mesh_max_cells", "700", "-load_max_steps", "1", materials=materials),
               "-output_dir", tmp_path / "run")
    assert r.returncode == 0, r.stderr
    assert "512 cells" in r.stdout
    assert_refused(outdir, hertz("-mesh_max_cells", "500", materials=materials),
                   "-mesh_h_surface 0.02 and -mesh_h_interior 0.05 would make about 6.3e+02 cells (1 particles), more "
                   "than -mesh_max_cells 500: use larger sizes, or raise -mesh_max_cells if the memory allows")


def test_duplicate_yaml_key(tmp_path, outdir, materials):
    """A key given twice in a scene file is refused with both lines: the second would silently
    replace the first (a repeated particles_radii once ran to a force of 0)."""
    path = scene(tmp_path, PARTICLES + "particles_radii: 0.3\n" + RIGID)
    assert_refused(outdir, ["-options_file_yaml", path, "-materials_file", materials],
                   f"scene file '{path}': line 5: 'particles_radii' is given again (first at line 3); give each option "
                   "once")


def test_option_given_twice_on_the_command_line(outdir):
    """The same option twice on the command line is refused with both positions (PETSc would keep the
    last silently: a script appending an override to its base list runs something else than it shows);
    negative numbers and -inf are values, not options, and option files may repeat."""
    assert_refused(outdir, ["-options_file_yaml", HERTZ, "-mesh_order", "1", "-load_dt_min", "-inf",
                            "-mesh_order", "2"],
                   "option -mesh_order is given twice on the command line (arguments 5 and 9): give it once",
                   merge=False)
    r = compax("-output_dir", outdir, "-options_file_yaml", HERTZ, "-options_file_yaml", HERTZ, *COARSE,
               "-rigid_top_uy", "0,-0.005", "-options_hash", merge=False)
    assert r.returncode == 0 and r.stderr == "", r.stderr


def test_poor_messages_name_the_cause(tmp_path, outdir):
    """Issue 27, finding 9: a UTF-16 scene (was: a 17-line PETSc traceback), a YAML list where one
    number is expected (was: no option named), a modulus of 1e300 (was: an infinite stable-step
    bound) each get one line naming the cause."""
    utf16 = tmp_path / "utf16.yaml"
    utf16.write_bytes(HERTZ.read_text().encode("utf-16"))
    assert_refused(outdir, ["-options_file_yaml", utf16],
                   f"scene file '{utf16}' is not UTF-8 text (it is UTF-16): save it as UTF-8")
    listed = scene(tmp_path, "mesh_h_surface: [0.01, 0.02]\n", "list.yaml")
    assert_refused(outdir, ["-options_file_yaml", HERTZ, "-options_file_yaml", listed],
                   "option -mesh_h_surface: '0.01,0.02' is not a number (a list where one value is expected)")
    assert_refused(outdir, hertz("-mat_steel_elastic_E", "1e300"),
                   "material 'steel_elastic': -mat_steel_elastic_E = 1e+300 is beyond 1e30, outside any material in "
                   "N, mm, s and tonne")


def test_a_solver_that_cannot_converge_is_named(tmp_path):
    """... and a solver that cannot converge (-snes_max_it 0), which sends every step to the explicit
    stage until the energy guard stops it, says where Newton failed and which options decide it."""
    r = compax(*hertz("-snes_max_it", "0"), "-output_dir", tmp_path / "run")
    assert r.returncode == 1
    assert re.fullmatch(r"compax: error: energy balance lost at t = \S+: energy_error \S+ exceeds "
                        r"-explicit_energy_tolerance 0.1: work unaccounted for \(the balance's terms are in "
                        r"history.csv\); the explicit stage took over where Newton failed \(t = \S+, DIVERGED_MAX_IT\): "
                        r"the solver options \(-snes_max_it, -ksp_type, -pc_type\) decide where it does",
                        r.stderr.strip()), r.stderr


def test_unreachable_particle_is_a_warning(tmp_path):
    """A particle that no rigid body and no loaded particle can reach (here 10 mm beside a 2x2 die
    whose punch travels 0.3 mm) runs, with a warning on stdout that names it, kept in summary.json;
    the die's own particles raise none."""
    r = compax("-options_file_yaml", DIE, "-particles_layout", "list", "-particles_nx", "", "-particles_ny", "",
               "-particles_radius", "", "-particles_radii", "0.25", "-load_max_steps", "2",
               "-particles_centers", "0.25,0.25,0.75,0.25,0.25,0.75,0.75,0.75,10,10", "-output_dir", tmp_path / "run")
    assert r.returncode == 0, r.stderr
    travel = re.search(r"largest travel, (\S+) mm", r.stdout).group(1)
    message = ("particle 4 (centre 10,10) is out of reach: no rigid body or loaded particle comes within its radius "
               f"plus the largest travel, {travel} mm; it will carry no load")
    assert f"compax: warning: {message}\n" in r.stdout
    assert r.stdout.count("compax: warning:") == 1
    assert json.loads((tmp_path / "run" / "summary.json").read_text())["warnings"] == [message]


def test_eta_names_the_rule_that_ends_the_run(tmp_path):
    """The progress line's ETA is the time to the first stop rule met (solver/output/ProgressEta.hh,
    unit.solver_progress_eta): a die run with -stop_relative_density names the density once the
    density rises, and its last line is at most a second from the end; a run with -load_max_steps
    names the step limit."""
    die = ["-options_file_yaml", DIE, "-die_walls", "left,right,bottom,punch", "-stop_relative_density", "0.83"]
    r = compax(*die, "-output_dir", tmp_path / "die")
    assert r.returncode == 0, r.stderr
    lines = [ln for ln in r.stdout.splitlines() if ln.startswith("step ")]
    assert any("(density 0.83)" in ln for ln in lines), lines[-3:]
    assert float(re.search(r"ETA (\S+)s", lines[-1]).group(1)) <= 1.0
    r = compax(*hertz("-load_max_steps", "5", "-load_dt_max", "1e-3"), "-output_dir", tmp_path / "steps")
    assert r.returncode == 0, r.stderr
    lines = [ln for ln in r.stdout.splitlines() if ln.startswith("step ")]
    assert all("(step limit)" in ln for ln in lines[1:]), lines


@pytest.mark.parametrize("args,message", [
    (["-particles_radius", "0.3"], "-particles_layout list places the particles of -particles_centers and "
     "-particles_radii: -particles_radius has no effect (clear a scene's with -particles_radius '')"),
    (["-particles_gap", "0.01"], "-particles_layout list places the particles of -particles_centers and "
     "-particles_radii: -particles_gap has no effect (clear a scene's with -particles_gap '')"),
    (["-particles_nx", "2"], "-particles_layout list places the particles of -particles_centers and "
     "-particles_radii: -particles_nx has no effect (clear a scene's with -particles_nx '')"),
    (["-particles_velocity", "0,-100"],
     "-particles_velocity has no effect unless -solver_mode explicit (implicit and hybrid runs start at rest)"),
    (["-mat_steel_elastic_yield_stress", "50"],
     "-mat_steel_elastic_yield_stress has no effect: material 'steel_elastic' is elastic, whose parameters are E, "
     "nu, density"),
    (["-n_ductile_seed", "3"], "-n_ductile_seed has no effect without -n_ductile"),
    (["-mesh_pole_radius", "0.05"], "-mesh_pole_radius bounds the refined poles of spheres: it needs -dimension 3"),
    (["-log_view_"], "unknown option -log_view_ (no compax or PETSc component uses it; see -help)"),
], ids=["list_radius", "list_gap", "list_nx", "velocity_implicit", "elastic_yield_stress", "n_ductile_seed",
        "pole_radius_2d", "log_view_typo"])
def test_option_without_effect(outdir, materials, args, message):
    """An option that is read but cannot act in this scene is refused with the reason (issue 27:
    each of these ran silently)."""
    assert_refused(outdir, hertz(*args, materials=materials), message)


def test_parameter_of_a_material_no_particle_uses(outdir, tmp_path):
    """A parameter set on a materials-table material no particle is made of is refused (issue 27:
    a fracture energy for an unused material ran silently); a material the scene defines itself may
    stay unused (a palette), its parameters accepted."""
    assert_refused(outdir, hertz("-mat_brittle_fracture_energy", "0.5"),
                   "-mat_brittle_fracture_energy has no effect: no particle is made of material 'brittle' (the "
                   "particles are made of steel_elastic)")
    r = compax(*hertz("-mat_spare_model", "elastic", "-mat_spare_E", "1e3", "-mat_spare_nu", "0.3",
                      "-mat_spare_density", "1e-9", "-load_max_steps", "1"), "-output_dir", tmp_path / "run")
    assert r.returncode == 0, r.stderr


def test_table_material_may_change_model(tmp_path):
    """A scene may give a materials-table material another model: the table's parameters of the
    old model (soft_ductile's yield_stress) are not the scene's, so they are not refused."""
    r = compax(*hertz("-particles_material", "soft_ductile", "-mat_soft_ductile_model", "elastic",
                      "-load_max_steps", "1"), "-output_dir", tmp_path / "run")
    assert r.returncode == 0, r.stderr


# --- symmetry planes ---------------------------------------------------------------------------

@pytest.mark.parametrize("args,message", [
    (["-symmetry_planes", "w=0"],
     "-symmetry_planes: 'w=0' is not a plane: give x=c, y=c (z=c in 3D only) with c a finite number"),
    (["-symmetry_planes", "x=nan"],
     "-symmetry_planes: 'x=nan' is not a plane: give x=c, y=c (z=c in 3D only) with c a finite number"),
    (["-symmetry_planes", "z=0"],
     "-symmetry_planes: 'z=0' is not a plane: give x=c, y=c (z=c in 3D only) with c a finite number"),
    (["-symmetry_planes", "x=0,x=1"], "-symmetry_planes: two planes normal to x (x = 0 and x = 1)"),
    (["-symmetry_planes", "x=0.1"],
     "particle 0: the symmetry plane x = 0.1 cuts it off its centre: planes may cut discs and spheres only "
     "through their centres"),
    (["-symmetry_planes", "x=1"],
     "particle 0 lies on the far side of the symmetry plane x = 1: a reduced model holds the particles on the "
     "positive side of its planes"),
    (["-symmetry_planes", "y=0"],
     "rigid body 'bottom' lies on the far side of the symmetry plane y = 0: a reduced model keeps the positive "
     "side (its mirror image there stands for it)"),
    (["-symmetry_planes", "x=0", "-rigid_top_segment", "0.3,0.25,-0.2,0.25"],
     "rigid body 'top' is cut by the symmetry plane x = 0 but is not its own mirror image (a body a plane cuts "
     "needs its normal in the plane, a face symmetric about it, and no motion across it)"),
    (["-symmetry_planes", "x=0", "-rigid_top_ux", "0,0.001", "-rigid_top_uy", "0,-0.005"],
     "rigid body 'top' is cut by the symmetry plane x = 0 but is not its own mirror image (a body a plane cuts "
     "needs its normal in the plane, a face symmetric about it, and no motion across it)"),
    (["-symmetry_planes", "x=0", "-mesh_symmetric", "false"],
     "meshing particle 0: disc mesh: a disc cut by a symmetry plane needs symmetric = true (-mesh_symmetric)"),
], ids=["not_a_plane", "not_finite", "z_in_2d", "two_on_one_axis", "off_centre", "particle_beyond",
        "body_beyond", "body_asymmetric", "body_moves_across", "mesh_not_symmetric"])
def test_symmetry_planes_refused(outdir, args, message):
    """A symmetry plane that cannot bound a reduced model of the scene is refused with the reason:
    each plane is x=c or y=c (z=c in 3D), one per axis; it cuts a disc through its centre or leaves it
    on its positive side; a rigid body on its far side is the mirror image of one kept, and one it cuts
    is its own mirror image; the cut disc's mesh is built from mirrored quarters."""
    assert_refused(outdir, hertz(*args), message)
