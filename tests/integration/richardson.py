"""Richardson extrapolation over three meshes of one family, for convergence references built from
compax's own runs (issue 29, item 3).

f(h) = f_inf + C h^p. From three (h, f) the observed order p solves
(f1 - f2) / (f2 - f3) = (h1^p - h2^p) / (h2^p - h3^p) (bisection; the ratios h1/h2 and h2/h3 need
not be equal), then C and f_inf follow. The error stated for f_inf is the grid convergence index of
the finest pair (Roache 1994, safety factor 1.25): 1.25 |f3 - f2| / (r^p - 1), r = h2/h3, which
bounds |f3 - f_inf| with a margin for the uncertainty of p.
"""
import math


def extrapolate(h, f):
    """dict(p, f_inf, C, error) for three meshes h[0] > h[1] > h[2] with values f."""
    (h1, h2, h3), (f1, f2, f3) = h, f
    if not h1 > h2 > h3 > 0:
        raise ValueError("meshes must be given coarse to fine")
    d12, d23 = f1 - f2, f2 - f3
    if d12 == 0 or d23 == 0 or (d12 > 0) != (d23 > 0):
        raise ValueError(f"values {f} do not converge monotonically: no Richardson extrapolation")
    target = d12 / d23

    def g(p):
        return (h1 ** p - h2 ** p) / (h2 ** p - h3 ** p) - target

    lo, hi = 0.05, 10.0
    if g(lo) * g(hi) > 0:
        raise ValueError(f"no order p in [{lo}, {hi}] fits the values {f}")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if g(lo) * g(mid) <= 0:
            hi = mid
        else:
            lo = mid
    p = 0.5 * (lo + hi)
    C = d23 / (h2 ** p - h3 ** p)
    f_inf = f3 - C * h3 ** p
    r = h2 / h3
    return {"p": p, "f_inf": f_inf, "C": C, "error": 1.25 * abs(d23) / (r ** p - 1.0)}


def observed_order(h, e):
    """Order of convergence from two meshes' errors against a reference: ln(e1/e2) / ln(h1/h2)."""
    return math.log(e[0] / e[1]) / math.log(h[0] / h[1])
