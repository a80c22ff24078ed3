"""Yield-surface fits of (p, q) points for continuum codes (python/yield_sweep.py).

p is the mean stress, compression positive; q the von Mises equivalent stress (MPa).

Modified Cam-Clay ellipse:   q^2 + M^2 p (p - p_c) = 0
    linear in (M^2, M^2 p_c): q^2 = -M^2 p^2 + M^2 p_c p, solved by least squares.

Drucker-Prager cap (the Abaqus form, with K = 1 so t = q, and transition parameter alpha = 0):
    shear failure  F_s = q - p tan(beta) - d = 0                        for p <= p_a
    cap            F_c = sqrt((p - p_a)^2 + (R q)^2) - R (d + p_a tan(beta)) = 0   for p >= p_a
    hydrostatic yield p_b = p_a + R (d + p_a tan(beta)).
The four parameters (d, beta, R, p_a) are fitted by Levenberg-Marquardt on the residuals F of
the points (MPa), each point measured on the branch its p selects. Points all on the cap (closed-
die to isostatic paths at one density) do not fix d and beta separately: the fit then reports a
large condition number and the parameters are only as good as the points.
"""
import math

import numpy as np


def fit_cam_clay(p, q):
    """(M, p_c, rms): least squares on q^2; rms is the root-mean-square of q_model - q over points
    where the ellipse is defined, relative to max q."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    if len(p) < 2:
        raise ValueError("the Cam-Clay fit needs at least two points")
    A = np.column_stack([-p * p, p])
    (a, b), *_ = np.linalg.lstsq(A, q * q, rcond=None)
    if a <= 0:
        raise ValueError("the points do not lie on a closed ellipse (M^2 <= 0)")
    M, pc = math.sqrt(a), b / a
    qm = np.sqrt(np.maximum(a * p * (pc - p), 0.0))
    rms = float(np.sqrt(np.mean((qm - q) ** 2)) / max(np.max(np.abs(q)), 1e-300))
    return M, pc, rms


def cap_residual(params, p, q):
    """F of the Drucker-Prager cap at each point (MPa; 0 on the surface)."""
    d, beta, R, pa = params
    tb = math.tan(beta)
    shear = q - p * tb - d
    cap = np.sqrt((p - pa) ** 2 + (R * q) ** 2) - R * (d + pa * tb)
    return np.where(p <= pa, shear, cap)


def fit_drucker_prager_cap(p, q, start=None, iterations=200):
    """(d, beta [rad], R, p_a, rms, condition): Levenberg-Marquardt on cap_residual; rms relative to
    max q; condition: of the final Jacobian (large: parameters not determined by the points)."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    if len(p) < 4:
        raise ValueError("the Drucker-Prager cap fit needs at least four points")
    if start is None:
        # A cap through the most hydrostatic point and a shear line through the origin region.
        pb = float(np.max(p))
        start = (0.1 * np.max(q), math.radians(45.0), 0.5, 0.5 * pb)
    x = np.array(start, float)
    scale = np.array([max(np.max(q), 1.0), 1.0, 1.0, max(np.max(p), 1.0)])
    lam = 1e-3

    def res(v):
        return cap_residual(v, p, q)

    r = res(x)
    for _ in range(iterations):
        J = np.empty((len(p), 4))
        for k in range(4):
            h = 1e-7 * scale[k]
            xp = x.copy()
            xp[k] += h
            J[:, k] = (res(xp) - r) / h
        g = J.T @ r
        H = J.T @ J
        improved = False
        for _ in range(30):
            step = np.linalg.solve(H + lam * np.diag(np.diag(H) + 1e-30), -g)
            xn = x + step
            xn[1] = min(max(xn[1], 1e-6), math.pi / 2 - 1e-6)
            xn[2] = max(xn[2], 1e-6)
            rn = res(xn)
            if rn @ rn < r @ r:
                x, r, lam, improved = xn, rn, max(lam / 3, 1e-12), True
                break
            lam *= 4
        if not improved or np.linalg.norm(step / scale) < 1e-12:
            break
    rms = float(np.sqrt(np.mean(r * r)) / max(np.max(np.abs(q)), 1e-300))
    Js = J * scale
    cond = float(np.linalg.cond(Js)) if np.all(np.isfinite(Js)) else float("inf")
    return float(x[0]), float(x[1]), float(x[2]), float(x[3]), rms, cond


def cap_points(d, beta, R, pa, n_shear, n_cap):
    """Points on a Drucker-Prager cap (for tests): n_shear on the shear line for 0 < p < p_a, n_cap
    on the cap from p_a to p_b."""
    tb = math.tan(beta)
    ps = np.linspace(0.1 * pa, 0.95 * pa, n_shear)
    qs = d + ps * tb
    rad = R * (d + pa * tb)
    th = np.linspace(0.05, 0.5 * math.pi, n_cap)  # angle from the q axis to the p axis
    pc = pa + rad * np.sin(th)
    qc = rad * np.cos(th) / R
    return np.concatenate([ps, pc]), np.concatenate([qs, qc])
