#!/usr/bin/env python3
"""Options that turn inputs/lattice_die.yaml into the other beds of the robust-paths issue (24):

  jittered N  an N x N bed of discs of radii 0.23..0.25 mm, each centre moved at random inside its
              cell of a lattice of pitch 0.54 mm (die side 0.54 N), so that no two discs touch:
              initial relative density about 0.62 (0.627 in the issue's run);
  hex N       N rows of N discs of R = 0.25 mm, rows offset by R and sqrt(3) R apart (a triangular
              packing), in the die that just holds them.

  /usr/bin/python3 python/die_beds.py jittered 5 [--seed 1]     # prints the options on one line
  build/compax -options_file_yaml inputs/lattice_die.yaml $(/usr/bin/python3 python/die_beds.py hex 4) \\
      -stop_relative_density 0.97

The punch travels 40% of the die's height over the load; the run stops at the relative density
asked for (-stop_relative_density).
"""
import argparse
import math
import random

PITCH, R_MIN, R_MAX = 0.54, 0.23, 0.25
GAP = 0.01  # smallest clearance between neighbours and to the walls (mm): a fifth of h_surface
TRAVEL = 0.4


def jittered(n, seed):
    """Centres and radii of the jittered N x N bed, and the die's width and height."""
    rng = random.Random(seed)
    centres, radii = [], []
    for j in range(n):
        for i in range(n):
            r = rng.uniform(R_MIN, R_MAX)
            # Inside its cell with GAP/2 to spare on every side: neighbours stay GAP apart.
            room = PITCH / 2 - r - GAP / 2
            centres.append(((i + 0.5) * PITCH + rng.uniform(-room, room), (j + 0.5) * PITCH + rng.uniform(-room, room)))
            radii.append(r)
    return centres, radii, n * PITCH, n * PITCH


def hexagonal(n):
    """Centres and radii of N offset rows of N discs (R = 0.25), and the die's width and height."""
    r = 0.25
    dy = math.sqrt(3.0) * r + 1e-7  # neighbours in adjacent rows just touch (never overlap by round-off)
    centres = [((2 * i + 1 + (j % 2)) * r, r + j * dy) for j in range(n) for i in range(n)]
    width = (2 * n + (1 if n > 1 else 0)) * r
    return centres, [r] * len(centres), width, 2 * r + (n - 1) * dy


def options(centres, radii, width, height):
    """The command-line options of a bed in the die [0, width] x [0, height]."""
    flat = ",".join(f"{c:.10g}" for xy in centres for c in xy)
    # The scene's lattice options (inputs/lattice_die.yaml) are cleared: the list places the bed.
    return ["-particles_layout", "list", "-particles_nx", "", "-particles_ny", "", "-particles_radius", "",
            "-particles_centers", flat,
            "-particles_radii", ",".join(f"{r:.10g}" for r in radii),
            "-rigid_left_segment", f"0,{height + 0.4:g},0,-0.2",
            "-rigid_right_segment", f"{width:g},-0.2,{width:g},{height + 0.4:g}",
            "-rigid_bottom_segment", f"-0.2,0,{width + 0.2:g},0",
            "-rigid_punch_segment", f"{width + 0.2:g},{height:g},-0.2,{height:g}",
            "-rigid_punch_uy", f"0,{-TRAVEL * height:g}"]


def bed(kind, n, seed=1):
    if n < 1:
        raise ValueError(f"bed size N = {n} must be at least 1")
    if kind == "jittered":
        return options(*jittered(n, seed))
    if kind == "hex":
        return options(*hexagonal(n))
    raise ValueError(f"unknown bed '{kind}' (jittered or hex)")


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("kind", choices=["jittered", "hex"])
    p.add_argument("n", type=int)
    p.add_argument("--seed", type=int, default=1, help="random seed of the jittered bed")
    a = p.parse_args()
    print(" ".join(bed(a.kind, a.n, a.seed)))
