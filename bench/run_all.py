#!/usr/bin/env python3
"""Regenerate every benchmark study and docs/benchmarks.md (one command)."""
import importlib
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
STUDIES = ["hertz", "hertz_sphere", "hertz_sphere_richardson", "case4_spheres", "work_precision", "work_precision_plastic", "work_precision_case1", "work_precision_brazilian", "waste", "solvers", "plastic_disc", "vs_calculix", "case1", "hybrid", "yield_sweep", "fracture", "hybrid_reference", "mutations", "scaling", "symmetry"]

if __name__ == "__main__":
    for name in sys.argv[1:] or STUDIES:
        print(f"== bench/{name}.py")
        importlib.import_module(name).main()
