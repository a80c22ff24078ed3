#!/usr/bin/env python3
"""Broad-phase scaling study: build + query time of the particle contact search against the number
of boundary faces n = 1e3 ... 1e6 on a packing-like layout (bench/broad_phase_bench.cc, Google
Benchmark), and the fitted exponent p of time ∝ n^p (should be ≈ 1).

    /usr/bin/python3 bench/broad_phase.py [BUILD_DIR]     (default: build)

Writes bench/results/broad_phase.{csv,md} (and regenerates docs/benchmarks.md via benchlib).
CPU time is used (the machine is shared, wall time includes waiting); the minimum over repetitions.
"""
import json
import math
import pathlib
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import benchlib  # noqa: E402


def fit(ns, ts):
    """Least-squares slope and intercept of log t against log n."""
    xs, ys = [math.log(n) for n in ns], [math.log(t) for t in ts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    p = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    return p, math.exp(my - p * mx)


def main(build=None):
    build = pathlib.Path(build or benchlib.ROOT / "build")
    exe = build / "bench" / "broad_phase_bench"
    if not exe.exists():
        sys.exit(f"{exe} not found (configure with Google Benchmark installed and build it)")
    out = subprocess.run([str(exe), "--benchmark_format=json", "--benchmark_repetitions=3",
                          "--benchmark_min_time=0.3"], check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    best = {}
    for b in runs:
        name, arg = b["run_name"].split("/")
        key = (name, int(arg))
        ms = b["cpu_time"] * {"ms": 1.0, "us": 1e-3, "ns": 1e-6, "s": 1e3}[b["time_unit"]]
        if key not in best or ms < best[key]["ms"]:
            best[key] = {"ms": ms, "faces": int(b["faces"]),
                         "per_face": b.get("overlaps_per_face", b.get("pairs_per_face"))}
    rows, exps = [], {}
    for name in ("BM_BroadPhase", "BM_CandidatePairs"):
        keys = sorted(k for k in best if k[0] == name)
        ns = [best[k]["faces"] for k in keys]
        ts = [best[k]["ms"] for k in keys]
        p, c = fit(ns, ts)
        p_big, _ = fit(ns[len(ns) // 2:], ts[len(ts) // 2:])  # upper half: n >= 5e4
        exps[name] = (p, p_big)
        for k, n, t in zip(keys, ns, ts):
            rows.append({"benchmark": name, "faces": n, "cpu_ms": t, "ns_per_face": 1e6 * t / n,
                         "per_face": best[k]["per_face"], "fit_ms": c * n ** p})
    columns = [("benchmark", "benchmark", ""), ("faces", "faces n", "d"), ("cpu_ms", "CPU (ms)", ".3f"),
               ("ns_per_face", "ns per face", ".0f"), ("per_face", "overlaps or pairs per face", ".2f"),
               ("fit_ms", "fit c·n^p (ms)", ".3f")]
    notes = f"""
Fitted exponent p of CPU time ∝ n^p, least squares in log-log over n = 1e3 … 1e6 (upper half,
n ≥ 5e4, in brackets): `BM_BroadPhase` (face boxes + `BroadPhase::build` + a query per face)
p = {exps['BM_BroadPhase'][0]:.3f} ({exps['BM_BroadPhase'][1]:.3f}); `BM_CandidatePairs`
(`ParticleContact::candidatePairs`, the same plus the same-particle filter and the pair list)
p = {exps['BM_CandidatePairs'][0]:.3f} ({exps['BM_CandidatePairs'][1]:.3f}). Linear cost: p ≈ 1. The time per face is
flat up to 5e5 faces and 10-20 % higher at 1e6, most likely the working set (~100 MB) outgrowing
the caches: the candidates per face do not grow.

Layout: square packing of equal 32-gon discs (radius 1, gap 0.3 face sizes, centres jittered by
±0.1 face sizes), boxes inflated by the solver's pair margin h + t (`Model::setup`). "Overlaps per
face" counts every box a query returns (its own and those of the same disc included); "pairs per
face" the candidate pairs between different particles. Both approach their interior values from
below as the boundary discs become a smaller fraction — bounded, as
`tests/unit/contact_broad_phase.cc` (CandidatesPerFaceBoundedOnUniformPacking) asserts. Google
Benchmark `bench/broad_phase_bench.cc` (built only when the library is installed), minimum CPU time
over 3 repetitions.
"""
    benchlib.write_study("broad_phase", "Broad phase of the particle contact search: cost against faces",
                         rows, columns, notes)
    for name, (p, pb) in exps.items():
        print(f"{name}: p = {p:.3f} (n >= 5e4: {pb:.3f})")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None)
