"""The closed uniform Catmull-Rom spline of a contour file, written independently of compax
(meshing/ClosedSpline.cc) from the textbook form: tests use it to place contour particles and to
check compax's centring and scaling.

Also writes the V-notched block of inputs/verification/v_notch_block.csv when run as a script."""
import csv
import math

import numpy as np


def read(path):
    pts = []
    with open(path) as f:
        for line in f:
            line = line.split("#")[0].replace(",", " ").split()
            if len(line) == 2:
                try:
                    pts.append((float(line[0]), float(line[1])))
                except ValueError:
                    pass  # header
    return np.array(pts)


def sample(p, per_span):
    """Points of the closed spline through p, per_span per span."""
    n = len(p)
    t = np.arange(per_span) / per_span
    out = []
    for i in range(n):
        p0, p1, p2, p3 = p[(i - 1) % n], p[i], p[(i + 1) % n], p[(i + 2) % n]
        c = [2 * p1, p2 - p0, 2 * p0 - 5 * p1 + 4 * p2 - p3, 3 * p1 - p0 - 3 * p2 + p3]
        out.append(0.5 * (c[0] + np.outer(t, c[1]) + np.outer(t * t, c[2]) + np.outer(t ** 3, c[3])))
    return np.vstack(out)


def area_centroid(p, per_span=2000):
    """Shoelace area and centroid of the densely sampled spline (error O(1/per_span^2))."""
    s = sample(p, per_span)
    q = np.roll(s, -1, axis=0)
    cross = s[:, 0] * q[:, 1] - q[:, 0] * s[:, 1]
    a = 0.5 * cross.sum()
    return a, np.array([((s[:, 0] + q[:, 0]) * cross).sum(), ((s[:, 1] + q[:, 1]) * cross).sum()]) / (6 * a)


def circumradius(p, centre, per_span=2000):
    s = sample(p, per_span)
    return np.hypot(s[:, 0] - centre[0], s[:, 1] - centre[1]).max()


def edge(a, b, spacing):
    """Points from a (included) towards b (excluded) at equal spacing near the given one."""
    n = max(1, round(math.dist(a, b) / spacing))
    return [(a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n) for k in range(n)]


def v_notch_block(spacing=0.02):
    """A 1 x 0.5 mm block with a 90-degree V notch in its top, vertex at (0, 0.3), counter-clockwise."""
    corners = [(-0.5, 0.0), (0.5, 0.0), (0.5, 0.5), (0.2, 0.5), (0.0, 0.3), (-0.2, 0.5), (-0.5, 0.5)]
    pts = []
    for i, a in enumerate(corners):
        pts += edge(a, corners[(i + 1) % len(corners)], spacing)
    return np.array(pts)


if __name__ == "__main__":
    import sys
    pts = v_notch_block()
    with open(sys.argv[1], "w", newline="") as f:
        f.write("# V-notched block for inputs/verification/v_notch_contact.yaml "
                "(written by tests/integration/catmull_rom.py)\nx,y\n")
        csv.writer(f).writerows([(f"{x:.17g}", f"{y:.17g}") for x, y in pts])
    a, c = area_centroid(pts)
    print(f"points {len(pts)} area {a:.17g} centroid {c[0]:.17g} {c[1]:.17g} circumradius {circumradius(pts, c):.17g}")
