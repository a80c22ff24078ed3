#!/usr/bin/env python3
"""The paper's ductile case studies (Ransing, Lewis & Gethin 2004), end to end.

  case_study.py case1 [--out out/case1] [-- compax options]
      runs inputs/case1_mesh_{very_coarse,coarse,fine,very_fine}.yaml, writes curves.png (the four
      punch-force curves, the paper's Fig. 4) and deviation.csv (each curve's maximum deviation
      from the very fine one, with wall time, steps and how far each run got), and one
      deformed-shape picture per mesh (eps_<level>.png, the paper's Fig. 3).
  case_study.py case2 [--out out/case2] [-- compax options]
      runs inputs/case2_soft.yaml and inputs/case2_hard_soft.yaml, writes curves.png (both
      punch-force curves, the paper's Fig. 8) and eps_hard_soft.png (the mixture's deformed shape
      coloured by equivalent plastic strain, the paper's Fig. 7).

Options after -- go to every compax run (e.g. -- -mesh_h_surface 0.05 for a quick look).
Completed runs in --out are reused; delete a run's directory to repeat it.
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import curve_study  # noqa: E402
import plot_fields  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
CASES = {
    "case1": [("very_coarse", "case1_mesh_very_coarse.yaml"), ("coarse", "case1_mesh_coarse.yaml"),
              ("fine", "case1_mesh_fine.yaml"), ("very_fine", "case1_mesh_very_fine.yaml")],
    "case2": [("soft", "case2_soft.yaml"), ("hard_soft", "case2_hard_soft.yaml")],
}
TITLES = {"case1": "Case 1: mesh sensitivity (hard/soft mixture)",
          "case2": "Case 2: hard/soft mixture against pure soft"}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", choices=sorted(CASES), help="which study")
    ap.add_argument("--out", help="output directory (default out/<case>)")
    ap.add_argument("--exe", default=str(ROOT / "build" / "compax"), help="compax executable")
    argv = sys.argv[1:] if argv is None else list(argv)
    # Everything after "--" goes to compax (an argparse remainder after the positional case would
    # also swallow --out and --exe).
    cut = argv.index("--") if "--" in argv else len(argv)
    a = ap.parse_args(argv[:cut])
    a.options = argv[cut:]
    out = pathlib.Path(a.out or ROOT / "out" / a.case)
    runs = CASES[a.case]
    args = ["--scenes"] + [str(ROOT / "inputs" / f) for _, f in runs]
    args += ["--labels", ",".join(label for label, _ in runs), "--body", "punch", "--out", str(out),
             "--exe", a.exe, "--title", TITLES[a.case]] + a.options
    rows = curve_study.main(args)
    # The deformed shapes at the end of each run (case 2: the mixture only, as Fig. 7).
    first = 0 if a.case == "case1" else len(runs) - 1
    for i in range(first, len(runs)):
        label = runs[i][0]
        if plot_fields.main([str(out / f"run{i}"), "--field", "equivalent_plastic_strain",
                             "--out", str(out / f"eps_{label}.png")]) != 0:
            sys.exit(f"case_study.py: error: could not draw the deformed shape of {label}")
    return rows


if __name__ == "__main__":
    main()
