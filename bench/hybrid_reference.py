#!/usr/bin/env python3
"""The explicit reference of the rearrangement scene as test data (issue 29, item 6): the punch
force's means over travel windows (tests/integration/hybrid_curves.py) of the always-explicit run
at the stable increment, without mass scaling or damping (the reference of tests/study/test_hybrid.py,
about 5 minutes), for the default suite's short hybrid-accuracy test
(tests/integration/test_hybrid_accuracy.py).

Writes bench/results/rearrangement_explicit_reference.json.
  /usr/bin/python3 bench/hybrid_reference.py
"""
import json

import benchlib
import hybrid_curves

SCENE = "verification/rearrangement.yaml"
OPTIONS = ["-solver_mode", "explicit", "-explicit_output_every", "20", "-output_fields_every", "100000"]


def main():
    m = benchlib.measure(SCENE, OPTIONS)
    mr = hybrid_curves.means(hybrid_curves.curve(m["history"]))
    ref = {"scene": SCENE, "options": OPTIONS, "window": hybrid_curves.WINDOW, "travel": hybrid_curves.TRAVEL,
           "window_means": [float(x) for x in mr], "steps": m["summary"]["steps"], "wall": m["wall"],
           "command": "/usr/bin/python3 bench/hybrid_reference.py"}
    (benchlib.RESULTS / "rearrangement_explicit_reference.json").write_text(json.dumps(ref, indent=2) + "\n")
    print(ref)


if __name__ == "__main__":
    main()
