"""A 16-particle ductile assembly compacted in a die (issue "Particle-particle contact", items 3-5):
inputs/case2_soft.yaml (4 x 4 soft ductile discs, R = 0.25 mm, die [0,2] x [0,2], frictionless) on
a coarse mesh, run to the stop at relative density 0.92. Many contacts form and grow; the run must
complete, keep penetrations small and stay in equilibrium at every step.
"""
import math

import numpy as np
import pytest

import compax_run

SCENE = compax_run.scene("case2_soft.yaml")
WALLS = ["left", "right", "bottom", "punch"]
# Coarse enough for the default suite (about 30 s): P2, h_surface = R/5.
COARSE = ["-mesh_h_surface", "0.05", "-mesh_h_interior", "0.1", "-output_fields_every", "100000"]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("case2_soft")
    compax_run.run(SCENE, out, *COARSE)
    return compax_run.history(out), compax_run.summary(out)


def test_compacts_to_the_target_density_and_stops(run):
    """The assembly reaches relative density 0.92 and the run ends there, completed, at the first
    step past it."""
    h, s = run
    d = h["relative_density"]
    assert s["status"] == "completed"
    assert "-stop_relative_density 0.92" in s["stop_reason"]
    assert d[-1] >= 0.92 and d[-2] < 0.92
    assert all(b >= a for a, b in zip(d, d[1:])), "density must grow with the punch travel"


def test_penetration_ratio_stays_below_a_tenth(run):
    """With the default contact settings the largest penetration over halo thickness stays below
    0.1 (the paper's stable range) at every step."""
    h, _ = run
    assert max(h["max_penetration_ratio"]) < 0.1


def test_global_equilibrium_every_step(run):
    """The rigid-body forces sum to zero at every accepted step (no body forces; the balanced
    weighting makes particle-particle action equal reaction). Bound 1e-5 of the punch force plus
    1e-4 N/mm: the Newton tolerance (1e-9 of the step's initial residual, or 1e-11 E L = 1e-6 N/mm
    absolute) on each of ~1e4 residual entries sums to at most sqrt(1e4) times it, plus the
    regularizing springs (relative 1e-8); measured 4e-7 of the punch force, 1.2e-6 N/mm before
    the punch touches."""
    h, _ = run
    for i in range(len(h["step"])):
        fx = sum(h[f"{w}_fx"][i] for w in WALLS)
        fy = sum(h[f"{w}_fy"][i] for w in WALLS)
        assert math.hypot(fx, fy) <= 1e-5 * abs(h["punch_fy"][i]) + 1e-4, h["step"][i]


def test_density_follows_plastic_incompressibility(run):
    """Relative density against the closed form for incompressible particles in a rigid die,
    D = A_particles / A_die = 16 pi R^2 / (2 (2 - delta)) with delta the punch travel: J2 plastic
    flow keeps the area, only the elastic volume change (p/K < 0.4 %, K = E/(3(1 - 2 nu)) =
    1.9e5 MPa against mean stresses below 700 MPa) and the P2 geometry of the initial discs
    (pi/4 to 5e-9) remain. Bound 1 %."""
    h, _ = run
    for d, uy in zip(h["relative_density"], h["punch_uy"]):
        ref = 16 * math.pi * 0.25 ** 2 / (2 * (2 + uy))
        assert abs(d / ref - 1) < 0.01, (d, ref)


def test_punch_force_rises_steeply_near_full_density(run):
    """The punch force grows ever faster as the voids close (the convex form of the paper's Fig. 8):
    the slope dF/d(density), fitted over the density ranges 0.80-0.85, 0.85-0.90 and 0.90-0.92,
    increases from range to range, the last at least 1.5 times the first (measured 1590, 2350,
    3790 N/mm per unit density: 2.4 times)."""
    h, _ = run
    f = np.array([-v for v in h["punch_fy"]])
    d = np.array(h["relative_density"])

    def slope(lo, hi):
        m = (d >= lo) & (d <= hi)
        assert m.sum() >= 3, (lo, hi)
        return np.polyfit(d[m], f[m], 1)[0]

    s1, s2, s3 = slope(0.80, 0.85), slope(0.85, 0.90), slope(0.90, 0.93)
    print("slopes", s1, s2, s3)
    assert 0 < s1 < s2 < s3
    assert s3 > 1.5 * s1


def test_contact_search_time_is_reported_apart(run):
    """summary.json splits particle-contact detection from the contact laws: on a scene whose
    particles touch, the search takes measurable time, less than the whole contact evaluation."""
    _, s = run
    ts = s["time_split"]
    assert 0.0 < ts["contact_search"] < ts["contact"] + ts["contact_search"] < s["wall_time"]
