"""Case study 3 (issue 6; the paper's Figs 9-10), a study (ctest label `study`; its six runs took
4713 s one at a time with two or three other runs beside them, the longest 1990 s): requirement "with no ductile particles brittle failure occurs; at and above the
suppression fraction it does not; the fraction found is reported".

python/brittle_study.py case3 runs inputs/case3_mixture.yaml at -n_ductile 0, 3, 6, 9, 12 and 25
and counts the broken brittle particles (two or more pieces) at the highest relative density that
every run with brittle particles reaches (runs stop at different densities, and brittle particles
keep breaking as the powder densifies). The suppression fraction is the smallest ductile fraction
from which on no brittle particle is broken there.

Tensile strength 200 MPa instead of Table 1's 0.2: at 0.2 MPa the brittle particles soften but do
not come apart (their critical opening 2 G_f/f_t = 0.02 mm; case 2 ends with none broken, and
case 3 with no ductile particles had no failed link at density 0.794), so there is no failure to
suppress. 200 MPa is the strength at which case 2 peaks where the paper's does (docs/fracture.md).
"""
import csv
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "integration"))
sys.path.insert(0, str(ROOT / "python"))
import brittle_study  # noqa: E402
import compax_run  # noqa: E402


def test_ductile_particles_suppress_brittle_failure(tmp_path):
    out = tmp_path / "case3"
    proc = subprocess.run([sys.executable, str(ROOT / "python" / "brittle_study.py"), "case3", "--out", str(out),
                           "--exe", str(compax_run.EXE), "--", "-mat_brittle_tensile_strength", "200"],
                          capture_output=True, text=True, timeout=7000)
    print(proc.stdout)
    assert proc.returncode == 0, proc.stderr
    with open(out / "mixture.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    broken = {int(r["n_ductile"]): int(r["broken_at_reference"]) for r in rows}
    reference = float(rows[0]["reference_density"])
    frac = brittle_study.suppression_fraction(
        [{"ductile_fraction": int(r["n_ductile"]) / 25.0, "broken_at_reference": broken[int(r["n_ductile"])]}
         for r in rows if int(r["n_ductile"]) < 25])
    print(f"broken brittle particles at density {reference:.3f}: {broken}; suppression fraction {frac}")
    assert broken[0] > 0, "no brittle failure without ductile particles"
    # The fraction is the smallest from which on no run breaks a brittle particle (by definition);
    # the candidates are 0, 3, 6, 9 and 12 of 25. Reference: the paper (Fig. 10 and its text) finds
    # fracture suppressed from 6 ductile particles, 24% of the volume. Asserted within one step of
    # the sweep (3 particles, 0.12): the fraction must be 0.12, 0.24 or 0.36 (measured 0.24). The
    # strength (200 MPa) was chosen on case 2's peak position, not on this result. (The former
    # `frac < 1.0` could not fail: the largest candidate is 12/25.)
    assert frac is not None, "brittle failure is not suppressed below 25 ductile particles"
    assert abs(frac - 0.24) <= 0.12 + 1e-12, f"suppression fraction {frac}, the paper's 0.24"
    assert (out / "curves.png").is_file() and (out / "suppression.png").is_file()
