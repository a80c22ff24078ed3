// Traction–separation law of the cohesive links between the elements of a brittle particle: the
// point-level kernel of fracture (solver/fracture/CohesiveZone.hh owns the links and their history).
//
// Choice: cohesive links on every interior edge of a brittle particle, rather than a crack band.
// Why: the fragments the paper needs are bodies with free surfaces; a cohesive link that has
// failed leaves two faces that the contact search can see, and the connected pieces are found
// over the links, while a crack band leaves a continuous mesh of softened elements that must be
// cut afterwards. The energy per crack area is G_f by construction (the area under the law), so no
// element-size regularisation is needed.
//
// Law (intrinsic, in the link's local frame: opening δn along the normal, slip δs along it):
//  - elastic branch of stiffness K0 (α E/h: stiff enough that the links add a compliance of
//    about 1/α of the elements', soft enough to keep the tangent well conditioned) up to
//    δ0 = f_t/K0, where the normal traction reaches the tensile strength (Rankine on the facet);
//  - linear softening from f_t at δ0 to 0 at δc = 2 G_f/f_t, so the area under the envelope,
//    the energy dissipated per unit crack area when the link fails, is ½ f_t δc = G_f exactly;
//  - history κ = the largest normal opening reached; damage is driven by the normal opening only
//    (Rankine: shear and compression do not crack the material);
//  - unloading and reloading along the secant to the origin, S(κ) = T(κ)/κ: a partly opened crack
//    closes elastically and dissipates nothing more until κ grows;
//  - mixed mode: the slip is resisted by the committed secant, S(κ_old) δs (the shear stiffness
//    degrades with the same damage, updated when a step is accepted; a failed link carries no
//    shear); shear alone stores energy elastically and dissipates none;
//  - compression (δn < 0) is resisted by K0 at any damage: the crack faces cannot pass through
//    each other while the link holds them.
#pragma once

#include <algorithm>
#include <cmath>

namespace compax {

struct CohesiveLaw {
  double K0 = 0.0;  // elastic stiffness (MPa/mm)
  double ft = 0.0;  // tensile strength (MPa)
  double Gf = 0.0;  // fracture energy (N·mm/mm²)

  double delta0() const { return ft / K0; }
  double deltaC() const { return 2.0 * Gf / ft; }
  // Traction on the loading envelope at normal opening κ >= 0.
  double envelope(double k) const
  {
    const double d0 = delta0(), dc = deltaC();
    if (k <= d0) return K0 * k;
    if (k >= dc) return 0.0;
    return ft * (dc - k) / (dc - d0);
  }
  // Work along the envelope from 0 to κ (N·mm/mm²).
  double envelopeWork(double k) const
  {
    const double d0 = delta0(), dc = deltaC();
    if (k <= d0) return 0.5 * K0 * k * k;
    const double kk = std::min(k, dc);
    return 0.5 * ft * d0 + ft * (kk - d0) - 0.5 * ft * (kk - d0) * (kk - d0) / (dc - d0);
  }
  // Secant stiffness after a largest opening κ.
  double secant(double k) const { return k <= delta0() ? K0 : envelope(k) / k; }
  // Energy dissipated per unit area by a link whose largest opening is κ (0 .. G_f).
  double dissipation(double k) const { return k <= delta0() ? 0.0 : envelopeWork(k) - 0.5 * envelope(k) * k; }
  // Damage 1 − S/K0 (0 intact, 1 failed).
  double damage(double k) const { return 1.0 - secant(k) / K0; }
  bool failed(double k) const { return k >= deltaC(); }

  // The normal part of the link's potential at committed history kOld, as a function of the
  // normal opening: Φn, its slope (the normal traction) and curvature, and the trial history.
  //   δn <= 0:          ½ K0 δn²                     (closure, at any damage)
  //   0 < δn <= κ*:     ½ S(κ_old) δn²               (the secant; κ* = max(κ_old, δ0))
  //   δn > κ*:          ½ S(κ_old) κ*² + W(δn) − W(κ*)  (loading along the envelope)
  // continuous with its slope. The slip part is ½ S(κ_old) δs² (shear): a potential at fixed
  // history, so the links' forces are its exact gradient, frame rotation included, and conserve
  // energy between history updates.
  struct Normal {
    double phi = 0.0, t = 0.0, k = 0.0;  // Φn, dΦn/dδn, d²Φn/dδn²
    double kNew = 0.0;                   // max(κ_old, δn)
  };
  Normal normal(double dn, double kOld) const
  {
    Normal r;
    r.kNew = std::max(kOld, dn);
    const double d0 = delta0(), dc = deltaC(), kStar = std::max(kOld, d0), S = secant(kOld);
    if (dn <= 0.0) {
      r.phi = 0.5 * K0 * dn * dn, r.t = K0 * dn, r.k = K0;
    } else if (dn <= kStar) {
      r.phi = 0.5 * S * dn * dn, r.t = S * dn, r.k = S;
    } else {
      r.phi = 0.5 * S * kStar * kStar + envelopeWork(dn) - envelopeWork(kStar);
      r.t = envelope(dn);
      r.k = dn < dc ? -ft / (dc - d0) : 0.0;
    }
    return r;
  }
  // Recoverable energy per unit area after the step: normal part at the trial secant, slip at the
  // committed one (the slip energy a damage increment releases, ½ (S_old − S_new) δs², is counted
  // as dissipated when the step is accepted).
  double stored(double dn, double ds, double kOld, double kNew) const
  {
    const double dnp = std::max(dn, 0.0), dnm = std::min(dn, 0.0);
    return 0.5 * secant(kNew) * dnp * dnp + 0.5 * K0 * dnm * dnm + 0.5 * secant(kOld) * ds * ds;
  }
};

}  // namespace compax
