"""Shared parts of the work-precision studies (bench/work_precision*.py): the fastest run within each
error tolerance, its Markdown lines, and the log-log plot of error against wall time.

A row is a dict with at least "family" (what the run varies), "case", "wall" (s) and "error".
"""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TOLERANCES = (0.01, 0.05)


def record(family, label, m):
    """The row fields every work-precision study records of a run measured by benchlib.measure (a
    study's columns pick those it shows): what varied, size, steps, iterations, wall and CPU time
    and peak memory."""
    s = m["summary"]
    return {"family": family, "case": label, "dofs": s["dofs"], "steps": s["steps"], "explicit": s["explicit_steps"],
            "switches": s["stage_switches"], "newton": s["newton_iterations"], "linear": s["linear_iterations"],
            "cutbacks": s["cutbacks"], "wall": m["wall"], "cpu": m["cpu"], "rss": m["max_rss_mb"]}


def fastest(rows, tolerances=TOLERANCES):
    """{tolerance: the row with the least wall time among those with error <= tolerance, or None}."""
    best = {}
    for tol in tolerances:
        ok = [r for r in rows if r["error"] <= tol]
        best[tol] = min(ok, key=lambda r: r["wall"]) if ok else None
    return best


def recommendations(best, wall_format=".2f"):
    """Markdown bullet lines naming the fastest setting per tolerance."""
    return [f"- {tol:.0%} error: " + (f"`{r['case']}` ({r['wall']:{wall_format}} s, error {r['error']:.2%})" if r
                                      else "no setting of the sweep reaches it") for tol, r in best.items()]


def plot(rows, path, title, ylabel, tolerances=TOLERANCES):
    """Error against wall time, log-log, one series per family (mesh grids as lines), the
    tolerances as dotted lines; written under a temporary name and renamed."""
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for fam in dict.fromkeys(r["family"] for r in rows):
        rr = [r for r in rows if r["family"] == fam]
        ax.loglog([r["wall"] for r in rr], [r["error"] for r in rr], "o-" if "h_surface" in fam else "s",
                  label=fam)
    for tol in tolerances:
        ax.axhline(tol, color="grey", lw=0.6, ls=":")
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=120)
    plt.close(fig)
    tmp.replace(path)
