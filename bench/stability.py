#!/usr/bin/env python3
"""Runs every stability stress case (tests/stress/stability_cases.py) and writes docs/stability.md:
what each stresses, its expected and actual outcome, its run time and the checks that failed.
Exit status 1 if any case did not behave as expected (the table is written anyway)."""
import os
import pathlib
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "stress"))
import stability_cases as sc  # noqa: E402
import benchlib  # noqa: E402


def main():
    rows, bad = [], 0
    for case in sc.CASES:
        with tempfile.TemporaryDirectory(prefix="compax-stress-") as d:
            outcome, wall, problems = sc.run_case(case, d)
        ok = sc.matches(outcome, case[4]) and not problems
        bad += not ok
        print(f"{case[0]:>18}: {outcome[:90]} ({wall:.1f} s){'' if ok else '  UNEXPECTED'}", flush=True)
        rows.append((case, outcome, wall, problems, ok))
    lines = ["# Numerical stability: stress cases", "",
             f"Measured {time.strftime('%Y-%m-%d')} on {benchlib.machine()} with "
             "`/usr/bin/python3 bench/stability.py` (cases: `tests/stress/stability_cases.py`; asserted by "
             "`tests/stress/test_stability.py`, ctest label `stress`, and a quick subset in the default suite).",
             "", "Each run must complete or stop with one diagnosis line (`compax: error: ...`, non-zero exit); "
             "no history or summary value may be non-finite; no run may hang or crash.", "",
             "| case | stresses | scene | expected | outcome | wall (s) | as expected |", "|---|---|---|---|---|---|---|"]
    for (name, what, scene, _, expected), outcome, wall, problems, ok in rows:
        out = outcome.replace("|", "\\|")
        lines.append(f"| {name} | {what} | `{scene}` | {expected} | {out} | {wall:.1f} | "
                     f"{'yes' if ok else 'NO: ' + '; '.join(problems)} |")
    lines += ["", "The brittle/ductile contrast at Table 1's tensile strength (contrast_0.2) is a known gap: the "
              "brittle links soften from the first contact, the static path is lost and the hybrid's explicit "
              "stage advances at increments of about 4e-7 s (measured: t = 0.068 of the scene's 1 s after 120 s, "
              "about 45 minutes for the whole load at that pace). The wall-time limit ends it cleanly; "
              "docs/fracture.md gives the strength studies' reasons for 200 MPa.", ""]
    (ROOT / "docs" / "stability.md").write_text("\n".join(lines))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
