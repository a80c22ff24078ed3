"""Features of a punch-force curve with fracture: the first peak, the drop after it and the re-rise.

Explicit force curves ring (elastic waves between the punch and the particles), so the curve is
first averaged over windows of punch travel (window_means); the features are read off the means.

first_peak(u, f, drop=0.3): the first window whose mean is followed, before the force exceeds it
again, by a window at most (1 - drop) times it. Returns a dict with the peak's travel and force,
the trough (lowest mean between the peak and the first window back above the peak, or the end),
the relative drop, and `rerise_travel`: the first travel after the trough where the mean is back
above trough + drop * peak (None if it never is). Returns None when no window qualifies.
"""
import numpy as np


def window_means(u, f, width):
    """Travel at the window centres and the mean force over each window [k w, (k+1) w]."""
    u, f = np.asarray(u, float), np.asarray(f, float)
    order = np.argsort(u, kind="stable")
    u, f = u[order], f[order]
    n = int(np.floor((u.max() - u.min()) / width))
    edges = u.min() + width * np.arange(n + 1)
    means = np.array([np.mean(np.interp(np.linspace(a, b, 101), u, f)) for a, b in zip(edges[:-1], edges[1:])])
    return 0.5 * (edges[:-1] + edges[1:]), means


def first_peak(u, f, drop=0.3):
    u, f = np.asarray(u, float), np.asarray(f, float)
    for i in range(len(f)):
        if f[i] <= 0.0:
            continue
        later = f[i + 1:]
        above = np.nonzero(later > f[i])[0]
        stop = above[0] if len(above) else len(later)
        if stop == 0 or later[:stop].min() > (1.0 - drop) * f[i]:
            continue
        j = i + 1 + int(np.argmin(later[:stop]))
        out = {"peak_travel": float(u[i]), "peak_force": float(f[i]), "trough_travel": float(u[j]),
               "trough_force": float(f[j]), "drop": float(1.0 - f[j] / f[i]), "rerise_travel": None}
        back = np.nonzero(f[j:] >= f[j] + drop * f[i])[0]
        if len(back):
            out["rerise_travel"] = float(u[j + back[0]])
        return out
    return None
