"""Force-displacement curves of the rigid bodies of a compax run, from OUTDIR/history.csv.

The left panel shows every rigid body's force components (f_x, f_y[, f_z]; a fixed die wall's
lateral load too) against the travel |u| of the body that moves most. Die runs (history.csv has
relative_density) get a right panel: the die's stresses sigma_x, sigma_y, sigma_z (compression
positive) and the relative density against the same travel.

curves() keeps the former single-number view: each body's force along the direction d of its
final displacement, |f . d|, a fixed body's along the mover's direction (its reaction).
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


def components(history):
    """(travel of the body that moves most, {body: {axis: force component}}) for every body."""
    bodies = compax_io.rigid_bodies(list(history))
    if not bodies:
        raise compax_io.OutputError("history.csv has no rigid body columns (<name>_ux, <name>_fx)")
    axes = [a for a in "xyz" if bodies[0] + "_u" + a in history]
    u = {b: np.column_stack([history[b + "_u" + a] for a in axes]) for b in bodies}
    mover = max(bodies, key=lambda b: np.linalg.norm(u[b][-1]) if len(u[b]) else 0.0)
    travel = np.linalg.norm(u[mover], axis=1)
    return mover, travel, {b: {a: np.asarray(history[b + "_f" + a]) for a in axes} for b in bodies}


def draw(history, out):
    """The figure described in the module docstring, written to out (history checked by curves())."""
    mover, travel, forces = components(history)
    die = "relative_density" in history
    fig, axs = plt.subplots(1, 2 if die else 1, figsize=(12.8 if die else 6.4, 4.8), squeeze=False)
    ax = axs[0][0]
    styles = {"x": "-", "y": "--", "z": ":"}
    for k, (body, comps) in enumerate(forces.items()):
        for a, f in comps.items():
            ax.plot(travel, f, styles[a], color=f"C{k % 10}", marker=".", markersize=2, label=f"{body} f_{a}")
    ax.set_xlabel(f"travel of {mover} |u| [mm]")
    ax.set_ylabel("force on the particles [N/mm; N in 3D]")
    ax.set_title("Rigid-body forces")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    if die:
        ax = axs[0][1]
        for a in "xyz":
            if "sigma_" + a in history:
                ax.plot(travel, -np.asarray(history["sigma_" + a]), label=f"-sigma_{a}")
        ax.set_xlabel(f"travel of {mover} |u| [mm]")
        ax.set_ylabel("die stress, compression positive [MPa]")
        ax.set_title("Die")
        ax.grid(True, alpha=0.3)
        twin = ax.twinx()
        twin.plot(travel, history["relative_density"], "k-.", label="relative density")
        twin.set_ylabel("relative density")
        lines = ax.get_legend_handles_labels()
        more = twin.get_legend_handles_labels()
        ax.legend(lines[0] + more[0], lines[1] + more[1], fontsize=8)
    fig.savefig(out, dpi=150, bbox_inches="tight")
    return fig


def main(argv=None):
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.splitlines()[0])
    parser.add_argument("outdir", type=pathlib.Path, help="compax output directory")
    parser.add_argument("--out", type=pathlib.Path,
                        help="PNG to write (default OUTDIR/force_displacement.png)")
    args = parser.parse_args(argv)
    try:
        if not args.outdir.is_dir():
            raise compax_io.OutputError(f"output directory '{args.outdir}' does not exist")
        history = compax_io.read_history(args.outdir / "history.csv")
        curves(history)
    except (compax_io.OutputError, OSError) as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    out = args.out or args.outdir / "force_displacement.png"
    try:
        draw(history, out)
    except OSError as e:
        print(f"{PROG}: error: cannot write '{out}': {e.strerror or e}", file=sys.stderr)
        return 2
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
