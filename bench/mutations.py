#!/usr/bin/env python3
"""Mutation checks of the strengthened verification tests (issue 29, "What must be shown").

Each mutation is a deliberate error injected through the scene's options, one at a time, while the
test's reference stays unchanged: hardening modulus +5%, yield stress +3%, tensile strength +5%,
Young's modulus +5%, friction coefficient +20%. The options go into the environment variable
COMPAX_MUTATION_OPTIONS, which tests/integration/compax_run.run appends to every compax run and the
unit tests' scenes append to their options (tests/unit/solver_support.hh, MutationOptions). Each
test is first run unchanged (it must pass), then once per mutation that touches a parameter of its
scene. A mutation of a parameter the tested quantity does not depend on (the splitting load does
not depend on E) is run too and reported as passing, with the reason; one of a parameter the scene
does not have (friction of frictionless platens) is "n/a".

Writes bench/results/mutations.{csv,md} (section of docs/benchmarks.md).
  /usr/bin/python3 bench/mutations.py [--only NAME]
"""
import argparse
import os
import subprocess
import sys
import time

import benchlib

BUILD = benchlib.ROOT / "build"
PYTEST = ["/usr/bin/python3", "-m", "pytest", "-q", "-p", "no:cacheprovider"]
INTEGRATION = benchlib.ROOT / "tests" / "integration"
MUTATIONS = [("hardening", "H +5%"), ("yield", "yield stress +3%"), ("strength", "f_t +5%"), ("E", "E +5%"),
             ("friction", "friction +20%")]

# (name, the test, command, {mutation: options, or (options, why it must pass), or None: n/a})
TESTS = [
    ("plane-strain block", "unit.solver_plane_strain_block: free block and closed-die cell (J2 closed forms, 0.5%)",
     [str(BUILD / "tests" / "solver_plane_strain_block")],
     {"hardening": "-mat_work_hardening_modulus 525", "yield": "-mat_work_yield_stress 247.2",
      "strength": None, "E": "-mat_work_E 210000", "friction": None}),
    ("Brazilian peak", "test_brazilian.py::test_peak_load_is_the_splitting_load[run] (2%)",
     PYTEST + [str(INTEGRATION / "test_brazilian.py"), "-k", "test_peak_load_is_the_splitting_load and run and not fine"],
     {"hardening": None, "yield": None, "strength": "-mat_brazilian_brittle_tensile_strength 0.21",
      "E": ("-mat_brazilian_brittle_E 525000", "the splitting load pi D f_t / 2 does not depend on E"),
      "friction": None}),
    ("Hertz sphere", "test_hertz_sphere.py::test_force_against_the_richardson_reference (Richardson, 2%)",
     PYTEST + [str(INTEGRATION / "test_hertz_sphere.py"), "-k", "richardson_reference"],
     {"hardening": None, "yield": None, "strength": None, "E": "-mat_steel_elastic_E 210000", "friction": None}),
    ("friction block", "unit.solver_friction FrictionBlock (push = mu N within 1%)",
     [str(BUILD / "tests" / "solver_friction"), "--gtest_filter=FrictionBlock.*"],
     {"hardening": None, "yield": None, "strength": None,
      "E": ("-mat_block_E 210000", "the sliding force mu N does not depend on E"),
      "friction": "-rigid_bottom_friction 0.36"}),
]


def run(cmd, mutation):
    env = dict(os.environ, OMP_NUM_THREADS="1", COMPAX_EXE=str(BUILD / "compax"),
               COMPAX_SOURCE_DIR=str(benchlib.ROOT))
    if mutation:
        env["COMPAX_MUTATION_OPTIONS"] = mutation
    else:
        env.pop("COMPAX_MUTATION_OPTIONS", None)
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    return proc.returncode == 0, time.perf_counter() - t0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", help="run only the test of this name")
    a = ap.parse_args(argv or [])
    rows, ok = [], True
    for name, test, cmd, muts in TESTS:
        if a.only and name != a.only:
            continue
        passed, wall = run(cmd, None)
        row = {"test": test, "unchanged": "passes" if passed else "FAILS", "wall": wall}
        ok &= passed
        print(name, "unchanged:", row["unchanged"], f"({wall:.0f} s)", flush=True)
        for key, _ in MUTATIONS:
            m = muts.get(key)
            if m is None:
                row[key] = "n/a"
                continue
            why = None
            if isinstance(m, tuple):
                m, why = m
            mp, _ = run(cmd, m)
            if why:
                row[key] = f"passes (expected: {why})" if mp else "fails (unexpected)"
                ok &= mp
            else:
                row[key] = "**fails**" if not mp else "passes (NOT DETECTED)"
                ok &= not mp
            row[key] += f" `{m}`"
            print(" ", key, row[key], flush=True)
        rows.append(row)
    if a.only:
        return 0 if ok else 1
    cols = [("test", "test (tolerance)", ""), ("unchanged", "unchanged", "")] + \
        [(k, h, "") for k, h in MUTATIONS] + [("wall", "unchanged run (s)", ".0f")]
    notes = f"""Each mutation is injected alone through the scene options (COMPAX_MUTATION_OPTIONS; the
value given), against the test's unchanged reference, on {benchlib.machine()}. **fails**: the test
detects the error. "passes (expected: ...)": the tested quantity does not depend on that parameter.
n/a: the scene has no such parameter (frictionless platens, an elastic or brittle material).
Overall: {"every mutation behaves as expected" if ok else "SOME MUTATION IS NOT DETECTED"}. Not in the table, being
no test of a material parameter: the Newton-rate checks (test_hertz, test_plastic_disc), the yield-sweep
fragment and fit checks, the large-sliding continuity test and the hybrid-accuracy test (a solver path
against a reference of the same material)."""
    benchlib.write_study("mutations", "Mutation checks of the verification tests (issue 29)", rows, cols, notes)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
