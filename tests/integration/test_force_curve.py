"""python/force_curve.py, the peak and drop reader of the brittle studies (docs/fracture.md), on
synthetic curves whose features are known exactly."""
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "python"))
import force_curve  # noqa: E402


def test_window_means_of_a_line_are_its_midpoint_values():
    """The mean of a linear force over a window is its value at the window's centre."""
    u = np.linspace(0.0, 1.0, 11)
    c, m = force_curve.window_means(u, 2.0 * u + 1.0, 0.25)
    assert np.allclose(c, [0.125, 0.375, 0.625, 0.875])
    assert np.allclose(m, 2.0 * c + 1.0)


def test_first_peak_finds_peak_drop_and_rerise():
    """A rise to 10 at u = 1, a fall to 4 at u = 2 and a rise to 12 at u = 4: peak 10 at 1, trough 4
    at 2 (drop 60%), re-rise where the force is back above 4 + 0.3 * 10 = 7, i.e. at u = 2.75."""
    u = np.array([0.0, 1.0, 2.0, 4.0])
    f = np.array([0.0, 10.0, 4.0, 12.0])
    uu = np.linspace(0.0, 4.0, 401)
    p = force_curve.first_peak(uu, np.interp(uu, u, f))
    assert abs(p["peak_travel"] - 1.0) < 1e-9 and abs(p["peak_force"] - 10.0) < 1e-9
    assert abs(p["trough_travel"] - 2.0) < 1e-9 and abs(p["drop"] - 0.6) < 1e-9
    assert abs(p["rerise_travel"] - 2.75) < 1e-9


def test_first_peak_needs_the_full_drop():
    """A 29% dip is not a peak at drop = 0.3, and a monotone curve has none."""
    uu = np.linspace(0.0, 3.0, 301)
    dip = np.interp(uu, [0.0, 1.0, 2.0, 3.0], [0.0, 10.0, 7.1, 12.0])
    assert force_curve.first_peak(uu, dip) is None
    assert force_curve.first_peak(uu, uu) is None
    p = force_curve.first_peak(uu, dip, drop=0.25)
    assert abs(p["drop"] - 0.29) < 1e-9 and p["rerise_travel"] is not None
