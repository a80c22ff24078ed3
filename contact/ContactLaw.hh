// Normal contact laws: pressure as a function of the penetration x of a point past a surface.
//
// Halo law (the paper's eq. 1 without its damping term; damping is AddDamping below):
// p = k·x/(t − x). The halo is the layer of thickness t behind the master surface that slave
// points may enter; the pressure grows without bound as x → t, so t is the largest admissible
// penetration (a barrier). Linear penalty: p = (k/t)·x, the halo law linearised at first touch,
// so both laws share k and t and agree at small penetration. Pressures are per unit reference
// area of the slave surface.
#pragma once

namespace compax {

enum class ContactLawType { Halo, Linear };

struct ContactLaw {
  ContactLawType type = ContactLawType::Halo;
  double k = 0.0;  // MPa: halo modulus (proportional to Young's modulus, as the paper found)
  double t = 0.0;  // mm: halo thickness (about 10% of the surface element size)

  // The law's pressure in any scalar type (double or dual numbers), for x in its admissible range.
  template <class S>
  S lawPressure(const S &x) const
  {
    return type == ContactLawType::Linear ? S((k / t) * x) : S(k * x / (t - x));
  }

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

  // Incremental potential of the damped traction max(0, p(s) + a·(s − xn)) (see AddDamping):
  // Ψ(x) = ∫0^x max(0, p(s) + a·(s − xn)) ds, for a > 0 and a committed penetration xn >= 0.
  // Its derivative is the traction the residual uses, so the energy line search keeps minimising
  // a function whose gradient is R. For xn = 0 it is φ(x) + a x²/2.
  double dampedEnergy(double x, double xn, double a) const;

  // Whether a point's contact state counts in the active-set signature that Newton's convergence
  // test compares between iterations. A point at the contact boundary (measured: gaps of 1e-13 to
  // 1e-9 mm on case2_hard_soft) may enter and leave contact at every iteration while carrying a
  // force of k·(x/t)·w ≈ 1e-9·E·h, below the residual tolerance 1e-11·E·L for h ≤ L/100: such flips
  // cannot change whether the state is balanced, but they would keep the signature from settling.
  bool significant(double x) const { return x > 1e-9 * t; }

  // Penetration ratio reported to users: x/t for the halo law; for the linear law x over the
  // surface element size h (the paper's stability measure).
  double penetrationRatio(double x, double h_surface) const
  {
    return type == ContactLawType::Halo ? x / t : x / h_surface;
  }
};

// Normal damping (-contact_damping c): the traction p(x) of the law plus c·v_n, v_n the rate of
// penetration, while in contact (x > 0). The paper (Ransing, Lewis & Gethin 2004, eq. 1) writes
// c·v/x, which is unbounded at first touch (x → 0 with v > 0); c·v is the bounded form, zero at
// rest, and it keeps the barrier of the halo law untouched. In the quasi-static solver v_n is the
// backward difference (x − x_n)/Δt over the load step (x_n the committed penetration of the same
// point, 0 if it was not in contact; Δt in load time), so the term is a viscous regularisation in
// pseudo-time, like Abaqus' contact stabilisation, of stiffness a = c/Δt. The total is clamped at
// zero: a point separating faster than its law pressure can follow carries no traction rather than
// an adhesive pull.
//
// Adds a·dx (dx = x − x_n) to the law's p and a to its slope dp, or sets both to zero where the
// clamp is active; returns true in that case.
inline bool AddDamping(double a, double dx, double &p, double &dp)
{
  const double pt = p + a * dx;
  if (pt <= 0.0) {
    p = dp = 0.0;
    return true;
  }
  p = pt;
  dp += a;
  return false;
}

// The normal traction pT of a contact point in dual numbers T (they carry its tangent): the law's
// (*prm.law) pressure at penetration pen, plus the damping a·(x − x_n) when a = prm.damp > 0
// (AddDamping, clamp included). pv becomes the (damped) total's value, the limit friction scales;
// out receives the penetration, the law's pressure p (for output), the energy w·φ and, with
// damping, the damping work, the potential beyond w·φ and whether the clamp acted (ContactPair.hh's
// and TriangleContactPair.hh's results). Returns false, out.admissible false, past the barrier.
//
// A point that started its contact already overlapping by prm.penOffset (a crack face released
// inside another, ParticleContact::startOverlap) feels the law of its overlap beyond that.
template <class T, class Params, class Out>
bool NormalTraction(const T &overlap, const Params &prm, double &pv, T &pT, Out &out)
{
  const ContactLaw &law = *prm.law;
  const T pen = overlap - prm.penOffset;
  out.pen = pen.value();
  double dpv;
  if (!law.pressure(out.pen, pv, dpv)) {
    out.admissible = false;
    return false;
  }
  const double w = prm.w, damp = prm.damp, penOld = prm.penOld;
  pT = law.lawPressure(pen);
  out.p = pv;
  out.energy = w * law.energy(out.pen);
  if (damp > 0.0) {
    const double dx = out.pen - penOld, pl = pv;
    double dpd = dpv;
    out.clamped = AddDamping(damp, dx, pv, dpd);
    pT = out.clamped ? T(0.0) : T(pT + damp * (pen - penOld));
    out.dampingDissipation = w * (pv - pl) * dx;
    out.dampingPotential = w * (law.dampedEnergy(out.pen, penOld, damp) - law.energy(out.pen));
  }
  return true;
}

}  // namespace compax
