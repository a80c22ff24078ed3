"""`compax -help` on a real scene lists every compax option with its help text and default, exits 0
and runs nothing. Requirement: issue "Foundation", item on -help.

The expected options are the list below (kept by hand, not parsed from the C++): adding an option
to compax means adding it here, and an option missing from -help fails the test.
"""
import re
import subprocess

import pytest

from compax_run import EXE, SOURCE_DIR as ROOT

HERTZ = ROOT / "inputs" / "verification" / "hertz_disc.yaml"
BODIES = ["top", "bottom"]  # -rigid_bodies of hertz_disc.yaml

# (option, help text, default as -help shows it; "none" for an empty list). {body} and {mat} stand
# for each rigid body of the scene and each defined material.
OPTIONS = [
    ("compax_traceback", "Show PETSc's full error traceback instead of one line 'compax: error: ...'", "false"),
    ("materials_file", "YAML file of named materials (lowest precedence: scenes and the command line "
     "override it)", str(ROOT / "inputs" / "materials.yaml")),
    ("options_hash", "Print the hash of the effective options (summary.json's options_hash) and exit", "false"),
    ("restart", "Continue the run in output directory DIR from its checkpoint.h5 (-checkpoint_every), with the same "
     "options; its output goes on in DIR", ""),
    ("checkpoint_every", "Write <output dir>/checkpoint.h5 every N accepted steps, at the start of the next static "
     "step (explicit runs: every N explicit steps) (0: off)", "0"),
    ("checkpoint_wall_time", "... or after this many seconds of wall time since the last one (0: off)", "0."),
    ("particles_layout", "How particles are placed", "list"),
    ("particles_centers", "layout list: particle centres x0,y0,x1,y1,... (x0,y0,z0,... in 3D) (mm)", "none"),
    ("dimension", "Space dimension: 2 (discs, plane strain) or 3 (spheres)", "2"),
    ("particles_radii", "layout list: radius of each particle, or one for all (mm)", "none"),
    ("particles_nx", "layout rect/hex: particles per row", "0"),
    ("particles_ny", "layout rect/hex: number of rows", "0"),
    ("particles_nz", "layout rect in 3D: number of layers (a simple-cubic lattice)", "1"),
    ("particles_radius", "layout rect/hex/random: particle radius (mm)", "0"),
    ("particles_gap", "layout rect/hex: surface gap between neighbours (mm)", "0"),
    ("particles_origin", "layout rect/hex: lower-left corner of the lattice's bounding box (mm; 0 by default)",
     "none"),
    ("particles_material", "Material of each particle, or one material for all", "none"),
    ("particles_material_pattern", "Materials assigned cyclically in particle order", "none"),
    ("particles_shape", "2D particle shape, one for all or one per particle: disc, ellipse, polygon (rounded "
     "regular) or contour (spline through a file's points), of circumscribing radius -particles_radius(i)", "none"),
    ("particles_aspect", "shape ellipse: semi-major over semi-minor axis (>= 1)", "1"),
    ("particles_sides", "shape polygon: number of sides (>= 3)", "0"),
    ("particles_corner_radius", "shape polygon: radius of the rounded corners (mm), below each radius", "0."),
    ("particles_orientation", "non-disc shapes: angle of each shape's axis from +x, or one for all (degrees)", "none"),
    ("particles_orientation_random", "non-disc shapes: orientations uniform over the shape's period (ellipse 180 "
     "degrees, n-gon 360/n, contour 360)", "false"),
    ("particles_contour_file", "shape contour: file of the contour's points x,y, one per line (centred on its area "
     "centroid, scaled to the particle's radius)", ""),
    ("particles_shape_fractions", "Number fraction of each -particles_shape (they add up to 1): each particle's shape "
     "drawn at random", "none"),
    ("particles_shape_seed", "Seed of the draws of -particles_shape_fractions", "1"),
    ("particles_orientation_seed", "Seed of -particles_orientation_random", "1"),
    ("particles_material_fractions", "Materials by fraction, name:fraction,... (fractions add up to 1), assigned at "
     "random", "none"),
    ("particles_material_basis", "What -particles_material_fractions are fractions of", "volume"),
    ("particles_material_seed", "Seed of the random assignment of -particles_material_fractions", "1"),
    ("n_ductile", "Number of particles that take -n_ductile_material, chosen in a fixed pseudo-random order "
     "of the positions (-1: the scene's materials)", "-1"),
    ("n_ductile_material", "Material of the -n_ductile particles", "soft_ductile"),
    ("n_ductile_seed", "Seed of the order in which positions become ductile (splitmix64)", "1"),
    ("symmetry_planes", "Planes of mirror symmetry bounding a reduced model, as x=c,y=c (z=c in 3D): the model is "
     "the part on their positive side; discs and spheres they cut through the centre are meshed as that part and "
     "held normal to the plane; history.csv reports the full model", "none"),
    ("mesh_h_surface", "Element size on particle surfaces (mm; 0: R/25)", "0"),
    ("mesh_h_interior", "Element size inside particles (mm; 0: R/4)", "0"),
    ("mesh_grading_distance", "Depth over which the size grows from surface to interior (mm; 0: R/2)", "0"),
    ("mesh_order", "Element order: 1 (linear) or 2 (quadratic)", "2"),
    ("mesh_symmetric", "Mirror-symmetric particle meshes (quarter mirrored)", "true"),
    ("mesh_diagonal_symmetry", "Also mirror each disc mesh about the diagonal x = y (8-fold symmetric "
     "meshes, for square packings under equal x and y loading)", "false"),
    ("mesh_max_cells", "Largest number of cells the particles' meshes may have, estimated before meshing (a guard "
     "against sizes that would exhaust the memory)", "4e+06"),
    ("mesh_h_pole", "3D: element size at the spheres' poles (0,0,+-R), where contacts along z form (mm; 0: "
     "h_surface); the halo is a fraction of it", "0"),
    ("mesh_pole_radius", "3D: distance from a pole within which -mesh_h_pole holds; the size grows to "
     "h_surface over as much again (mm)", "0"),
    ("contact_law", "Normal contact law: halo p = k x/(t-x), or linear p = (k/t) x", "halo"),
    ("contact_penalty", "Contact modulus k relative to Young's modulus E", "1"),
    ("contact_halo", "Halo thickness t relative to the surface element size", "0.1"),
    ("contact_quadrature", "Gauss points per surface face", "0"),
    ("kinematics", "small strain, or finite strain (total Lagrangian)", "finite"),
    ("load_t_end", "End of load time (0: last rigid-body history time)", "0"),
    ("load_dt", "First load step", "0"),
    ("load_dt_min", "Smallest load step before giving up (0: 1e-6 t_end)", "0"),
    ("load_dt_max", "Largest load step (0: t_end/10)", "0"),
    ("load_grow", "Step growth factor after an easy step", "1.5"),
    ("load_cutback", "Step reduction factor after a failed step", "0.5"),
    ("load_easy_its", "Newton iterations at or below which a step is easy", "4"),
    ("load_max_steps", "Accepted load steps after which the run stops, all output written", "100000"),
    ("load_max_wall_time", "Wall time (s) from start-up after which the run stops, within a Newton iteration or "
     "an explicit sub-step, all output of the last accepted state written (0: off)", "0."),
    ("load_entry_factor", "Shorten a step whose predicted penetration ratio exceeds this multiple "
     "of the last accepted one (0: off)", "3"),
    ("load_entry_floor", "Predicted penetration ratio always allowed by the entry control", "0.005"),
    ("solver_energy_linesearch", "Line search on the incremental potential (elastic + dissipated + "
     "contact energy) instead of the residual norm", "FALSE"),
    ("solver_regularization", "Spring to the last accepted state, relative to E/L^2 per unit volume: "
     "removes the rigid modes of floating particles", "1e-8"),
    ("solver_stabilization", "Viscous stabilisation eta of quasi-static steps: a dashpot eta*E/L^2*V*t_end "
     "from each node to its last accepted position; carries Newton through instabilities (0: off; its "
     "work is D_damping)", "0."),
    ("rigid_bodies", "Names of the rigid bodies", "none"),
    ("particles_velocity", "Initial velocity vx,vy of each particle, or one for all (mm/s; used by "
     "explicit runs)", "none"),
    ("solver_mode", "implicit (quasi-static Newton only), explicit (central differences only) or hybrid "
     "(Newton, explicit where the static path is lost)", "hybrid"),
    ("solver_linear", "Linear solver of the Newton steps: auto (iterative for 3D scenes of at least "
     "-solver_iterative_min_dofs dofs with a symmetric tangent, else direct), direct (MUMPS Cholesky or LU) or "
     "iterative (CG, or GMRES "
     "for unsymmetric tangents, with algebraic multigrid and each particle's rigid-body modes as near-null "
     "space)", "auto"),
    ("solver_iterative_min_dofs", "-solver_linear auto: smallest 3D scene (dofs) solved iteratively", "30000"),
    ("hybrid_max_cutbacks", "Failed attempts of one load step before the hybrid controller switches to "
     "the explicit stage", "3"),
    ("hybrid_kinetic_tol", "Hand back to Newton when E_kin is below this fraction of the stored energy",
     "0.0001"),
    ("hybrid_residual_tol", "... and the static residual below this fraction of the rigid-body forces",
     "0.01"),
    ("hybrid_advance_steps", "Explicit steps over which a hybrid stage advances the load across the failed "
     "step (sets its mass scaling)", "500"),
    ("hybrid_min_explicit_steps", "Settling steps at fixed load before a hand-back to Newton is tried", "50"),
    ("hybrid_settle_damping", "Mass-proportional damping of the settling phase, as a fraction of omega_max", "0"),
    ("hybrid_retry_every", "Try Newton every N settling steps even when the motion has not decayed", "2000"),
    ("hybrid_max_explicit_steps", "Settling steps of one stage before the run stops", "200000"),
    ("hybrid_recurrence_steps", "A path lost again within this many implicit steps of a hand-back continues "
     "the previous explicit stage's instability", "5"),
    ("hybrid_span_growth", "Load span of a recurring explicit stage relative to the previous stage's", "4."),
    ("hybrid_stabilization", "Dashpot coefficient eta of the stabilized stages that a lost path tries before "
     "an explicit stage (as -solver_stabilization; 0: straight to explicit; in scenes with brittle particles "
     "only when given)", "1e-06"),
    ("assembly_cached_positions", "Add cell tangents straight into the matrix's value array at places found once "
     "per nonzero pattern (sequential AIJ; false: MatSetValuesBlocked)", "true"),
    ("hybrid_lost_path", "Stage that takes over where the static path is lost: dynamic (backward Euler with "
     "inertia), stabilized (Newton with dashpots, then explicit), explicit, or auto (dynamic where cohesive "
     "links soften in the failed step, else stabilized)", "stabilized"),
    ("hybrid_kinetic_ratio_max", "An explicit stage's advance holds the load while its kinetic energy exceeds "
     "this fraction of the stored energy (Abaqus' bound for quasi-static explicit analyses: a few per cent; 0: off)",
     "0.05"),
    ("solver_roundoff_floor", "Newton converges where |R| is at most this factor C times the round-off floor "
     "eps sqrt(n) k_max L (n dofs, k_max the tangent's largest diagonal entry, L the coordinate extent), whatever "
     "-snes_atol (0: no floor)", "10."),
    ("hybrid_stabilized_handback", "An explicit stage whose settled state plain Newton cannot balance hands it "
     "to a stabilized stage (with stabilized stages; false: it goes on explicitly)", "true"),
    ("explicit_dt_safety", "Time step as a fraction of the stable 2/omega_max", "0.8"),
    ("explicit_dt", "Fixed explicit time increment (s; 0: the stable estimate)", "0"),
    ("explicit_mass_scaling_dt", "Scale all masses so the stable increment is at least this (s; 0: off)",
     "0"),
    ("explicit_mass_scaling_local", "Mass scaling per node, from its own stiffness (row sum of the tangent), "
     "instead of one factor for all masses", "false"),
    ("explicit_dt_estimate", "omega_max from a power iteration (sharp, approached from below) or from the "
     "Gershgorin row sums of M^-1 K (an upper bound: never above the stable limit)", "power"),
    ("explicit_damping_mass", "Mass-proportional damping alpha: force -alpha M v (1/s)", "0"),
    ("explicit_damping_local", "Local non-viscous damping beta in [0,1): force -beta |f| sign(v) per dof "
     "(default 0 with -solver_mode explicit, 0.3 in hybrid explicit stages)", "-1"),
    ("explicit_dt_every", "Re-estimate the stable increment at least every N steps", "10"),
    ("explicit_output_every", "Record every N explicit steps (and each stage's last)", "100"),
    ("explicit_energy_tolerance", "Stop when an explicit stage's energy_error exceeds this (after it has once "
     "been at most half of it; 0: no check)", "0.1"),
    ("output_dir", "Directory for results", "out/hertz_disc"),
    ("output_fields_every", "Write fields every N recorded steps (history rows) and at the last (default: "
     "-output_fields_frames)", "0"),
    ("output_fields_frames", "Write at most this many field frames, one as the load time passes each of N equal "
     "intervals, plus the last (unless -output_fields_every is given)", "100"),
    ("output_particle_forces", "history.csv: each rigid body's force and contact width (area in 3D) on each "
     "particle, columns <body>_p<k>_f<x|y|z> and <body>_p<k>_contact_width|area", "false"),
    ("contact_weighting", "Particle-particle half-passes: balanced (each loads both surfaces, "
     "action = reaction) or unbiased (each loads its slave, patch-test exact)", "balanced"),
    ("contact_tangent_regularization", "Spring on the tangential slip of each particle-particle "
     "contact point over a load step, relative to k/t (holds frictionless rotations)", "1e-06"),
    ("contact_self", "Faces of one particle may touch each other (fragments)", "FALSE"),
    ("contact_friction", "Coulomb friction coefficient between particles (all pairs)", "0"),
    ("contact_friction_penalty", "Tangential (stick) penalty of Coulomb friction relative to the normal "
     "penalty stiffness k/t", "1"),
    ("contact_friction_{mat}_{mat2}", "Coulomb friction coefficient between the two materials (either order)", "0"),
    ("contact_damping", "Normal damping c: traction c*v added while in contact, v the penetration rate "
     "over the load step (MPa s/mm; 0: off)", "0"),
    ("die_walls", "Rigid bodies bounding the die (the particle sides of their faces): adds relative "
     "density and die stresses to history.csv", "none"),
    ("stop_relative_density", "End the run after the first step whose relative density reaches this "
     "(0: off; needs -die_walls)", "0"),
    ("stop_fragments", "End the run after the first step whose brittle particles are in at least this many "
     "pieces (0: off; needs brittle particles)", "0"),
    ("rigid_{body}_segment", "Face of the body in the reference configuration: x0,y0,x1,y1 (mm)", "none"),
    ("rigid_{body}_normal", "Unit normal of the face, pointing towards the particles", "none"),
    ("rigid_{body}_times", "Load times of the displacement history (increasing)", "0,1"),
    ("rigid_{body}_ux", "x displacement at each history time (mm)", "0,0"),
    ("rigid_{body}_uy", "y displacement at each history time (mm)", "0,0"),
    ("rigid_{body}_friction", "Coulomb friction coefficient against particles", "0"),
    # Material parameters have no default (0 shown): a model's parameters are required.
    ("fracture_stiffness", "Elastic stiffness of the cohesive links K0 = alpha E/h, as alpha (their compliance is "
     "about 1/alpha of the elements')", "50."),
    ("mat_{mat}_model", "Constitutive model (elastic, von_mises, rankine)", ""),
    ("mat_{mat}_E", "Young's modulus (MPa) [required]", "0"),
    ("mat_{mat}_nu", "Poisson's ratio, in (-1, 0.5) [required]", "0"),
    ("mat_{mat}_density", "Mass density (t/mm^3) [required]", "0"),
    ("mat_{mat}_yield_stress", "Initial yield stress sigma_y0 (MPa) [von_mises, required]", "0"),
    ("mat_{mat}_hardening_modulus",
     "Linear isotropic hardening dsigma_y/d(equivalent log plastic strain) (MPa) [von_mises, required]", "0"),
    ("mat_{mat}_tensile_strength", "Tensile strength f_t of the cohesive links (MPa) [rankine, required]", "0"),
    ("mat_{mat}_fracture_energy", "Fracture energy G_f, dissipated per unit crack area (N mm/mm^2) [rankine, required]",
     "0"),
]

# Help texts whose tail states a default that other work is changing: matched as a prefix.
PREFIX_ONLY = {"contact_quadrature", "load_dt"}
# The model list of -mat_<name>_model grows as models are registered (materials/MaterialRegistry.cc),
# each appended: the models listed above must come first and in that order, others may follow.
MODEL_OPTION = re.compile(r"mat_\w+_model")

# PETSc's help lines: "  -name <now cur : formerly def>: text (man)", "  -name <cur : def>: text (man)",
# "  -name: <cur : def> text (man)" (booleans), "  -name <now cur : formerly def> text (choose one of) ...".
LINE = re.compile(r"^  -(?P<name>\w+):? <(?:now )?(?P<cur>.*?) : (?:formerly )?(?P<default>.*?)>:? "
                  r"(?P<text>.*) \((?P<man>[^()]*)\)$")


def defined_materials():
    text = (ROOT / "inputs" / "materials.yaml").read_text()
    return sorted(set(re.findall(r"^mat_(\w+)_model\s*:", text, re.M)))


def expected_options():
    out = []
    for name, text, default in OPTIONS:
        if "{body}" in name:
            out += [(name.format(body=b), text, default) for b in BODIES]
        elif "{mat2}" in name:
            mats = defined_materials()
            out += [(name.format(mat=a, mat2=b), text, default)
                    for a in mats for b in mats]
        elif "{mat}" in name:
            out += [(name.format(mat=m), text, default) for m in defined_materials()]
        else:
            out.append((name, text, default))
    return out


def same_value(shown, expected):
    """Compare a value as -help shows it ("0.", "1e-08", "TRUE", "0,-1") with the expected one."""
    if shown.lower() == expected.lower():
        return True
    try:
        a = [float(v) for v in shown.split(",")]
        b = [float(v) for v in expected.split(",")]
    except ValueError:
        return False
    return a == b


@pytest.fixture(scope="module")
def help_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("help") / "out"
    r = subprocess.run([str(EXE), "-options_file_yaml", str(HERTZ), "-help", "-output_dir", str(out)],
                       capture_output=True, text=True, timeout=120, cwd=ROOT)
    lines = {}
    for line in r.stdout.splitlines():
        m = LINE.match(line)
        if m:
            lines.setdefault(m["name"], m)
    return r, lines, out


def test_help_exits_zero_and_runs_nothing(help_run):
    """-help exits 0 without an error, takes no load step and writes no output files."""
    r, _, out = help_run
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    assert "compax: scene" not in r.stdout
    assert not re.search(r"^step\s", r.stdout, re.M)
    assert not out.exists(), "-help created the output directory"


def test_help_starts_with_usage(help_run):
    """-help starts with what compax is and how to call it."""
    r, _, _ = help_run
    assert r.stdout.startswith("compax: particles as deformable finite-element bodies")
    assert "Usage: compax -options_file_yaml scene.yaml [-option value ...]" in r.stdout


@pytest.mark.parametrize("name,text,default", expected_options(), ids=lambda v: v if isinstance(v, str)
                         and re.fullmatch(r"\w+", v) else "")
def test_option_listed_with_help_and_default(help_run, name, text, default):
    """Each compax option appears in -help with its help text and its default."""
    _, lines, _ = help_run
    assert name in lines, f"-{name} is missing from -help"
    m = lines[name]
    shown = m["text"].split(" (choose one of)")[0]
    if name in PREFIX_ONLY:
        assert shown.startswith(text), (name, shown)
    elif MODEL_OPTION.fullmatch(name):
        assert re.fullmatch(re.escape(text[:-1]) + r"(, \w+)*\)", shown), (name, shown)
    else:
        assert shown == text, (name, shown)
    assert same_value(m["default"], default), (name, m["default"], default)


def test_help_shows_the_scene_values(help_run):
    """-help shows the values the scene sets, arrays in full (not only their first number)."""
    _, lines, _ = help_run
    for name, value in [("mesh_h_surface", "0.002"), ("mesh_order", "2"), ("kinematics", "small"),
                        ("particles_material", "steel_elastic"), ("rigid_bodies", "top,bottom"),
                        ("rigid_top_segment", "0.3,0.25,-0.3,0.25"), ("rigid_top_uy", "0,-0.005"),
                        ("rigid_bottom_times", "0,1"), ("mat_steel_elastic_E", "2e5")]:
        assert same_value(lines[name]["cur"], value), (name, lines[name]["cur"])


def test_every_compax_option_is_in_the_list(help_run):
    """No compax option is listed by -help that this test does not know (the list stays complete)."""
    _, lines, _ = help_run
    prefixes = ("particles_", "mesh_", "contact_", "load_", "solver_", "rigid_", "mat_", "output_",
                "kinematics", "materials_file", "compax_", "die_", "stop_", "n_ductile", "options_hash",
                "checkpoint_", "restart", "symmetry_")
    known = {name for name, _, _ in expected_options()}
    # mat_<package>_ options of PETSc's factorization packages are PETSc's, not compax's.
    listed = {n for n in lines if n.startswith(prefixes)
              and not re.match(r"mat_(mumps|superlu|cholmod|umfpack|klu|pastix|strumpack|mkl|seqaij|"
                               r"no_|inode|view|type|block|is_)", n)}
    assert listed - known == set()
