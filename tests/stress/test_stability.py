"""Stability stress tests (issue "Run time against error", item 3): requirement "every stress case
either completes or stops with one clear diagnosis line, as tabulated in docs/stability.md; no
run writes a non-finite number, hangs or crashes". COMPAX_STRESS=quick runs the default suite's
subset (stability_cases.QUICK: every case but the two long ones), anything else all cases (ctest
label `stress`).
"""
import os
import pathlib
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import stability_cases as sc  # noqa: E402

SELECTED = [c for c in sc.CASES if os.environ.get("COMPAX_STRESS") != "quick" or c[0] in sc.QUICK]


@pytest.mark.parametrize("case", SELECTED, ids=[c[0] for c in SELECTED])
def test_case(case, tmp_path):
    outcome, wall, problems = sc.run_case(case, tmp_path)
    print(f"{case[0]}: {outcome} ({wall:.1f} s)")
    assert not problems, problems
    assert sc.matches(outcome, case[4]), f"expected {case[4]!r}, got {outcome!r}"
