"""Linear-solver failures (issue 28, item 3): requirement "a load step whose iterative linear solve
fails is solved again with the direct solver, says so in the log, and is never taken for a lost
static path". The Hertz sphere (inputs/verification/hertz_sphere_3d.yaml, coarse P1, 1.5k dofs) with
CG + GAMG held to one Krylov iteration (-ksp_max_it 1), which cannot converge once the platens load
the sphere, against the same run with the direct solver."""
import re

import pytest

import compax_run

SCENE = compax_run.scene("verification/hertz_sphere_3d.yaml")
COARSE = ["-mesh_h_surface", "0.08", "-mesh_h_interior", "0.12", "-mesh_h_pole", "0.02", "-mesh_order", "1"]
MESSAGE = re.compile(r"compax: t = \S+: the iterative linear solver failed \(DIVERGED_ITS\): this load step is "
                     r"solved with the direct solver")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {}
    for name, extra in [("direct", ["-solver_linear", "direct"]),
                        ("failing", ["-solver_linear", "iterative", "-ksp_max_it", "1"])]:
        d = tmp_path_factory.mktemp(name)
        proc = compax_run.run(SCENE, d, *COARSE, *extra)
        out[name] = (compax_run.history(d), compax_run.summary(d), proc.stdout)
    return out


def test_failed_iterative_solves_fall_back_to_the_direct_solver(runs):
    """Every failed Krylov solve is one log line and one count in summary.json; the run stays in the
    implicit stage (no stage switch, no explicit step) and completes."""
    _, s, stdout = runs["failing"]
    fallbacks = len(MESSAGE.findall(stdout))
    assert fallbacks >= 10, stdout[-2000:]
    assert s["linear_solver_fallbacks"] == fallbacks
    assert s["status"] == "completed" and s["stage_switches"] == 0 and s["explicit_steps"] == 0
    assert runs["direct"][1]["linear_solver_fallbacks"] == 0


def test_the_fallback_run_is_the_direct_run(runs):
    """The platen force of every row equals the direct run's to 1e-9 of the final force: the steps the
    Krylov solver could not take are Newton solves with the same factorization, and the others
    converge at their predictor (forces below Newton's absolute tolerance, before the platens
    load the sphere) with no linear solve, so only Newton's own tolerance (relative 1e-9) could
    separate the two."""
    hd, sd, _ = runs["direct"]
    hf, sf, _ = runs["failing"]
    assert sf["steps"] == sd["steps"]
    scale = abs(hd["top_fz"][-1])
    assert scale > 1.0
    assert max(abs(a - b) for a, b in zip(hd["top_fz"], hf["top_fz"])) <= 1e-9 * scale
