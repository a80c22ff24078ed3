// Normal contact laws: pressure as a function of the penetration x of a point past a surface.
//
// Halo law (the paper's eq. 1 without its damping term): p = k·x/(t − x). The halo is the layer of
// thickness t behind the master surface that slave points may enter; the pressure grows without
// bound as x → t, so t is the largest admissible penetration (a barrier). Linear penalty:
// p = (k/t)·x, the halo law linearised at first touch, so both laws share k and t and agree at
// small penetration. Pressures are per unit reference area of the slave surface.
#pragma once

namespace compax {

enum class ContactLawType { Halo, Linear };

struct ContactLaw {
  ContactLawType type = ContactLawType::Halo;
  double k = 0.0;  // MPa: halo modulus (proportional to Young's modulus, as the paper found)
  double t = 0.0;  // mm: halo thickness (about 10% of the surface element size)

  // Pressure p(x) and slope dp/dx for penetration x > 0. Returns false when x is not admissible
  // (halo law: x >= t), in which case p and dp are left untouched.
  bool pressure(double x, double &p, double &dpdx) const
  {
    if (type == ContactLawType::Linear) {
      p = k / t * x;
      dpdx = k / t;
      return true;
    }
    if (x >= t) return false;
    const double r = t - x;
    p = k * x / r;
    dpdx = k * t / (r * r);
    return true;
  }

  // Energy density φ(x) = ∫0^x p: for energy accounting (recoverable contact energy).
  double energy(double x) const;

  // Penetration ratio reported to users: x/t for the halo law; for the linear law x over the
  // surface element size h (the paper's stability measure).
  double penetrationRatio(double x, double h_surface) const
  {
    return type == ContactLawType::Halo ? x / t : x / h_surface;
  }
};

}  // namespace compax
