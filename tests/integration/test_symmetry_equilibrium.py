"""Mirror symmetry and global equilibrium of a die compaction (inputs/verification/die_2x2_soft.yaml).

Four soft ductile discs (R = 0.25 mm, von Mises, finite strain, P2) in a frictionless rigid die
[0, 1] x [0, 1], the punch moving down by 0.1 mm. Scene and meshes are mirror-symmetric about
x = 0.5 (each disc mesh is symmetric about its vertical axis), so the discrete problem is, and the
computed solution must be, up to round-off.

Symmetry tolerance, 1e-6 relative: in exact arithmetic every Newton iterate of a mirror-symmetric
problem started from a symmetric state is symmetric, so asymmetry is round-off amplified by the
tangent's conditioning. The worst case is kappa ~ 1e8 (a mode held only by the regularizing springs,
alpha = 1e-8 of E: a disc's rigid rotation in frictionless contact, the floating discs of the first
steps), giving eps * kappa ~ 1e-8; 1e-6 leaves a factor 100 for the plastic and contact active
sets, while any genuine bias (a contact search or tie-break depending on node order, a wrong sign
in a term odd in x) gives an asymmetry of the order of the solution itself.

The run is the scene as it is (~40 s): the whole punch travel, so the symmetry is checked through
yielding and particle-particle contact at large strain, where a bias would grow. Fields are
written only at the last step (-output_fields_every), for the mirror check of the displacement
field.
"""
import math

import h5py
import numpy as np
import pytest

import compax_run

SCENE = compax_run.scene("verification/die_2x2_soft.yaml")
WALLS = ["left", "right", "bottom", "punch"]
E = 1.96e5              # soft_ductile (inputs/materials.yaml)
L = 0.5                 # force length scale: the particle diameter (Simulation: E * L)
ALPHA = 1e-8            # -solver_regularization default
AREA = 4 * math.pi * 0.25 ** 2  # particle area (reference; J ~ 1 in the elastic-plastic range)
SYM = 1e-6


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("die_2x2_soft")
    compax_run.run(SCENE, d, "-output_fields_every", 100000)
    return d, compax_run.history(d), compax_run.summary(d)


def test_punch_and_wall_forces_mirror_symmetric(run):
    """At every accepted step the wall forces are mirror images: |F_left,x + F_right,x| and the
    horizontal forces of punch and bottom are below 1e-6 of |F_punch,y|.

    (For frictionless flat walls F_punch,x and F_bottom,x vanish identically, so with them
    F_left,x + F_right,x = 0 is also horizontal equilibrium; the mirror checks that equilibrium
    does not imply are in the next tests.)"""
    _, h, _ = run
    worst = 0.0
    for i in range(len(h["step"])):
        P = abs(h["punch_fy"][i])
        lr = abs(h["left_fx"][i] + h["right_fx"][i])
        assert lr <= SYM * P, (i, lr, P)
        assert abs(h["punch_fx"][i]) <= SYM * P
        assert abs(h["bottom_fx"][i]) <= SYM * P
        if P > 0:
            worst = max(worst, lr / P)
    print(f"{len(h['step'])} steps: worst |F_left,x + F_right,x| / |F_punch,y| = {worst:.2e}")
    assert max(abs(f) for f in h["left_fx"]) > 1.0  # the side walls do carry load


def test_side_wall_contacts_mirror_symmetric(run):
    """At every accepted step the left and right wall contacts are mirror images: penetration
    (contact Gauss points) within 1e-6 relative; contact width and peak nodal pressure within 1e-6
    relative at the steps where both walls carry force.

    Width and peak pressure are nodal measures: before a wall carries force, nodes touch it at
    round-off gaps (1e-12 mm, no Gauss point in contact), where their relative values are
    round-off themselves, so those steps are not compared."""
    _, h, _ = run
    worst = {"penetration": 0.0, "contact_width": 0.0, "peak_pressure": 0.0}
    loaded = 0
    for i in range(len(h["step"])):
        both = h["left_fx"][i] != 0.0 and h["right_fx"][i] != 0.0
        loaded += both
        for q in worst:
            if q != "penetration" and not both:
                continue
            a, b = h["left_" + q][i], h["right_" + q][i]
            s = max(abs(a), abs(b))
            if s == 0.0:
                continue
            worst[q] = max(worst[q], abs(a - b) / s)
            assert abs(a - b) <= SYM * s, (i, q, a, b)
    print(f"{loaded} loaded steps; worst relative left/right differences: "
          + ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))
    assert loaded >= 0.5 * len(h["step"])


def test_displacement_field_mirror_symmetric(run):
    """At the last step the displacement field is the mirror image of itself about x = 0.5:
    u_x(x, y) = -u_x(1 - x, y), u_y(x, y) = u_y(1 - x, y) at every node, within 1e-6 of max|u|."""
    d, _, _ = run
    with h5py.File(d / "fields.h5", "r") as f:
        X = f["mesh/geometry"][:]
        topo = f["mesh/topology"][:]
        last = max(int(k) for k in f["steps"].keys())
        u = f[f"steps/{last}/point/displacement"][:, :2]
        cell_particle = f[f"steps/{last}/cell/particle_id"][:].astype(int)
    node_particle = np.full(len(X), -1)
    for c, p in zip(topo, cell_particle):
        node_particle[c] = p
    assert (node_particle >= 0).all()
    # Touching discs share reference points (e.g. (0.25, 0.5)): pair nodes particle by particle.
    npart = node_particle.max() + 1
    centres = np.array([X[node_particle == p].mean(axis=0) for p in range(npart)])
    mirror_of = {}
    for p in range(npart):
        q = int(np.argmin(np.linalg.norm(centres - [1.0 - centres[p, 0], centres[p, 1]], axis=1)))
        assert np.linalg.norm(centres[q] - [1.0 - centres[p, 0], centres[p, 1]]) < 1e-9
        mirror_of[p] = q
    key = {(node_particle[i], round(x, 9), round(y, 9)): i for i, (x, y) in enumerate(X)}
    assert len(key) == len(X)
    j = np.array([key[(mirror_of[node_particle[i]], round(1.0 - x, 9), round(y, 9))]
                  for i, (x, y) in enumerate(X)])
    asym = max(np.abs(u[:, 0] + u[j, 0]).max(), np.abs(u[:, 1] - u[j, 1]).max())
    umax = np.abs(u).max()
    print(f"last step (fields output {last}): {len(X)} nodes, max|u| = {umax:.4e} mm, mirror asymmetry {asym:.2e} mm "
          f"({asym / umax:.2e} relative)")
    assert umax > 0.09  # the punch travel reached the particles
    assert asym <= SYM * umax


def test_global_equilibrium(run):
    """At every accepted step the forces of all rigid bodies sum to zero (quasi-static, no body
    forces), within the bound the solver's stopping test and the regularizing springs allow.

    Summed over all nodes, R = f_int - f_contact + f_reg has sum(f_int) = 0 (every element is
    self-equilibrated) and the particle-particle forces sum to zero (each pair's action and
    reaction), so sum(F_bodies) = sum(f_reg) - sum(R):
    - |sum R| <= sqrt(N) |R|, |R| <= max(1e-11 E L, 1e-9 |R0|): sqrt(N) 1e-11 E L absolute, plus
      1e-7 |F_punch,y| for the relative test (sqrt(N) ~ 66 times 1e-9, the predictor residual R0
      being at most of the order of the load);
    - the springs exert alpha E / L^2 V_n du_n per node, at most alpha E A / L^2 max|du| in all,
      max|du| taken as the punch's travel in the step.
    A body force left out or counted twice, or particle contact forces without their reaction,
    violates this by a fraction of the load. Measured: at most 10% of the bound."""
    _, h, s = run
    N = s["nodes"]
    worst, prev = 0.0, 0.0
    for i in range(len(h["step"])):
        fx = sum(h[b + "_fx"][i] for b in WALLS)
        fy = sum(h[b + "_fy"][i] for b in WALLS)
        du = abs(h["punch_uy"][i] - prev)
        prev = h["punch_uy"][i]
        tol = (math.sqrt(N) * 1e-11 * E * L + 1e-7 * abs(h["punch_fy"][i])
               + ALPHA * E * AREA / L ** 2 * du)
        worst = max(worst, math.hypot(fx, fy) / tol)
        assert math.hypot(fx, fy) <= tol, (i, fx, fy, tol)
    print(f"{len(h['step'])} steps: worst |sum F| / bound = {worst:.3f}; final punch force "
          f"{h['punch_fy'][-1]:.4f} N/mm")
    assert abs(h["punch_fy"][-1]) > 10.0
