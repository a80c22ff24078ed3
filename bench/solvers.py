#!/usr/bin/env python3
"""Direct solver choice for the quasi-static Newton: MUMPS vs CHOLMOD (Cholesky) vs UMFPACK (LU) on
the Hertz disc at two sizes, measured in one run. Justifies the default (-pc_factor_mat_solver_type)."""
import benchlib

SOLVERS = [("mumps", ["-pc_type", "cholesky", "-pc_factor_mat_solver_type", "mumps"]),
           ("cholmod", ["-pc_type", "cholesky", "-pc_factor_mat_solver_type", "cholmod"]),
           ("umfpack", ["-pc_type", "lu", "-pc_factor_mat_solver_type", "umfpack"])]


def main():
    rows = []
    for h in (0.0023, 0.0011):
        for name, opts in SOLVERS:
            m = benchlib.measure("verification/hertz_disc.yaml", ["-mesh_h_surface", h] + opts)
            s = m["summary"]
            rows.append({"h_surface": h, "dofs": s["dofs"], "solver": name, "newton": s["newton_iterations"],
                         "solve": s["time_split"]["linear_solve"], "wall": m["wall"],
                         "per_solve": s["time_split"]["linear_solve"] / s["newton_iterations"]})
            print(rows[-1])
    for r in rows:
        ref = next(x for x in rows if x["h_surface"] == r["h_surface"] and x["solver"] == "mumps")
        r["ratio"] = r["solve"] / ref["solve"]
    cols = [("h_surface", "h_surface (mm)", ""), ("dofs", "dofs", ""), ("solver", "solver", ""),
            ("newton", "Newton its", ""), ("solve", "linear solve (s)", ".2f"),
            ("per_solve", "per factor+solve (s)", ".3f"), ("ratio", "vs MUMPS", ".2f"), ("wall", "wall (s)", ".2f")]
    notes = """Same Newton iterations for all (identical tangents); the linear-solve time includes the
numeric factorization (symbolic factorization is reused across iterations: the sparsity pattern does
not change). MUMPS is the default for both Cholesky (symmetric tangents) and LU (friction)."""
    benchlib.write_study("solvers", "Direct solvers for the Newton tangent", rows, cols, notes)


if __name__ == "__main__":
    main()
