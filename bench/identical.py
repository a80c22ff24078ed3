"""Behaviour unchanged, shown bitwise: run the same scenes with a reference executable and a
candidate one and compare their outputs byte for byte.

    /usr/bin/python3 bench/identical.py --reference /path/to/old/compax [--exe build/compax]
    /usr/bin/python3 bench/identical.py --reference-dir /tmp/ref   # reuse the reference outputs

Compared, per scene:
  - history.csv: every column but `wall_time` (the header and every cell, as text);
  - fields.h5: the same dataset names, and every dataset's dtype, shape and bytes.
A reference run's outputs are kept in --reference-dir (default: a directory per reference
executable under /tmp) and reused when present, so a series of refactoring steps pays for the
reference runs once. Exit status 1 when any scene differs or fails.
"""
import argparse
import csv
import hashlib
import io
import os
import pathlib
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]

# (name, scene file under inputs/, extra options). The list: the implicit disc, the plastic
# disc, the hybrid case-1 mesh with explicit stages, the rearrangement (stabilized stages), the
# Brazilian disc (fracture), case 2 (explicit stages), the triaxial cell and 20 steps of 3D.
SCENES = [
    ("hertz_disc", "verification/hertz_disc.yaml", []),
    ("plastic_disc_soft", "verification/plastic_disc_soft.yaml", []),
    ("case1_mesh_very_coarse", "case1_mesh_very_coarse.yaml", []),
    ("rearrangement", "verification/rearrangement.yaml", []),
    ("brazilian_disc", "verification/brazilian_disc.yaml", []),
    ("case2_soft", "case2_soft.yaml", []),
    ("case5_triaxial", "case5_triaxial.yaml", []),
    ("case4_spheres_3d", "case4_spheres_3d.yaml", ["-load_max_steps", "20"]),
]


def run(exe, scene, options, outdir):
    """Runs one scene into outdir; returns (wall seconds, exit code). The exit code is compared
    too: a run that failed before must fail the same way."""
    outdir.mkdir(parents=True, exist_ok=True)
    cmd = [str(exe), "-options_file_yaml", str(ROOT / "inputs" / scene), "-output_dir", str(outdir)] + options
    t0 = time.perf_counter()
    with open(outdir / "stdout.txt", "w") as out, open(outdir / "stderr.txt", "w") as err:
        rc = subprocess.call(cmd, stdout=out, stderr=err, env=dict(os.environ, OMP_NUM_THREADS="1"))
    (outdir / "exit_code.txt").write_text(f"{rc}\n")
    return time.perf_counter() - t0, rc


def history_without_wall_time(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return []
    keep = [i for i, name in enumerate(rows[0]) if name != "wall_time"]
    return [[r[i] for i in keep] for r in rows]


def h5_digest(path):
    """{dataset name: (dtype, shape, sha256 of the bytes)} of every dataset in the file."""
    import h5py

    out = {}

    # Walked by name rather than with visititems, which does not follow the external links of the
    # index fields.h5 into fields.d/ (solver/output/XdmfWriter.hh); the same names either way.
    def walk(group, prefix):
        for key in group:
            obj, name = group[key], prefix + key
            if isinstance(obj, h5py.Dataset):
                data = obj[()]
                raw = data.tobytes() if hasattr(data, "tobytes") else bytes(str(data), "utf-8")
                out[name] = (str(obj.dtype), tuple(obj.shape), hashlib.sha256(raw).hexdigest())
            else:
                walk(obj, name + "/")

    with h5py.File(path, "r") as f:
        walk(f, "")
    return out


def compare(ref, new):
    """A list of differences between two output directories (empty: identical)."""
    diffs = []
    rc_ref, rc_new = ((d / "exit_code.txt").read_text().strip() for d in (ref, new))
    if rc_ref != rc_new:
        diffs.append(f"exit code {rc_ref} -> {rc_new}")
    for d in (ref, new):
        if not (d / "history.csv").is_file():
            diffs.append(f"no history.csv in {d}")
    if not diffs:
        a, b = history_without_wall_time(ref / "history.csv"), history_without_wall_time(new / "history.csv")
        if a[:1] != b[:1]:
            diffs.append(f"history.csv columns differ: {a[:1]} vs {b[:1]}")
        elif len(a) != len(b):
            diffs.append(f"history.csv has {len(a) - 1} rows -> {len(b) - 1}")
        else:
            for i, (ra, rb) in enumerate(zip(a, b)):
                if ra != rb:
                    cols = [a[0][k] for k in range(len(ra)) if ra[k] != rb[k]]
                    diffs.append(f"history.csv row {i} differs in {', '.join(cols[:6])}")
                    break
    fa, fb = ref / "fields.h5", new / "fields.h5"
    if fa.is_file() != fb.is_file():
        diffs.append("fields.h5 present in only one run")
    elif fa.is_file():
        da, db = h5_digest(fa), h5_digest(fb)
        if set(da) != set(db):
            diffs.append(f"fields.h5 datasets differ: {sorted(set(da) ^ set(db))[:6]}")
        else:
            bad = [k for k in sorted(da) if da[k] != db[k]]
            if bad:
                diffs.append(f"fields.h5: {len(bad)} of {len(da)} datasets differ (first: {bad[0]})")
    return diffs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=str(ROOT / "build" / "compax"), help="candidate executable")
    ap.add_argument("--reference", help="reference executable (the build before the change)")
    ap.add_argument("--reference-dir", help="reference outputs (reused when present)")
    ap.add_argument("--out", default="/tmp/compax-identical/new", help="candidate outputs")
    ap.add_argument("--scenes", nargs="*", help="a subset of: " + " ".join(s[0] for s in SCENES))
    args = ap.parse_args()
    if not args.reference and not args.reference_dir:
        ap.error("give --reference EXE or --reference-dir DIR")
    refdir = pathlib.Path(args.reference_dir or "/tmp/compax-identical/ref-" +
                          hashlib.sha256(pathlib.Path(args.reference).read_bytes()).hexdigest()[:12])
    newdir = pathlib.Path(args.out)
    chosen = [s for s in SCENES if not args.scenes or s[0] in args.scenes]
    unknown = set(args.scenes or []) - {s[0] for s in SCENES}
    if unknown:
        ap.error(f"unknown scene(s) {sorted(unknown)}")
    failed = 0
    print(f"{'scene':24s} {'ref s':>8s} {'new s':>8s}  result")
    for name, scene, opts in chosen:
        ref, new = refdir / name, newdir / name
        tref = "cached"
        if not (ref / "exit_code.txt").is_file():
            if not args.reference:
                print(f"{name:24s} no reference outputs in {ref} and no --reference executable")
                failed += 1
                continue
            tref = f"{run(args.reference, scene, opts, ref)[0]:8.1f}"
        tnew, _ = run(args.exe, scene, opts, new)
        diffs = compare(ref, new)
        failed += bool(diffs)
        print(f"{name:24s} {tref:>8s} {tnew:8.1f}  {'identical' if not diffs else 'DIFFERENT: ' + '; '.join(diffs)}",
              flush=True)
    print("all identical" if not failed else f"{failed} scene(s) differ")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
