"""Factorizations (issue 28, item 3): requirement "the direct solver keeps its symbolic analysis while
the tangent's sparsity pattern is unchanged: one symbolic factorization per pattern, one numeric
factorization per Newton iteration". Counted from PETSc's -log_view events.

- A single particle between rigid platens (inputs/verification/hertz_disc.yaml, coarse): rigid
  contact adds only diagonal blocks, so the pattern never changes and one symbolic Cholesky serves
  the whole run.
- Sixteen discs in a die (inputs/case2_soft.yaml, implicit, the first 15% of the load): the pattern
  grows when a new pair of particle faces comes within the contact search margin; the candidate
  pairs are taken with slack (Sparsity::updateContactPattern), so it changes a few times, not at
  every step (measured: 5 symbolic LU factorizations for 202 numeric ones in 63 steps). The bound,
  at most one symbolic factorization per five steps, is what a matrix made afresh at every step
  (63) or at every Newton iteration (202) fails by far.

Checked that both tests can fail: -checkpoint_every 1 makes a fresh matrix at every step
(QuasiStaticSolver::rebuildMatrix), and gives 15 symbolic Cholesky factorizations on the Hertz disc
and 62 symbolic LU factorizations on the die.
"""
import re

import compax_run


def factorizations(stdout, kind):
    """(symbolic, numeric) event counts of -log_view for Cholesky ("Chol") or LU ("LU")."""
    names = {"Chol": ("MatCholFctrSym", "MatCholFctrNum"), "LU": ("MatLUFactorSym", "MatLUFactorNum")}[kind]
    counts = []
    for name in names:
        m = re.search(rf"^{name}\s+(\d+)\s", stdout, re.M)
        counts.append(int(m.group(1)) if m else 0)
    return tuple(counts)


def test_one_symbolic_factorization_for_a_fixed_pattern(tmp_path):
    proc = compax_run.run(compax_run.scene("verification/hertz_disc.yaml"), tmp_path, "-mesh_h_surface", "0.02",
                          "-log_view")
    s = compax_run.summary(tmp_path)
    symbolic, numeric = factorizations(proc.stdout, "Chol")
    assert s["status"] == "completed" and s["newton_iterations"] >= 20
    assert symbolic == 1
    assert numeric == s["newton_iterations"]


def test_symbolic_factorizations_only_when_contact_pairs_appear(tmp_path):
    proc = compax_run.run(compax_run.scene("case2_soft.yaml"), tmp_path, "-solver_mode", "implicit",
                          "-load_t_end", "0.15", "-output_fields_every", "100000", "-log_view")
    s = compax_run.summary(tmp_path)
    symbolic, numeric = factorizations(proc.stdout, "LU")
    print(f"{symbolic} symbolic, {numeric} numeric LU factorizations in {s['steps']} steps")
    assert s["status"] == "completed" and s["steps"] >= 30
    assert 2 <= symbolic <= s["steps"] / 5
    assert numeric == s["newton_iterations"]
