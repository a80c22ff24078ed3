"""Triaxial emulation and the yield-surface sweep (issue "Yield-surface prediction", case study 5):
inputs/case5_triaxial.yaml (2 x 2 iron-powder discs, D = 0.5 mm, in the cell [0,1]^2, punches `right`
and `top`) and python/yield_sweep.py, with the cap fits of python/cap_fit.py.
"""
import csv
import json
import math
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import compax_run

ROOT = compax_run.SOURCE_DIR
SWEEP = [sys.executable, str(ROOT / "python" / "yield_sweep.py"), "--exe", str(compax_run.EXE)]
sys.path.insert(0, str(ROOT / "python"))
import cap_fit  # noqa: E402


def sweep(out, *args, check=True):
    proc = subprocess.run(SWEEP + ["--out", str(out)] + list(args), capture_output=True, text=True, timeout=1200)
    if check and proc.returncode != 0:
        raise AssertionError(f"yield_sweep.py failed ({proc.returncode}):\n{proc.stderr}\n{proc.stdout}")
    return proc


def rows(out):
    with open(pathlib.Path(out) / "yield_points.csv") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def closed_die(tmp_path_factory):
    out = tmp_path_factory.mktemp("closed_die")
    compax_run.run(compax_run.scene("case5_triaxial.yaml"), out)
    return compax_run.history(out)


@pytest.fixture(scope="module")
def small_sweep(tmp_path_factory):
    """Closed die (0), isostatic (45) and x only (90), H = 0 and 500, at density 0.85."""
    out = tmp_path_factory.mktemp("sweep")
    sweep(out, "--paths", "0,45,90", "--hardening", "0,500", "--densities", "0.85", "--jobs", "2")
    return out


def test_closed_die_density_follows_area_conservation(closed_die):
    """Plastic flow is isochoric: in closed die the relative density is A/(1 - |u_top|) with the
    particle area A = pi/4 of the initial square packing, so the array is geometrically fully dense
    when the height has shrunk to pi/4. The computed density tracks that within 0.5% at every step
    (the elastic volume change p/K, K = E/(3(1 - 2 nu)) = 1.92e5 MPa against p < 60 MPa, is 3e-4)."""
    h = closed_die
    for d, uy in zip(h["relative_density"], h["top_uy"]):
        ref = (math.pi / 4) / (1.0 + uy)
        assert abs(d / ref - 1.0) < 0.005, (d, ref)
    assert h["relative_density"][-1] >= 0.9  # the scene's target


def test_hardening_order(small_sweep):
    """At the same density the H = 0 locus lies inside the H = 500 one on every path: each path's
    (p, q) point is nearer the origin without hardening (the particles' flow stress is lower at the
    same plastic strain)."""
    r = {(float(x["theta_deg"]), float(x["H"])): x for x in rows(small_sweep)}
    for theta in (0.0, 45.0, 90.0):
        soft, hard = r[(theta, 0.0)], r[(theta, 500.0)]
        assert soft["converged"] == "1" and hard["converged"] == "1"
        rs = math.hypot(float(soft["p"]), float(soft["q"]))
        rh = math.hypot(float(hard["p"]), float(hard["q"]))
        assert rs < rh, (theta, rs, rh)


@pytest.fixture(scope="module")
def mixture_sweep(tmp_path_factory):
    """The same workflow on the mixture cell (two iron-powder and two brittle discs on the
    diagonals, f_t = 200 MPa): the closed-die and isostatic paths, H = 500, density 0.85 (about
    60 s each)."""
    out = tmp_path_factory.mktemp("mixture")
    sweep(out, "--scene", str(ROOT / "inputs" / "case5_triaxial_mixture.yaml"), "--paths", "0,45",
          "--hardening", "500", "--densities", "0.85", "--jobs", "1")
    return out


def test_mixture_workflow(mixture_sweep):
    """Issue item "Mixtures": the sweep runs on a ductile + brittle cell and ends in yield points.
    Both paths converge to the target density. The isostatic one keeps sigma_x = sigma_y within
    1e-6 relative (the arrangement is symmetric about x = y). The brittle discs' links work
    (D_fracture > 0: they soften under the contact stresses) and the run counts the pieces of the
    two brittle discs, and only theirs: the fragments listed are pieces of exactly the two brittle
    particles, each disc's pieces add up to its area (to 0.5%: the polygonal disc mesh is a little
    smaller than the circle), n_fragments is their number, and a disc counts as broken exactly when
    it has two or more pieces. (The former `n_fragments >= 2` held for two intact discs.)"""
    r = {float(x["theta_deg"]): x for x in rows(mixture_sweep)}
    assert sorted(r) == [0.0, 45.0]
    for x in r.values():
        assert x["converged"] == "1", x["message"]
        assert float(x["density_reached"]) >= 0.85
    sx, sy = float(r[45.0]["sigma_x"]), float(r[45.0]["sigma_y"])
    assert abs(sx - sy) <= 1e-6 * abs(sy)
    for run in (mixture_sweep / "runs").iterdir():
        h = compax_run.history(run)
        assert h["D_fracture"][-1] > 0, run.name
        s = compax_run.summary(run)
        pieces = {}
        for f in s["fragments"]:
            pieces.setdefault(f["particle"], []).append(f["area"])
        assert len(pieces) == 2, (run.name, sorted(pieces))
        for areas in pieces.values():
            assert abs(sum(areas) / (math.pi * 0.25 ** 2) - 1.0) < 0.005, (run.name, areas)
        assert s["n_fragments"] == h["n_fragments"][-1] == len(s["fragments"])
        assert s["n_broken_particles"] == sum(len(a) > 1 for a in pieces.values())


def test_mixture_rearrangement_is_carried_by_the_stabilized_stages(mixture_sweep):
    """The closed-die path of the mixture loses its static path (the frictionless packing of stiff
    brittle and plastic iron discs rearranges, at density 0.7925) and the scene's
    -hybrid_stabilization carries it in Newton steps with the dashpots on, with no explicit step:
    a scene with brittle particles gets the stabilised stages when it asks for them. (Without them
    the explicit stage took 1.9e-7 s per step: t = 0.025 of 1 after 21000 steps.)"""
    (run,) = [d for d in (mixture_sweep / "runs").iterdir() if d.name.startswith("theta0_")]
    s = compax_run.summary(run)
    h = compax_run.history(run)
    assert s["stage_switches"] >= 1
    assert "stabilized" in h["stage"]
    assert s["explicit_steps"] == 0


def test_isostatic_path_on_the_symmetric_cell(tmp_path):
    """The isostatic path (equal punch rates) on the scene's cell, whose disc meshes are also
    mirror-symmetric about the diagonal (mesh_diagonal_symmetry), is symmetric under x <-> y:
    sigma_x = sigma_y within 1e-6 relative at every step, plus 1e-5 MPa for the first steps, where
    the discs barely touch and the stresses are ~1e-7 MPa: Newton's absolute force tolerance,
    1e-11 E L = 2e-6 N/mm over a punch length of about 1 mm, allows differences of that order;
    and q then reduces to |sigma_x - sigma_z|."""
    s = math.sqrt(0.5)
    compax_run.run(compax_run.scene("case5_triaxial.yaml"), tmp_path, "-rigid_top_uy", f"0,{-0.4 * s:.12g}", "-rigid_right_times", "0,1",
                   "-rigid_right_ux", f"0,{-0.4 * s:.12g}", "-stop_relative_density", "0.85",
                   "-output_fields_every", "100000")
    h = compax_run.history(tmp_path)
    for sx, sy, sz, q in zip(h["sigma_x"], h["sigma_y"], h["sigma_z"], h["q"]):
        assert abs(sx - sy) <= 1e-6 * abs(sy) + 1e-5, (sx, sy)
        assert abs(q - abs(sx - sz)) <= 1e-6 * abs(sy) + 1e-5, (q, sx, sz)
    assert abs(h["sigma_y"][-1]) > 10.0  # it did compact (about 40 MPa at density 0.85)


def test_points_are_at_the_target_density(small_sweep):
    """Every row is at its target density: the run reached it, and its mapped 3D density follows
    the paper's equal-degree-of-deformation rule from pi/4 -> 0.48."""
    for x in rows(small_sweep):
        assert float(x["density_reached"]) >= float(x["density"])
        dd = (float(x["density"]) - math.pi / 4) / (1 - math.pi / 4)
        assert abs(float(x["mapped_density"]) - (0.48 + dd * 0.52)) < 1e-9


def test_rerun_rewrites_identical_results(small_sweep):
    """A rerun of a finished sweep runs nothing and rewrites byte-identical CSV and fits."""
    before = {n: (small_sweep / n).read_bytes() for n in ("yield_points.csv", "fits.json")}
    stamps = {p: p.stat().st_mtime_ns for p in (small_sweep / "runs").glob("*/summary.json")}
    sweep(small_sweep, "--paths", "0,45,90", "--hardening", "0,500", "--densities", "0.85", "--jobs", "2")
    for n, b in before.items():
        assert (small_sweep / n).read_bytes() == b, n
    assert {p: p.stat().st_mtime_ns for p in stamps} == stamps, "a finished run was repeated"


def test_fits_report_residuals(small_sweep):
    """fits.json has, per density and H, the Cam-Clay parameters with their residual (three points;
    the four-parameter cap needs four and says so). Checked against the points of
    yield_points.csv, independently of cap_fit: (M^2, M^2 p_c) solve the least-squares problem
    q^2 = -M^2 p^2 + M^2 p_c p (its normal equations hold to 1e-9 of their terms), and the reported
    rms is the rms of sqrt(M^2 p (p_c - p)) - q over the points, relative to max q, to 1e-8
    (measured rms 1.7e-4).
    (The former `0 <= rms < 1` held for almost any fit.)"""
    f = json.loads((small_sweep / "fits.json").read_text())
    pts = rows(small_sweep)
    for H in ("0", "500"):
        e = f["0.85"][H]
        assert e["points"] == 3
        M, pc = e["cam_clay"]["M"], e["cam_clay"]["p_c"]
        assert M > 0 and pc > 0
        sel = [x for x in pts if float(x["H"]) == float(H) and x["converged"] == "1"]
        assert len(sel) == 3
        p = np.array([float(x["p"]) for x in sel])
        q = np.array([float(x["q"]) for x in sel])
        A = np.column_stack([-p * p, p])
        r = A @ np.array([M * M, M * M * pc]) - q * q
        scale = np.abs(A).T @ np.abs(q * q)
        assert np.all(np.abs(A.T @ r) <= 1e-9 * scale), (H, A.T @ r, scale)
        qm = np.sqrt(np.maximum(M * M * p * (pc - p), 0.0))
        rms = math.sqrt(np.mean((qm - q) ** 2)) / np.max(np.abs(q))
        print(f"H = {H}: M {M:.4g}, p_c {pc:.4g}, rms {rms:.3e} (reported {e['cam_clay']['rms_relative']:.3e})")
        # rms is relative to max q already; p and q come from the CSV to about 10 digits, so the
        # recomputed q_model - q is known to about 1e-9 of q (measured difference 2e-11).
        assert abs(e["cam_clay"]["rms_relative"] - rms) <= 1e-8
        assert e["drucker_prager_cap"]["error"] == "the Drucker-Prager cap fit needs at least four points"


def test_resumes_after_interruption(tmp_path):
    """A sweep killed after its first run finished resumes: the rerun keeps that run (its files
    untouched) and completes the other."""
    args = SWEEP + ["--out", str(tmp_path), "--paths", "0,90", "--hardening", "0", "--densities", "0.82",
                    "--jobs", "1"]
    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    first = tmp_path / "runs" / "theta0_H0_D0.82"
    deadline = time.time() + 600
    while not (first / "options.json").is_file():
        assert proc.poll() is None, "the sweep ended before it could be interrupted"
        assert time.time() < deadline
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    stamp = (first / "summary.json").stat().st_mtime_ns
    assert not (tmp_path / "yield_points.csv").exists()
    sweep(tmp_path, "--paths", "0,90", "--hardening", "0", "--densities", "0.82", "--jobs", "1")
    assert (first / "summary.json").stat().st_mtime_ns == stamp
    assert [x["converged"] for x in rows(tmp_path)] == ["1", "1"]


def test_failed_run_is_reported(tmp_path):
    """A run that fails (here: a hardening modulus compax refuses) is a row with converged = 0 and
    compax's message, and the sweep exits with status 1 after writing its files."""
    proc = sweep(tmp_path, "--paths", "0", "--hardening", "-1", "--densities", "0.82", check=False)
    assert proc.returncode == 1
    (x,) = rows(tmp_path)
    assert x["converged"] == "0"
    assert x["message"] == ("compax: error: material 'iron_powder': -mat_iron_powder_hardening_modulus = -1 "
                            "must be non-negative")
    assert "theta0_H-1_D0.82 failed" in proc.stderr


def test_point_reached_in_an_explicit_stage_is_no_yield_point(small_sweep, tmp_path):
    """A run that reaches its target density inside an explicit stage has not balanced there: the
    row keeps its stresses but has converged = 0 and says why, the fits leave it out, and the sweep
    exits with status 1. (One of the small sweep's runs, with its last two history rows relabelled
    explicit, gathered with --collect.)"""
    name = "theta0_H0_D0.85"
    shutil.copytree(small_sweep / "runs" / name, tmp_path / "runs" / name)
    hist = tmp_path / "runs" / name / "history.csv"
    lines = hist.read_text().splitlines()
    col = lines[0].split(",").index("stage")
    for k in (-2, -1):
        cells = lines[k].split(",")
        assert cells[col] in ("implicit", "stabilized")
        cells[col] = "explicit"
        lines[k] = ",".join(cells)
    hist.write_text("\n".join(lines) + "\n")
    proc = sweep(tmp_path, "--paths", "0", "--hardening", "0", "--densities", "0.85", "--collect", check=False)
    assert proc.returncode == 1
    (x,) = rows(tmp_path)
    assert x["converged"] == "0"
    assert x["message"] == ("the target density was reached in an explicit stage, not in a balanced state: "
                            "no yield point")
    assert float(x["p"]) > 0
    fit = json.loads((tmp_path / "fits.json").read_text())
    assert fit["0.85"]["0"]["points"] == 0


@pytest.fixture(scope="module")
def reload_sweep(tmp_path_factory):
    """The second definition: closed-die preload to density 0.82 (H = 500), unloaded, reloaded
    along the preload path itself (0) and across it (90)."""
    out = tmp_path_factory.mktemp("reload")
    sweep(out, "--definition", "reload", "--preload-path", "0", "--paths", "0,90", "--hardening", "500",
          "--densities", "0.82", "--jobs", "2")
    pre = compax_run.history(out / "runs" / "theta0_H500_D0.82")
    return rows(out), pre, out


def test_reload_along_the_preload_path_yields_where_it_was_unloaded(reload_sweep):
    """Renewed flow on reloading along the preload path starts at the state the cell was unloaded
    from: with hardening the yield surface has grown to pass through it. The onset (10% of the
    points that flowed at the target density flowing again) lies within 3% of the preload's p
    and q at density 0.82: the reload is resolved in steps of 1e-5 mm, each about 2% of the stress
    the elastic reload over the 2e-4 mm unloading recovers (measured: 0.35%)."""
    probe, pre, _ = reload_sweep
    (along,) = [x for x in probe if float(x["theta_deg"]) == 0.0]
    assert along["converged"] == "1", along["message"]
    d = np.asarray(pre["relative_density"])
    k = int(np.argmax(d >= 0.82))
    w = (0.82 - d[k - 1]) / (d[k] - d[k - 1])
    for key in ("p", "q"):
        ref = (1 - w) * pre[key][k - 1] + w * pre[key][k]
        assert abs(float(along[key]) / ref - 1) < 0.03, (key, along[key], ref)


def test_reload_across_the_preload_path_loads_its_own_direction(reload_sweep):
    """Reloading across the preload (x only, after closed die in y) compresses x before flow
    resumes: sigma_x at the onset is more compressive than where the reload began."""
    probe, _, out = reload_sweep
    (across,) = [x for x in probe if float(x["theta_deg"]) == 90.0]
    assert across["converged"] == "1", across["message"]
    h = compax_run.history(out / "runs" / across["path"])
    start = int(np.argmax(np.asarray(h["time"]) >= 2.0))  # yield_sweep.RELOAD_START
    assert float(across["sigma_x"]) < h["sigma_x"][start] - 0.1


def test_slurm_script(tmp_path):
    """--slurm-only writes a job array with one task per run and runs nothing."""
    sweep(tmp_path, "--paths", "0,45,90", "--hardening", "0,500", "--slurm-only")
    text = (tmp_path / "sweep.slurm").read_text()
    assert "#SBATCH --array=0-5" in text and "--task $SLURM_ARRAY_TASK_ID" in text
    assert not (tmp_path / "runs").exists()


def test_cam_clay_fit_recovers_a_known_ellipse():
    """Points on q^2 + M^2 p (p - p_c) = 0 (M 1.2, p_c 150 MPa) give back M and p_c within 1%."""
    p = np.linspace(5.0, 145.0, 9)
    q = np.sqrt(1.44 * p * (150.0 - p))
    M, pc, rms = cap_fit.fit_cam_clay(p, q)
    assert abs(M / 1.2 - 1) < 0.01 and abs(pc / 150 - 1) < 0.01 and rms < 1e-6


def test_drucker_prager_cap_fit_recovers_a_known_cap():
    """Points on a Drucker-Prager cap (d 20 MPa, beta 40 deg, R 0.5, p_a 60 MPa; 5 on the shear line,
    8 on the cap) give back the four parameters within 1%, from the fit's default start."""
    truth = (20.0, math.radians(40.0), 0.5, 60.0)
    p, q = cap_fit.cap_points(*truth, n_shear=5, n_cap=8)
    fit = cap_fit.fit_drucker_prager_cap(p, q)
    for got, want in zip(fit[:4], truth):
        assert abs(got / want - 1) < 0.01, (fit, truth)
    assert fit[4] < 1e-6
