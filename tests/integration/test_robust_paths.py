"""Scenes of the robust-paths issue (24) that are cheap enough for the default suite: each is
carried through its instabilities to the end of its load, and in every row marked quasi-static
the rigid bodies' forces balance (Newton's third law on the particles: the only external forces on
them are the rigid bodies', so their sum is zero in any static state, whatever the solver did).
"""
import numpy as np

import compax_run


def imbalance(h, bodies):
    """|Σ F| / max |F| per row, from the rigid bodies' force columns (0 without forces)."""
    F = np.array([[h[f"{b}_fx"], h[f"{b}_fy"]] for b in bodies])  # body, axis, row
    largest = np.linalg.norm(F, axis=1).max(axis=0)
    total = np.linalg.norm(F.sum(axis=0), axis=0)
    return np.divide(total, largest, out=np.zeros_like(total), where=largest > 0)


def test_two_disc_stack_reaches_30_percent_in_balance(tmp_path):
    """Requirement: a hard disc stacked on a soft one between platens with friction 0.1 (and 0.1
    between the discs) is compressed to 30% of the stack height, and in every quasi-static row the
    platens' forces balance within 1% of the larger one (the issue's bound), recomputed here from
    the force columns and equal to the force_imbalance column.

    Measured: completed in 8.3 s, 454 rows, 378 quasi-static (83%), the largest imbalance among
    them 1.4e-3 (a stabilized row; implicit rows 1e-7), the punch force 164 N/mm at 30%; 14 stage
    switches (stabilized and explicit stages where the soft disc's flattening loses the path).
    The issue measured that without friction no variant reached 18% (the hard disc slides off the
    soft one: a mechanism)."""
    compax_run.run(compax_run.scene("verification/two_disc_stack.yaml"), tmp_path)
    h, s = compax_run.history(tmp_path), compax_run.summary(tmp_path)
    assert s["status"] == "completed"
    # Travel 0.3 mm of the stack's 1 mm: the top platen's displacement at the last row.
    assert h["top_uy"][-1] <= -0.3 * (1 - 1e-9)
    imb = imbalance(h, ("top", "bottom"))
    # The column is the same quotient: history.csv prints 10 significant digits, so the sum of two
    # nearly opposite forces F is known here to about 1e-10 F, and the quotient to about 1e-9.
    assert np.allclose(imb, h["force_imbalance"], rtol=1e-6, atol=1e-9)
    qs = np.asarray(h["quasi_static"]) == 1
    print(f"{s['steps']} steps, {s['wall_time']:.1f} s; {qs.sum()} of {len(qs)} rows quasi-static "
          f"({qs.mean():.0%}), largest imbalance among them {imb[qs].max():.2e}; stage changes {s['stage_changes']}")
    assert s["quasi_static_rows"] == qs.sum() and s["rows"] == len(qs)
    assert imb[qs].max() < 0.01
    # The stack still bears the load at the end: a stack that slid apart would leave the forces
    # near zero. Compressed by 30%, the soft disc yields across its whole middle section, at least
    # 2R wide, so it carries at least σ_y·2R = 25 N/mm (Table 1: σ_y = 50 MPa); measured 164.
    assert abs(h["top_fy"][-1]) > 50.0 * 2 * 0.25


def test_auto_lost_path_takes_the_stabilized_stage_without_cracks(tmp_path):
    """Requirement: with -hybrid_lost_path auto, a lost path where no cohesive link softens (the
    two-disc stack, ductile) goes to the stabilized stage, as the default does: the history is the
    default's, row for row (every column but the wall time), and the log names no dynamic stage."""
    scene = compax_run.scene("verification/two_disc_stack.yaml")
    auto, default = tmp_path / "auto", tmp_path / "default"
    proc = compax_run.run(scene, auto, "-hybrid_lost_path", "auto")
    compax_run.run(scene, default)
    a, d = compax_run.history(auto), compax_run.history(default)
    assert "switching to the stabilized stage" in proc.stdout
    assert "dynamic stage" not in proc.stdout
    assert a.keys() == d.keys()
    for column in a:
        if column != "wall_time":
            assert a[column] == d[column], column


def die_bed(kind, n):
    """The options of python/die_beds.py's bed `kind` of size n."""
    import sys
    sys.path.insert(0, str(compax_run.SOURCE_DIR / "python"))
    import die_beds
    return die_beds.bed(kind, n)


DIE = ("left", "right", "bottom", "punch")


def test_hexagonal_bed_reaches_097_in_balance(tmp_path):
    """Requirement: the 4 x 4 hexagonal bed of soft ductile discs (python/die_beds.py hex 4, in
    inputs/lattice_die.yaml's die) is pressed from relative density 0.776 to 0.97, and in every
    quasi-static row the die's forces balance within 1% of the largest (recomputed from the force
    columns).

    Measured: 45 s, 352 rows, 268 quasi-static (76%), the largest imbalance among them 4.5e-7; two
    stabilized stages (t = 0.0015..0.018, while the bed first settles into its die), no explicit
    step. The issue measured 123 s and 27 stage switches before the round-off floor."""
    compax_run.run(compax_run.scene("lattice_die.yaml"), tmp_path, *die_bed("hex", 4),
                   "-stop_relative_density", "0.97")
    h, s = compax_run.history(tmp_path), compax_run.summary(tmp_path)
    assert s["status"] == "completed" and "relative density" in s["stop_reason"], s["stop_reason"]
    assert h["relative_density"][-1] >= 0.97
    imb = imbalance(h, DIE)
    assert np.allclose(imb, h["force_imbalance"], rtol=1e-6, atol=1e-9)  # as in the stack test
    qs = np.asarray(h["quasi_static"]) == 1
    print(f"{s['steps']} steps, {s['wall_time']:.1f} s; {qs.sum()} of {len(qs)} rows quasi-static "
          f"({qs.mean():.0%}), largest imbalance among them {imb[qs].max():.2e}; stage changes {s['stage_changes']}")
    assert imb[qs].max() < 0.01
