"""Closed-form references for an elastic cylinder (disc, plane strain) between rigid flat platens.

Johnson, *Contact Mechanics* (1985): line contact against a rigid flat, per unit thickness,
  half-width a = sqrt(4 P R / (pi E*)), E* = E / (1 - nu^2)            (section 4.2)
  peak pressure p0 = 2 P / (pi a)
  diametral compression delta = (2 P (1 - nu^2) / (pi E)) (2 ln(4 R / a) - 1)   (section 5.6)
The last is implicit in P and is inverted numerically (bisection on a monotone function).
"""
import math


def half_width(P, R, E, nu):
    return math.sqrt(4.0 * P * R * (1.0 - nu * nu) / (math.pi * E))


def peak_pressure(P, R, E, nu):
    return 2.0 * P / (math.pi * half_width(P, R, E, nu))


def compression(P, R, E, nu):
    if P <= 0.0:
        return 0.0
    a = half_width(P, R, E, nu)
    return 2.0 * P * (1.0 - nu * nu) / (math.pi * E) * (2.0 * math.log(4.0 * R / a) - 1.0)


def force(delta, R, E, nu):
    """P such that compression(P) = delta (bisection; compression is increasing in P)."""
    if delta <= 0.0:
        return 0.0
    lo, hi = 0.0, 1.0
    while compression(hi, R, E, nu) < delta:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if compression(mid, R, E, nu) < delta:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
