#!/usr/bin/env python3
"""A peer curve for the soft plastic disc (issue 29): the same problem solved by CalculiX.

Scene inputs/verification/plastic_disc_soft.yaml: one disc of radius R = 0.25 mm, material
soft_ductile of inputs/materials.yaml (J2 with linear isotropic hardening, finite strain, plane
strain), squeezed between two frictionless rigid platens to a 30% reduction of its diameter (the
top platen travels 0.15 mm, the bottom one stays). Forces per unit thickness (N/mm).

CalculiX model (the deck is written by this script, from a gmsh mesh it also writes):
  * a quarter of the disc (x >= 0, y >= 0), symmetry conditions on both cut lines: u_x = 0 on
    x = 0, u_y = 0 on y = 0. The top platen then travels half the stroke, 0.075 mm, towards the
    centre, and the full disc's platen force is twice the quarter's (the quarter carries the half
    x >= 0 of the contact patch);
  * CPE8R elements (8-node plane-strain quadrilaterals, reduced 2x2 integration): quadratic like
    compax's P2 triangles, and free of volumetric locking under the isochoric J2 flow (a fully
    integrated CPE8 locks at large plastic strain; CalculiX 2.20 offers no hybrid u-p element).
    Thickness 1 (*SOLID SECTION), so forces are per unit thickness. gmsh recombines the mesh to
    quadrilaterals (Blossom) and its second-order incomplete option gives 8-node serendipity ones;
  * *ELASTIC E, nu and *PLASTIC: sigma_y0 + H eps_p sampled up to eps_p = 5, linear between the
    points, so the linear law is exact. With NLGEOM CalculiX uses its finite-strain model
    (multiplicative split, isotropic hyperelastic elastic response, isochoric J2 flow), whose
    hardening curve is, by its manual, the von Mises true stress against the equivalent plastic
    logarithmic strain. compax's von_mises model (materials/VonMises.hh) has Hencky elasticity and
    yields on the Kirchhoff stress tau = J sigma with eps_p logarithmic too, and H = d sigma_y /
    d eps_p, the plastic modulus, as here. The two differ by J = 1 + O((1 - 2 nu) sigma / E), 1e-4
    at most here, and the two elastic laws by O(elastic strain^2), below 1e-6: the hardening
    definitions match;
  * the platen: one row of stiff elements whose nodes are all driven (u_x = 0, u_y = -0.075 t),
    hence rigid; the platen force is the total reaction of those nodes (*NODE PRINT, TOTALS=ONLY).
    Frictionless contact between the disc's arc (slave) and the platen's lower face (master):
    node-to-surface penalty, PRESSURE-OVERCLOSURE=LINEAR with slope K (MPa/mm). CalculiX advises
    face-to-face contact for quadratic elements, but its face-to-face penalty did not get past the
    onset of yield here (too many cutbacks at the second increment, with K 1e6 and 1e7, while the
    same deck without *PLASTIC ran through); node-to-surface ran, with CalculiX's modified nodal
    weights of the quadratic faces, and its mesh convergence below says what that costs.

Mesh convergence: gmsh meshes of one family (every size scaled by sqrt 2 from one to the
next: h_s on the arc above 40 degrees, which meets the platen, 2.5 h_s on the rest of the arc, 8 h_s
inside); the finest is the reference, and its own error is estimated from the differences of the
next two (an error C h^q gives d0/d1 = r^q + 1 and leaves d1 / (r^q - 1) on the finest, r = sqrt 2).
Penalty and time-step sensitivity: the coarsest mesh again with K ten times larger, and with
increments up to four times longer.

Writes tests/data/calculix/plastic_disc_soft/{force.csv, mesh.geo, deck.inp.gz, README.md} (the
reference of tests/integration/test_plastic_disc.py) and bench/results/vs_calculix.{csv,md}
(section of docs/benchmarks.md); runs compax on the scene at h_surface 0.005 (the finest level of
the test) to compare.
  /usr/bin/python3 bench/vs_calculix.py            (needs ccx: apt-get install calculix-ccx)
  /usr/bin/python3 bench/vs_calculix.py --no-compax (the CalculiX reference only)
  /usr/bin/python3 bench/vs_calculix.py --work DIR [--compax-run RUN] (keep the runs in DIR and
      reuse the finished ones whose deck is unchanged; read a finished compax run)
"""
import argparse
import csv
import gzip
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np
import yaml

import benchlib

ROOT = benchlib.ROOT
DATA = ROOT / "tests" / "data" / "calculix" / "plastic_disc_soft"
SCENE = "verification/plastic_disc_soft.yaml"
QUARTER = "verification/plastic_disc_soft_quarter.yaml"  # the same disc as CalculiX's quarter model
COMPAX_LEVELS = (0.02, 0.01, 0.005)  # compax's h_surface levels (halving: its Richardson reference)
PLOT = ROOT / "docs" / "vs_calculix.png"
H_SURFACE = [0.008, 0.008 / 2 ** 0.5, 0.004, 0.004 / 2 ** 0.5]  # CalculiX mesh family: surface size (mm), ratio sqrt 2
INTERIOR_RATIO = 8.0                # interior size = 8 h_s
FREE_RATIO = 2.5                    # size on the arc below CONTACT_ARC_FROM (never in contact)
CONTACT_ARC_FROM = 40.0             # degrees from the x axis (x = 0.19 mm; the final contact half-width is 0.196 mm)
PENALTY = 1.0e7                     # MPa/mm, K of the linear pressure-overclosure law
PENALTY_CHECK = 1.0e8               # the sensitivity run, on the finest mesh
COMPAX_H = 0.005                    # compax level compared (the finest of the test)
SIGMA_INF, C0 = 1e-3, 1e-4          # node-to-surface: tension 1e-3 MPa at clearances beyond 1e-4 mm
SMOOTH_WINDOW = 0.006               # mm of stroke, for the trend of a curve (several contact steps)
INC_MAX = 0.005                     # largest step-time increment (of 1) in CalculiX


def problem():
    """R, stroke and the material, read from the scene and inputs/materials.yaml."""
    scene = yaml.safe_load((ROOT / "inputs" / SCENE).read_text())
    mats = yaml.safe_load((ROOT / "inputs" / "materials.yaml").read_text())
    name = scene["particles_material"]
    m = {k[len(f"mat_{name}_"):]: v for k, v in mats.items() if k.startswith(f"mat_{name}_")}
    assert m["model"] == "von_mises", m
    uy = [float(v) for v in str(scene["rigid_top_uy"]).split(",")]
    assert "rigid_bottom_uy" not in scene, "the bottom platen is assumed fixed"
    return {"R": float(scene["particles_radii"]), "stroke": -uy[-1], "material": name,
            "E": float(m["E"]), "nu": float(m["nu"]), "sy0": float(m["yield_stress"]),
            "H": float(m["hardening_modulus"])}


def geo_text(R, hs, hi, hf):
    """gmsh script: the quarter disc, size hs on the arc that meets the platen (theta > 40 deg,
    measured from the x axis), hf on the rest of the arc, growing to hi inside; 8-node quads."""
    return f"""// Quarter of the soft plastic disc (bench/vs_calculix.py): R = {R} mm, h_s = {hs}, h_free = {hf}, h_i = {hi}
R = {R};
Point(1) = {{0, 0, 0, {hi}}};
Point(2) = {{R, 0, 0, {hf}}};
Point(3) = {{0, R, 0, {hs}}};
Point(4) = {{R * Cos({CONTACT_ARC_FROM} * Pi / 180), R * Sin({CONTACT_ARC_FROM} * Pi / 180), 0, {hs}}};
Line(1) = {{1, 2}};
Circle(2) = {{2, 1, 4}};
Circle(4) = {{4, 1, 3}};
Line(3) = {{3, 1}};
Curve Loop(1) = {{1, 2, 4, 3}};
Plane Surface(1) = {{1}};
Field[1] = Distance;
Field[1].CurvesList = {{4}};
Field[1].NumPointsPerCurve = {int(round(3 * R / hs))};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = {hs};
Field[2].SizeMax = {hi};
Field[2].DistMin = {3 * hs};
Field[2].DistMax = {0.4 * R};
Field[3] = Distance;
Field[3].CurvesList = {{2}};
Field[3].NumPointsPerCurve = {int(round(3 * R / hs))};
Field[4] = Threshold;
Field[4].InField = 3;
Field[4].SizeMin = {hf};
Field[4].SizeMax = {hi};
Field[4].DistMin = {3 * hf};
Field[4].DistMax = {0.4 * R};
Field[5] = Min;
Field[5].FieldsList = {{2, 4}};
Background Field = 5;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;
Mesh.RecombinationAlgorithm = 1;
Mesh.RecombineAll = 1;
Mesh.ElementOrder = 2;
Mesh.SecondOrderIncomplete = 1;
Physical Surface("disc") = {{1}};
"""


def mesh(R, hs, work):
    """Run gmsh on the .geo; returns (geo text, points (n,2), quad8 cells (m,8), tri6 cells)."""
    import meshio
    text = geo_text(R, hs, INTERIOR_RATIO * hs, FREE_RATIO * hs)
    geo = work / "mesh.geo"
    geo.write_text(text)
    subprocess.run(["gmsh", "-2", str(geo), "-o", str(work / "mesh.msh"), "-format", "msh22"],
                   check=True, stdout=subprocess.DEVNULL)
    m = meshio.read(work / "mesh.msh")
    quads = np.vstack([c.data for c in m.cells if c.type == "quad8"])
    tris = [c.data for c in m.cells if c.type == "triangle6"]
    tris = np.vstack(tris) if tris else np.zeros((0, 6), int)
    used = np.unique(np.concatenate([quads.ravel(), tris.ravel()]))
    remap = -np.ones(len(m.points), int)
    remap[used] = np.arange(len(used))
    pts = m.points[used, :2]
    return text, pts, remap[quads], remap[tris]


def orient(pts, cells, ncorner):
    """Counter-clockwise corner order (CalculiX needs positive Jacobians)."""
    out = cells.copy()
    for k, c in enumerate(cells):
        p = pts[c[:ncorner]]
        area = 0.5 * sum(p[i, 0] * p[(i + 1) % ncorner, 1] - p[(i + 1) % ncorner, 0] * p[i, 1]
                         for i in range(ncorner))
        if area < 0:  # reverse: corners (0, n-1, ..., 1), midside i then lies on old edge n-1-i
            out[k, :ncorner] = [c[(ncorner - i) % ncorner] for i in range(ncorner)]
            out[k, ncorner:] = [c[ncorner + (ncorner - 1 - i)] for i in range(ncorner)]
    return out


def deck_text(p, pts, quads, tris, K, inc_max=None):
    """The CalculiX deck: quarter disc + driven platen strip, contact, material, step."""
    R, half = p["R"], 0.5 * p["stroke"]
    quads, tris = orient(pts, quads, 4), orient(pts, tris, 3)
    lines = ["** Soft plastic disc against frictionless rigid platens, quarter model (bench/vs_calculix.py)",
             f"** R = {R} mm, top platen travel {half} mm (half of the {p['stroke']} mm stroke), "
             f"{p['material']}: E {p['E']}, nu {p['nu']}, sigma_y0 {p['sy0']}, H {p['H']}, penalty {K:g}",
             "*NODE, NSET=NALL"]
    for i, (x, y) in enumerate(pts):
        lines.append(f"{i + 1}, {x:.12g}, {y:.12g}")
    n = len(pts)
    # the platen: one row of 8-node elements over x in [-0.1 R, 1.6 R], y in [R, R + 0.1 R]
    nx, x0, x1, t = 16, -0.1 * R, 1.6 * R, 0.1 * R
    xs = np.linspace(x0, x1, 2 * nx + 1)
    plat = {}
    for j, y in enumerate([R, R + 0.5 * t, R + t]):
        for i, x in enumerate(xs):
            if j == 1 and i % 2 == 1:
                continue
            n += 1
            plat[(i, j)] = n
            lines.append(f"{n}, {x:.12g}, {y:.12g}")
    platen_nodes = sorted(plat.values())
    lines.append("*ELEMENT, TYPE=CPE8R, ELSET=DISC")
    e = 0
    faces = []  # (element, face) of the arc
    r = np.hypot(pts[:, 0], pts[:, 1])
    on_arc = np.abs(r - R) < 1e-6 * R
    for c in quads:
        e += 1
        lines.append(f"{e}, " + ", ".join(str(v + 1) for v in c))
        for f in range(4):
            a, b = c[f], c[(f + 1) % 4]
            if on_arc[a] and on_arc[b]:
                faces.append((e, f + 1))
    if len(tris):
        lines.append("*ELEMENT, TYPE=CPE6, ELSET=DISC")
        for c in tris:
            e += 1
            lines.append(f"{e}, " + ", ".join(str(v + 1) for v in c))
            for f in range(3):
                a, b = c[f], c[(f + 1) % 3]
                if on_arc[a] and on_arc[b]:
                    faces.append((e, f + 1))
    lines.append("*ELEMENT, TYPE=CPE8, ELSET=PLATEN")
    first_platen = e + 1
    for i in range(nx):
        e += 1
        a, b = 2 * i, 2 * i + 2
        # corners counter-clockwise from bottom left, then midsides bottom, right, top, left
        lines.append(f"{e}, {plat[(a, 0)]}, {plat[(b, 0)]}, {plat[(b, 2)]}, {plat[(a, 2)]}, "
                     f"{plat[(a + 1, 0)]}, {plat[(b, 1)]}, {plat[(a + 1, 2)]}, {plat[(a, 1)]}")
    lines.append("*NSET, NSET=PLATEN")
    lines += [", ".join(str(v) for v in platen_nodes[k:k + 12]) for k in range(0, len(platen_nodes), 12)]
    symx = [i + 1 for i in range(len(pts)) if abs(pts[i, 0]) < 1e-9 * R]
    symy = [i + 1 for i in range(len(pts)) if abs(pts[i, 1]) < 1e-9 * R]
    for name, s in (("SYMX", symx), ("SYMY", symy)):
        lines.append(f"*NSET, NSET={name}")
        lines += [", ".join(str(v) for v in s[k:k + 12]) for k in range(0, len(s), 12)]
    lines.append("*SURFACE, NAME=SDISC, TYPE=ELEMENT")
    lines += [f"{el}, S{f}" for el, f in faces]
    lines.append("*SURFACE, NAME=SPLATEN, TYPE=ELEMENT")
    lines += [f"{first_platen + i}, S1" for i in range(nx)]
    lines += [f"*MATERIAL, NAME={p['material'].upper()}", "*ELASTIC", f"{p['E']:.10g}, {p['nu']:.10g}", "*PLASTIC"]
    for ep in (0.0, 0.5, 1.0, 2.0, 5.0):
        lines.append(f"{p['sy0'] + p['H'] * ep:.10g}, {ep:.10g}")
    lines += ["*MATERIAL, NAME=RIGID", "*ELASTIC", f"{1000 * p['E']:.10g}, 0.0",
              f"*SOLID SECTION, ELSET=DISC, MATERIAL={p['material'].upper()}", "1.0",
              "*SOLID SECTION, ELSET=PLATEN, MATERIAL=RIGID", "1.0",
              "*SURFACE INTERACTION, NAME=FRICTIONLESS",
              "*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR", f"{K:.6g}, {SIGMA_INF:g}, {C0:g}",
              "*CONTACT PAIR, INTERACTION=FRICTIONLESS, TYPE=NODE TO SURFACE", "SDISC, SPLATEN",
              "*BOUNDARY", "SYMX, 1, 1, 0.0", "SYMY, 2, 2, 0.0", "PLATEN, 1, 1, 0.0",
              "*STEP, NLGEOM, INC=100000", "*STATIC", f"{(inc_max or INC_MAX) / 4:g}, 1.0, 1e-7, {inc_max or INC_MAX:g}",
              "*BOUNDARY", f"PLATEN, 2, 2, {-half:.10g}",
              "*NODE PRINT, NSET=PLATEN, TOTALS=ONLY", "RF",
              "*END STEP", ""]
    return "\n".join(lines)


def parse_dat(path):
    """(time, total force fy of the platen set) from the .dat file, time 0 with force 0 first."""
    t, f = [0.0], [0.0]
    text = pathlib.Path(path).read_text().splitlines()
    for k, line in enumerate(text):
        m = re.search(r"total force \(fx,fy,fz\) for set PLATEN and time\s+(\S+)", line)
        if m:
            j = k + 1
            while not text[j].strip():
                j += 1
            vals = [float(v) for v in text[j].split()]
            t.append(float(m.group(1)))
            f.append(vals[1])
    return np.array(t), np.array(f)


def run_ccx(p, hs, K, work, inc_max=INC_MAX):
    """Mesh, deck, ccx; returns dict(stroke, force of the full disc, wall, nodes, elements, deck,
    geo). A directory that already holds a finished run of the very same deck is read, not rerun
    (its wall time is the one recorded then)."""
    work.mkdir(parents=True, exist_ok=True)
    geo, pts, quads, tris = mesh(p["R"], hs, work)
    deck = deck_text(p, pts, quads, tris, K, inc_max)
    done = work / "wall.txt"
    if not (done.is_file() and (work / "deck.inp").read_text() == deck):
        (work / "deck.inp").write_text(deck)
        done.unlink(missing_ok=True)
        t0 = time.perf_counter()
        proc = subprocess.run(["ccx", "-i", "deck"], cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
        wall = time.perf_counter() - t0
        (work / "ccx.log").write_text(proc.stdout)
        t, _ = parse_dat(work / "deck.dat")
        if proc.returncode != 0 or "Job finished" not in proc.stdout or abs(t[-1] - 1.0) > 1e-9:
            raise RuntimeError(f"ccx failed in {work} (rc {proc.returncode}, last time {t[-1]}):\n"
                               + "\n".join(proc.stdout.splitlines()[-20:]))
        done.write_text(f"{wall:.3f}\n")
    t, fy = parse_dat(work / "deck.dat")
    # full disc: the stroke is twice the quarter's platen travel and the force twice the quarter's
    # (the reaction on the platen is negative, downwards, in compression)
    return {"stroke": p["stroke"] * t, "force": -2.0 * fy, "wall": float(done.read_text()), "hs": hs, "K": K,
            "inc_max": inc_max, "nodes": len(pts), "quads": len(quads), "tris": len(tris), "deck": deck,
            "geo": geo, "increments": len(t) - 1}


def deviation(ref, curve, floor=0.02):
    """max over the reference points with stroke > floor * full stroke of |F - F_ref| / F_ref, and
    the same relative to the peak force; F interpolated (linearly) at the reference strokes."""
    s, F = ref["stroke"], ref["force"]
    keep = s > floor * s[-1]
    Fi = np.interp(s[keep], curve["stroke"], curve["force"])
    d = (Fi - F[keep]) / F[keep]
    k = int(np.argmax(np.abs(d)))
    return {"pointwise": float(d[k]), "at": float(s[keep][k]),
            "peak": float(np.max(np.abs(Fi - F[keep])) / np.max(np.abs(F)))}


def compax_history(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in ("top_uy", "top_fy")}


def smoothed(curve, strokes, window=SMOOTH_WINDOW):
    """Mean of the force over a stroke window centred on each stroke (NaN where the window leaves
    the curve): separates the trend from the saw-tooth of node-to-surface contact, whose force
    steps each time a slave node of the arc meets the platen."""
    fine = np.linspace(0.0, curve["stroke"][-1], 20001)
    F = np.interp(fine, curve["stroke"], curve["force"])
    out = np.full(len(strokes), np.nan)
    for k, s in enumerate(strokes):
        if s - window / 2 >= 0.0 and s + window / 2 <= fine[-1]:
            m = (fine >= s - window / 2) & (fine <= s + window / 2)
            out[k] = F[m].mean()
    return out


def ccx_version():
    out = subprocess.run(["ccx", "-v"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout
    m = re.search(r"Version\s+(\S+)", out)
    return m.group(1) if m else out.strip()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-compax", action="store_true", help="CalculiX reference only")
    ap.add_argument("--work", help="keep the runs here and reuse the finished ones (default: a temporary directory)")
    ap.add_argument("--compax-run", help="read this finished compax run of the scene at -mesh_h_surface "
                    f"{COMPAX_H} instead of running it")
    args = ap.parse_args(argv)
    if shutil.which("ccx") is None and os.geteuid() == 0 and shutil.which("apt-get"):
        # The peer is the bench's own dependency, not the simulator's: ./run.sh does not install it.
        print("bench/vs_calculix.py: installing calculix-ccx (apt-get)", flush=True)
        subprocess.run(["apt-get", "install", "-y", "calculix-ccx"], stdout=subprocess.DEVNULL, check=False)
    if shutil.which("ccx") is None or shutil.which("gmsh") is None:
        print("bench/vs_calculix.py: ccx or gmsh not found (apt-get install calculix-ccx gmsh): skipped")
        return []
    command = " ".join(["/usr/bin/python3", "bench/vs_calculix.py"] + list(sys.argv[1:] if argv is None else argv))
    p = problem()
    work = pathlib.Path(args.work or tempfile.mkdtemp(prefix="vs-calculix-"))

    def ccx(hs, K=PENALTY, inc=INC_MAX):
        r = run_ccx(p, hs, K, work / f"ccx_h{hs:g}_K{K:g}_inc{inc:g}", inc)
        print(f"ccx h_s {hs}, K {K:g}, increments <= {inc}: {r['nodes']} nodes, {r['quads']} CPE8R, "
              f"{r['increments']} increments, {r['wall']:.1f} s, F_end {r['force'][-1]:.4f}", flush=True)
        return r

    runs = [ccx(hs) for hs in H_SURFACE]
    ref = runs[-1]
    # sensitivities, on the coarsest mesh (the penalty's compliance p/K and the time-integration
    # error of the return map do not depend on the mesh to first order)
    checks = [("penalty x 10", ccx(H_SURFACE[0], K=PENALTY_CHECK), runs[0]),
              ("increments up to 4x longer", ccx(H_SURFACE[0], inc=4 * INC_MAX), runs[0])]
    rows = []

    def row(code, mesh_, K, r, dv, note):
        rows.append({"code": code, "mesh": mesh_, "K": K, "nodes": r["nodes"], "increments": r["increments"],
                     "wall": r["wall"], "F_end": r["force"][-1], "dev": dv["pointwise"], "dev10": dv["pointwise10"],
                     "dev_peak": dv["peak"], "dev_cx": float("nan"), "note": note})

    def dev(a, b):
        d = deviation(a, b)
        d["pointwise10"] = deviation(a, b, floor=0.1)["pointwise"]
        return d

    zero = {"pointwise": 0.0, "pointwise10": 0.0, "peak": 0.0}
    for r in runs:
        row("CalculiX", f"CPE8R h_s {r['hs']:g}", f"{r['K']:.0e}", r, dev(ref, r) if r is not ref else zero,
            "reference" if r is ref else "mesh level")
    for name, r, base in checks:
        row("CalculiX", f"CPE8R h_s {r['hs']:g}", f"{r['K']:.0e}", r, dev(base, r), f"{name}: against h_s {base['hs']:g}")
    d_mesh = [dev(ref, r) for r in runs[:-1]]
    d_pen, d_inc = dev(checks[0][2], checks[0][1]), dev(checks[1][2], checks[1][1])
    # the finest mesh's own error: with differences d0 (coarsest) and d1 (middle) to the finest and
    # the ratio r of the sizes, an error C h^q gives d0/d1 = r^q + 1 and leaves d1 / (r^q - 1) on
    # the finest; where no positive order shows (d0 <= 2 d1), first order is assumed, d1 / (r - 1)
    ratio = H_SURFACE[-3] / H_SURFACE[-2]  # the estimates use the three finest levels
    own = {}
    for key in ("pointwise", "pointwise10", "peak"):
        d0, d1 = abs(d_mesh[-2][key]), abs(d_mesh[-1][key])
        q = float(np.log(d0 / d1 - 1.0) / np.log(ratio)) if d0 > 2 * d1 else float("nan")
        own[key] = (q, d1 / (ratio ** q - 1.0) if np.isfinite(q) and q > 0 else d1 / (ratio - 1.0))
    # the same with the saw-tooth of node-to-surface contact taken out: trends (smoothed()) compared
    # on the strokes past 10% of the full stroke where the window fits, and the saw-tooth's own
    # amplitude, max |F / trend - 1|, of each level
    grid = np.linspace(0.1 * ref["stroke"][-1], ref["stroke"][-1], 541)
    trend = [smoothed(r, grid) for r in runs]
    ok = np.isfinite(trend[-1])
    d_trend = [float(np.max(np.abs(t[ok] / trend[-1][ok] - 1.0))) for t in trend[:-1]]
    q_trend = (float(np.log(d_trend[-2] / d_trend[-1] - 1.0) / np.log(ratio)) if d_trend[-2] > 2 * d_trend[-1]
               else float("nan"))
    e_trend = (d_trend[-1] / (ratio ** q_trend - 1.0) if np.isfinite(q_trend) and q_trend > 0
               else d_trend[-1] / (ratio - 1.0))
    saw = [float(np.max(np.abs(np.interp(grid[ok], r["stroke"], r["force"]) / t[ok] - 1.0)))
           for r, t in zip(runs, trend)]
    def trend_change(base, r):
        tb, tr = smoothed(base, grid), smoothed(r, grid)
        m = np.isfinite(tb) & np.isfinite(tr)
        return float(np.max(np.abs(tr[m] / tb[m] - 1.0))), float(r["force"][-1] / base["force"][-1] - 1.0)

    t_pen, t_inc = trend_change(checks[0][2], checks[0][1]), trend_change(checks[1][2], checks[1][1])
    compax, compax_runs = None, []
    if not args.no_compax:
        # compax whole and as the quarter model CalculiX solves (-symmetry_planes), at three levels,
        # one after the other on this machine after the CalculiX runs.
        for hs in COMPAX_LEVELS:
            for model, scene, travel in (("full", SCENE, 1.0), ("quarter", QUARTER, 2.0)):
                if args.compax_run and model == "full" and hs == COMPAX_H:
                    run = pathlib.Path(args.compax_run)
                    h = compax_history(run / "history.csv")
                    summary = __import__("json").loads((run / "summary.json").read_text())
                    wall = summary["wall_time"]
                else:
                    m = benchlib.measure(scene, ["-mesh_h_surface", str(hs), "-output_fields_every", "100000"])
                    h, summary, wall = m["history"], m["summary"], m["wall"]
                # the quarter's platen travels half the stroke; both report the whole disc's force
                c = {"stroke": -travel * np.array(h["top_uy"]), "force": -np.array(h["top_fy"]), "wall": wall,
                     "nodes": summary["nodes"], "increments": summary["steps"], "hs": hs, "model": model}
                dc = dev(ref, c)
                dc["trend"] = float(np.max(np.abs(smoothed(c, grid)[ok] / trend[-1][ok] - 1.0)))
                compax_runs.append((c, dc))
                if model == "full" and hs == COMPAX_H:
                    compax = c
                    cdc = dc
                print(f"compax {model} h {hs}: {wall:.1f} s, F_end {c['force'][-1]:.4f}, deviation {dc}", flush=True)
        # compax's own converged curve: the Richardson extrapolation of the three full-disc levels
        # (halving h), on the strokes past 10%; every run's error against it too
        full = [c for c, _ in compax_runs if c["model"] == "full"]
        own_grid = np.linspace(0.1 * ref["stroke"][-1], ref["stroke"][-1], 271)
        F = [np.interp(own_grid, c["stroke"], c["force"]) for c in full]
        d12, d23 = np.max(np.abs(F[0] - F[1])), np.max(np.abs(F[1] - F[2]))
        q_cx = float(np.log2(d12 / d23)) if d12 > d23 else 1.0
        F_cx = F[2] + (F[2] - F[1]) / (2.0 ** q_cx - 1.0)
        def against_compax(c):
            d = np.interp(own_grid, c["stroke"], c["force"]) / F_cx - 1.0
            return float(d[np.argmax(np.abs(d))])
        for r, c in zip(rows, runs + [x[1] for x in checks]):
            r["dev_cx"] = against_compax(c)
        for c, dc in compax_runs:
            row("compax", f"P2 h_surface {c['hs']:g} {c['model']}", "halo", c, dc, "against the reference")
            rows[-1]["dev_cx"] = against_compax(c)
        dc = cdc
    # the reference data
    DATA.mkdir(parents=True, exist_ok=True)
    with open(DATA / "force.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["stroke_mm", "force_N_per_mm"])
        for s, F in zip(ref["stroke"], ref["force"]):
            w.writerow([f"{s:.9g}", f"{F:.9g}"])
    (DATA / "mesh.geo").write_text(ref["geo"])
    with open(DATA / "deck.inp.gz", "wb") as raw, gzip.GzipFile("deck.inp", "wb", fileobj=raw, mtime=0) as f:
        f.write(ref["deck"].encode())  # mtime 0: the same deck gives the same bytes
    gmsh_version = subprocess.run(["gmsh", "--version"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  text=True).stdout.strip()
    q10, e10 = own["pointwise10"]
    raw10 = ", ".join(f"{d['pointwise10']:+.3%}" for d in d_mesh)
    raw_peak = ", ".join(f"{d['peak']:.3%}" for d in d_mesh)
    own_text = (f"the raw differences do not show an order (pointwise past 10% of the stroke: "
                f"{raw10}; of the peak: {raw_peak}), being dominated by the saw-tooth of "
                f"node-to-surface contact, which steps the force each time a node of the arc meets the "
                f"platen: its amplitude about the trend (mean over {SMOOTH_WINDOW} mm of stroke) is "
                f"{', '.join(f'{a:.3%}' for a in saw)} on the meshes. The trends converge: "
                f"differences to the finest {', '.join(f'{d:.3%}' for d in d_trend)}; "
                + (f"order {q_trend:.2f} on the three finest" if np.isfinite(q_trend) else
                   "no order shows on the three finest (the last difference is more than half the one "
                   "before), so first order is assumed")
                + f", estimated error of the finest trend {e_trend:.3%}")
    if np.isfinite(q10):
        own_text += f"; for the record, the raw pointwise figures give order {q10:.2f} and {e10:.3%}"
    sens_text = (f"Penalty K x 10 (coarsest mesh): trend {t_pen[0]:.3%}, final force {t_pen[1]:+.3%}, raw "
                 f"pointwise {d_pen['pointwise10']:+.3%} (the saw-tooth's phase moves); with the penalty's "
                 f"compliance ~ 1/K, K = {PENALTY:g} lies about {t_pen[1] / 9 * 10:.2%} below the rigid limit "
                 f"at the end. Increments up to 4 x longer (coarsest mesh; CalculiX's own control takes "
                 f"{checks[1][1]['increments']} increments instead of {checks[1][2]['increments']}): trend "
                 f"{t_inc[0]:.3%}, final force {t_inc[1]:+.3%}, raw {d_inc['pointwise10']:+.3%}. Error budget of "
                 f"this curve past 10% of the stroke: trend {e_trend:.3%} (mesh) + {t_pen[0] / 0.9:.3%} (penalty, "
                 f"from the K x 10 change with an error ~ 1/K) + time steps {t_inc[0]:.3%} (the whole change "
                 f"with 4 x longer increments) + saw-tooth {saw[-1]:.3%} = "
                 f"{e_trend + t_pen[0] / 0.9 + t_inc[0] + saw[-1]:.2%} (a sum of estimates, the mesh term resting on the assumed order).")
    cmp_text = ""
    if compax:
        cmp_text = (f"compax (P2, h_surface {COMPAX_H}, {compax['wall']:.0f} s) against it: "
                    f"{dc['pointwise10']:+.3%} pointwise past 10% of the stroke, {dc['pointwise']:+.3%} past 2%, "
                    f"{dc['peak']:.3%} of the peak, {dc['trend']:.3%} between the trends; final force {compax['force'][-1]:.3f} against "
                    f"{ref['force'][-1]:.3f} N/mm.")
    readme = f"""# CalculiX reference: soft plastic disc between frictionless rigid platens

Peer curve of `tests/integration/test_plastic_disc.py::test_force_curve_against_calculix` (issue 29).
Made by

    {command}

(--work keeps the runs in a directory and reads those whose deck is unchanged instead of rerunning
them; --compax-run reads a finished run of `compax -options_file_yaml
inputs/verification/plastic_disc_soft.yaml -mesh_h_surface {COMPAX_H}` instead of starting one; CalculiX {ccx_version()}, Debian package calculix-ccx: `apt-get install calculix-ccx`; gmsh
{gmsh_version}). The script writes the mesh script, runs gmsh, writes the deck, runs ccx and
parses the .dat file; everything below is its output. The model is described in the docstring of
bench/vs_calculix.py.

* Problem: `inputs/verification/plastic_disc_soft.yaml`, R = {p['R']} mm, material {p['material']}
  (E = {p['E']:g} MPa, nu = {p['nu']}, sigma_y0 = {p['sy0']:g} MPa, H = {p['H']:g} MPa, linear
  isotropic hardening), plane strain, finite strain, top platen travel {p['stroke']} mm, bottom fixed.
* `force.csv`: platen force of the full disc per unit thickness (N/mm) against the stroke (the
  relative approach of the platens, mm), one row per converged CalculiX increment.
* `deck.inp.gz`: the deck (`gunzip -k deck.inp.gz && ccx -i deck` reruns it), written by the script
  from `mesh.geo` (`gmsh -2 mesh.geo -format msh22`, read with meshio). Quarter x >= 0, y >= 0
  with symmetry conditions, {ref['quads']} CPE8R elements, {ref['nodes']} nodes; size {ref['hs']:.4g}
  mm on the arc that meets the platen, {FREE_RATIO * ref['hs']:.4g} mm on the rest, {INTERIOR_RATIO * ref['hs']:.4g} mm
  inside. *PLASTIC: sigma_y0 + H eps_p (true stress against equivalent plastic strain), NLGEOM. Platen:
  a driven stiff strip; frictionless node-to-surface penalty contact, PRESSURE-OVERCLOSURE=LINEAR,
  K = {PENALTY:g} MPa/mm. Stroke = 2 x the quarter's platen travel, force = 2 x the quarter's platen
  reaction. {ref['increments']} increments (each at most {INC_MAX} of the step), {ref['wall']:.0f} s wall.
* Its own error (deviations: max of |F - F_ref| / F_ref over the reference points past 10% of the
  stroke, F interpolated on the reference strokes). Mesh family h_s {', '.join(f"{h:.4g}" for h in H_SURFACE)}
  (ratio sqrt 2): {own_text}.
  {sens_text}
* {cmp_text or 'compax not run.'}
"""
    (DATA / "README.md").write_text(readme)
    cols = [("code", "code", ""), ("mesh", "mesh", ""), ("K", "penalty (MPa/mm)", ""), ("nodes", "nodes", ""),
            ("increments", "steps", ""), ("wall", "wall (s)", ".1f"), ("F_end", "force at 30% (N/mm)", ".3f"),
            ("dev10", "max deviation past 10% of the stroke", "+.3%"),
            ("dev", "past 2%", "+.3%"), ("dev_peak", "relative to the peak", ".3%"),
            ("dev_cx", "against compax's extrapolation past 10%", "+.3%"), ("note", "", "")]
    notes = f"""Runs one after the other on {benchlib.machine()}: CalculiX (one thread), then compax.
Reference: CalculiX {ccx_version()}, quarter disc, CPE8R h_s {ref['hs']:.4g} mm, node-to-surface penalty
K = {PENALTY:g} MPa/mm (data, deck and README: tests/data/calculix/plastic_disc_soft/). Deviation:
max over the reference points past 10% (2%) of the stroke of (F - F_ref)/F_ref, F interpolated on the
reference strokes; and max |F - F_ref| over the peak force. CalculiX's own error: {own_text}.
{sens_text} {cmp_text} The test asserts the 10% figure within 1%."""
    if compax_runs:
        notes += "\n\n" + speed_text(rows, q_cx)
        plot(rows)
    benchlib.write_study("vs_calculix", "Plastic disc against CalculiX (issues 28 and 29)", rows, cols, notes)
    return rows


def speed_text(rows, q_cx):
    """For each CalculiX mesh level but the reference: the fastest compax run with an error at most
    its own, against each of the two references, and the ratio of their times."""
    out = [f"Work precision (docs/vs_calculix.png). compax's own reference: the Richardson extrapolation of its "
           f"three full-disc levels (observed order {q_cx:.2f}). Speed at equal or lower error, each CalculiX mesh "
           f"level against the fastest compax run (full or quarter) whose error is at most its own:"]
    cx = [r for r in rows if r["code"] == "compax"]
    for key, name in (("dev10", "against CalculiX's finest"), ("dev_cx", "against compax's extrapolation")):
        parts = []
        # the finest CalculiX mesh is its own reference: it has an error only against compax's
        ccx = [r for r in rows if r["code"] == "CalculiX" and r["note"] in ("mesh level", "reference") and r[key] != 0.0]
        for r in ccx:
            ok = [c for c in cx if abs(c[key]) <= abs(r[key])]
            if ok:
                c = min(ok, key=lambda c: c["wall"])
                parts.append(f"{r['mesh']} ({abs(r[key]):.3%}, {r['wall']:.0f} s) against {c['mesh']} "
                             f"({abs(c[key]):.3%}, {c['wall']:.1f} s): {r['wall'] / c['wall']:.0f}x")
            else:
                parts.append(f"{r['mesh']} ({abs(r[key]):.3%}): no compax run as accurate")
        out.append(f"{name}: " + "; ".join(parts) + ".")
    return " ".join(out)


def plot(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, key, title in ((axes[0], "dev10", "error against CalculiX's finest mesh"),
                           (axes[1], "dev_cx", "error against compax's extrapolation")):
        for label, sel, style in (("CalculiX (quarter, CPE8R)", lambda r: r["code"] == "CalculiX" and r["note"] in ("mesh level", "reference"), "s-"),
                                  ("compax full disc (P2)", lambda r: r["code"] == "compax" and r["mesh"].endswith("full"), "o-"),
                                  ("compax quarter (P2)", lambda r: r["code"] == "compax" and r["mesh"].endswith("quarter"), "^-")):
            pts = [(abs(r[key]), r["wall"]) for r in rows if sel(r) and np.isfinite(r[key]) and abs(r[key]) > 0]
            if pts:
                ax.loglog(*zip(*pts), style, label=label)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("max |F/F_ref - 1| past 10% of the stroke")
        ax.set_ylabel("wall time (s)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Soft plastic disc to 30% of D: run time against error")
    fig.tight_layout()
    fig.savefig(PLOT, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
