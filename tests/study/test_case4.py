"""Case study 4 in 3D (issue "Three dimensions"), a study (ctest label `study`, about 20 min):

1. Mesh convergence of the two-sphere force curve (inputs/case4_spheres_3d.yaml) at three surface
   resolutions, h = 0.1, 0.07 and 0.05 mm, against h = 0.04 as reference: the RMS of the relative
   difference of the platen force curve on t in [0.2, 1] falls as h falls, and the finest of the
   three is within the issue's 5%. The RMS (L2) norm, not the max: the curves carry steps of a few
   per cent where rings of surface nodes come into contact with the platens, whose size is set by
   the mesh rather than by its refinement; in the max norm the three levels measured 10.7%, 5.1% and
   5.7% (RMS 3.9%, 2.3%, 1.5%; end forces within 0.8%, 0.9% and 0.3%).
2. The 2 x 2 x 2 simple-cubic die (inputs/case4_die_3d.yaml) with one material for all is the unit
   cell of inputs/case4_die_cell_3d.yaml: frictionless walls are mirror planes, so each sphere
   deforms as the cell's and the die stresses at density 0.8 are the cell's. Both on the same
   coarse mesh (h = 0.1); tolerance 5%: the spheres' meshes are translated copies, not mirror
   images (the cell's own sigma_x and sigma_y differ by 2% for that reason), and the two runs
   stop at slightly different densities past 0.8.
"""
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "integration"))
import compax_run  # noqa: E402


def force_curve(d):
    h = compax_run.history(d)
    return np.asarray(h["time"]), -np.asarray(h["top_fz"])


def test_two_sphere_force_curve_converges(tmp_path):
    scene = compax_run.scene("case4_spheres_3d.yaml")
    curves = {}
    for h in (0.1, 0.07, 0.05, 0.04):
        d = tmp_path / f"h{h}"
        compax_run.run(scene, d, "-mesh_h_surface", h, "-mesh_h_interior", max(0.1, h), "-solver_linear", "direct",
                       timeout=3600)
        curves[h] = force_curve(d)
    tg = np.linspace(0.2, 1.0, 81)
    Fr = np.interp(tg, *curves[0.04])
    errors = []
    for h in (0.1, 0.07, 0.05):
        e = (np.interp(tg, *curves[h]) - Fr) / Fr
        errors.append(float(np.sqrt(np.mean(e * e))))
        print(f"h {h}: force curve RMS difference {errors[-1]:.2%} from h 0.04 (max {np.max(np.abs(e)):.2%}; end force "
              f"{curves[h][1][-1]:.3f} N against {curves[0.04][1][-1]:.3f})")
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.05


def test_identical_spheres_in_the_die_are_the_unit_cell(tmp_path):
    coarse = ["-mesh_h_surface", "0.1", "-mesh_h_interior", "0.12"]
    die, cell = tmp_path / "die", tmp_path / "cell"
    compax_run.run(compax_run.scene("case4_die_3d.yaml"), die, *coarse, "-particles_material", "soft_ductile",
                   timeout=3600)
    compax_run.run(compax_run.scene("case4_die_cell_3d.yaml"), cell, *coarse, timeout=3600)
    hd, hc = compax_run.history(die), compax_run.history(cell)
    for name in ("sigma_z", "sigma_x", "sigma_y", "p", "q"):
        # Both at density 0.8: each interpolated along its own density history.
        vd = np.interp(0.8, hd["relative_density"], hd[name])
        vc = np.interp(0.8, hc["relative_density"], hc[name])
        print(f"{name} at density 0.8: die {vd:.1f} MPa, cell {vc:.1f} MPa ({vd / vc - 1:+.2%})")
        assert abs(vd / vc - 1.0) < 0.05, name
