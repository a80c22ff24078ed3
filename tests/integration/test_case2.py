"""Case study 2, coarse (issue "Particle-particle contact", tests): requirement "the hard/soft
mixture (inputs/case2_hard_soft.yaml) is stiffer than pure soft (inputs/case2_soft.yaml): at every
relative density from 0.80 to 0.92 its punch force is the higher (the paper's Fig. 8)".

The mixture loses the quasi-static path near density 0.80 (README, "Case studies"), so it runs
explicitly with mass scaling, as its scene sets (scaled to an increment of 2e-5 s, 1.4e-5 s once
contacts stiffen: 42000 steps over the 0.59 s of load); the soft assembly runs quasi-statically,
and is also run with the mixture scene's explicit settings to check that those are quasi-static:
the two soft curves must agree within 3% (test_explicit_settings_are_quasi_static, under
`ctest -L study` as study.test_case2_marked: the default suite runs the mixture and the implicit
soft assembly). The scenes' mesh (P2, h_surface R/5, as tests/integration/test_assembly.py) takes
about 2 minutes per explicit run.

Curves are compared as means over density windows of 0.01: the explicit force carries ringing of
the mass-scaled assembly that a window of this width (about 0.022 mm of punch travel, 3000 explicit
steps) averages, while 12 windows still resolve the curve's rise by a factor of five.
"""
import numpy as np
import pytest

import compax_run

MIXTURE = compax_run.scene("case2_hard_soft.yaml")
FAST = ["-output_fields_every", "100000"]
IMPLICIT = ["-solver_mode", "implicit"]


def explicit_settings(path):
    """The mixture scene's `solver_mode` and `explicit_*` entries, as command-line options."""
    opts = []
    for line in open(path):
        key, _, value = line.split("#")[0].partition(":")
        if key.strip() == "solver_mode" or key.strip().startswith("explicit_"):
            opts += ["-" + key.strip(), value.strip()]
    return opts


EXPLICIT = explicit_settings(MIXTURE)
EDGES = np.arange(0.80, 0.92 + 1e-9, 0.01)


RUNS = {"mixture": ("case2_hard_soft.yaml", []), "soft": ("case2_soft.yaml", IMPLICIT),
        "soft_explicit": ("case2_soft.yaml", EXPLICIT)}
DEFAULT = ("mixture", "soft")  # the default suite's runs; soft_explicit runs under `ctest -L study`


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """runs(name): the history and summary of a run of RUNS, made when a test first asks for it."""
    assert "explicit" in EXPLICIT, EXPLICIT
    made = {}

    def get(name):
        if name not in made:
            scene, extra = RUNS[name]
            d = tmp_path_factory.mktemp(name)
            compax_run.run(compax_run.scene(scene), d, *FAST, *extra)
            made[name] = (compax_run.history(d), compax_run.summary(d))
        return made[name]
    return get


def window_means(h):
    d = np.asarray(h["relative_density"])
    f = -np.asarray(h["punch_fy"])
    means = []
    for lo, hi in zip(EDGES[:-1], EDGES[1:]):
        m = (d >= lo) & (d < hi)
        assert m.sum() >= 2, f"fewer than two records in density window [{lo:.2f}, {hi:.2f})"
        means.append(f[m].mean())
    return np.array(means)


def test_both_reach_the_target_density(runs):
    """Both assemblies compact to relative density 0.92 and stop there, completed."""
    for name in DEFAULT:
        h, s = runs(name)
        assert s["status"] == "completed", name
        assert h["relative_density"][-1] >= 0.92, name


@pytest.mark.study
def test_explicit_settings_are_quasi_static(runs):
    """With the mixture's explicit settings the soft assembly gives the quasi-static force curve:
    window means within 3% of the implicit run's, relative to its largest (issue 5's bound for
    explicit against implicit; measured 2.4%, in the window 0.81-0.82 where the assembly first
    rearranges and rings). The kinetic energy, mostly the bulk motion of the scaled mass behind
    the punch, is printed for the record (measured at most 7.4% of the work past density 0.80)."""
    imp, exp = window_means(runs("soft")[0]), window_means(runs("soft_explicit")[0])
    dev = np.abs(exp - imp) / imp.max()
    print("soft explicit vs implicit, per window:", np.round(dev, 4))
    h, s = runs("soft_explicit")
    assert s["status"] == "completed" and h["relative_density"][-1] >= 0.92
    check_energy_balance("soft_explicit", h)
    ke, w, d = np.asarray(h["E_kin"]), np.asarray(h["W_ext"]), np.asarray(h["relative_density"])
    print("max E_kin / W_ext past density 0.80:", (ke[d >= 0.80] / w[d >= 0.80]).max())
    assert dev.max() < 0.03


def test_mixture_is_stiffer_than_soft(runs):
    """The paper's Fig. 8: the hard/soft mixture needs more punch force than pure soft at every
    density window from 0.80 to 0.92 (the hard particles, yield stress 240 against 50 MPa, carry
    load without flowing). Margin 5%, above the 3% error bound of the explicit settings (measured:
    the mixture needs 1.27 to 1.55 times the soft force)."""
    mix, soft = window_means(runs("mixture")[0]), window_means(runs("soft")[0])
    print("mixture / soft per window:", np.round(mix / soft, 3))
    assert np.all(mix > 1.05 * soft)


def check_energy_balance(name, h):
    w = np.asarray(h["W_ext"])
    err = np.asarray(h["energy_error"])[w > 0.01 * w.max()]
    print(name, "max energy_error:", err.max())
    assert err.max() < 0.02, name


def test_energy_balance(runs):
    """The energy balance closes within 2% at every record of every run (issue 5)."""
    for name in DEFAULT:
        check_energy_balance(name, runs(name)[0])
