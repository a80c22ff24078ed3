"""Punch-force curves of the rearrangement scene (inputs/verification/rearrangement.yaml) compared
as means over travel windows: tests/study/test_hybrid.py, tests/integration/test_hybrid_accuracy.py
and bench/hybrid_reference.py. Why windows: the explicit force carries elastic ringing (the large
disc's fundamental period is about 2 D / c = 0.6 us, the small discs' 0.2 us), which a window of
0.0025 mm (25 us at 100 mm/s, 40 or more periods) averages out, while 20 windows over the 0.05 mm
travel still resolve the rearrangement."""
import numpy as np

WINDOW = 0.0025        # travel window of the force comparison (mm)
TRAVEL = 0.05          # punch travel of the scene (mm)


def curve(h, quasi_static_only=False):
    """(travel, force) of the punch, from the origin, as numpy arrays (travel > 0 downwards)."""
    u = -np.asarray(h["punch_uy"])
    f = -np.asarray(h["punch_fy"])
    if quasi_static_only:
        keep = np.array([s != "explicit" for s in h["stage"]])
        u, f = u[keep], f[keep]
    return np.concatenate([[0.0], u]), np.concatenate([[0.0], f])


def window_means(u, f, edges):
    """Mean of the piecewise-linear curve f(u) over each window [edges[i], edges[i+1]]."""
    return np.array([np.mean(np.interp(np.linspace(a, b, 401), u, f)) for a, b in zip(edges[:-1], edges[1:])])


def means(c):
    """Window means of the curve c = (travel, force) over the windows of WINDOW from 0 to TRAVEL."""
    return window_means(*c, np.arange(0.0, TRAVEL + 1e-12, WINDOW))


def deviation_from_means(mr, other):
    """Per-window relative deviation |mean_other - mr| / mr of the curve `other` from the reference
    window means mr, over the windows whose reference mean exceeds 20% of the largest, with the
    windows' left edges."""
    edges = np.arange(0.0, TRAVEL + 1e-12, WINDOW)
    mr, mo = np.asarray(mr), means(other)
    keep = mr > 0.2 * mr.max()
    return edges[:-1][keep], np.abs(mo[keep] - mr[keep]) / mr[keep]


def deviation(ref, other):
    """deviation_from_means for a reference curve."""
    return deviation_from_means(means(ref), other)
