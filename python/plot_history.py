"""Force-displacement curves of the rigid bodies of a compax run, from OUTDIR/history.csv.

Each body's travel is |u| and its force the component of f along the direction d of its final
displacement, |f . d|. A body that does not move (a fixed die or punch) is plotted against the
travel of the body that moves most, with the force taken along that body's direction: its reaction.
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import compax_io  # noqa: E402

PROG = "plot_history.py"


def curves(history):
    """{body: (travel, force)} as described in the module docstring."""
    bodies = compax_io.rigid_bodies(list(history))
    if not bodies:
        raise compax_io.OutputError("history.csv has no rigid body columns (<name>_ux, <name>_fx)")
    if len(history[bodies[0] + "_ux"]) == 0:
        raise compax_io.OutputError("history.csv has no data rows")
    u = {b: np.column_stack([history[b + "_ux"], history[b + "_uy"]]) for b in bodies}
    f = {b: np.column_stack([history[b + "_fx"], history[b + "_fy"]]) for b in bodies}
    final = {b: np.linalg.norm(u[b][-1]) if len(u[b]) else 0.0 for b in bodies}
    mover = max(bodies, key=lambda b: final[b])
    if not final[mover] > 0.0:
        raise compax_io.OutputError("no rigid body moves in history.csv: no travel to plot against")
    # Round-off motion of a nominally fixed body must not define a direction of its own.
    tol = 1e-9 * final[mover]
    result = {}
    for b in bodies:
        ref = b if final[b] > tol else mover
        d = u[ref][-1] / final[ref]
        result[b] = (np.linalg.norm(u[ref], axis=1), np.abs(f[b] @ d))
    return result


def main(argv=None):
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.splitlines()[0])
    parser.add_argument("outdir", type=pathlib.Path, help="compax output directory")
    parser.add_argument("--out", type=pathlib.Path,
                        help="PNG to write (default OUTDIR/force_displacement.png)")
    args = parser.parse_args(argv)
    try:
        if not args.outdir.is_dir():
            raise compax_io.OutputError(f"output directory '{args.outdir}' does not exist")
        data = curves(compax_io.read_history(args.outdir / "history.csv"))
    except (compax_io.OutputError, OSError) as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for body, (travel, force) in data.items():
        ax.plot(travel, force, marker=".", markersize=3, label=body)
    ax.set_xlabel("travel |u| [mm]")
    ax.set_ylabel("force along travel |f·d| [N/mm]")
    ax.set_title("Force-displacement")
    ax.grid(True, alpha=0.3)
    ax.legend()
    out = args.out or args.outdir / "force_displacement.png"
    try:
        fig.savefig(out, dpi=150, bbox_inches="tight")
    except OSError as e:
        print(f"{PROG}: error: cannot write '{out}': {e.strerror or e}", file=sys.stderr)
        return 2
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
