// Coulomb friction at one contact point, regularised by a tangential penalty (elastic stick):
// the tangential traction follows the classical return map of a rate-independent plasticity model
// whose "yield" limit is μ·p.
//
//   trial:  t_tr = t_n − ε_T·Δs      (Δs: slip increment of the slave point relative to the master
//                                      surface since the last accepted step, in the tangent basis)
//   stick:  |t_tr| ≤ μ p  →  t = t_tr,             ∂t/∂Δs = −ε_T I,            ∂t/∂p = 0
//   slip:   |t_tr| > μ p  →  t = μ p t_tr/|t_tr|,  ∂t/∂Δs = −ε_T μp/|t_tr| (I − e⊗e), ∂t/∂p = μ e
//
// t is the traction the master exerts on the slave (per unit reference area), opposing the slip.
// The tangent is unsymmetric through ∂t/∂p. The template parameter is the number of tangent
// directions (1 in 2D, 2 in 3D).
//
// The map is backward Euler in the slip: t and the limit μp are those at the end of the
// increment, so the traction is continuous across stick/slip (|t_tr| = μp gives the same t on
// both branches) and the dissipation of a slipping increment is μp times its irreversible part.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace compax {

// Default tangential penalty ε_T relative to the normal penalty stiffness k/t of the point's
// contact law (-contact_friction_penalty). With ε_T = k/t the elastic slip of a sticking point,
// |t|/ε_T ≤ μp·t/k, is at most μ times its normal penetration at small penetration (p ≈ k x/t):
// the tangential regularisation error is of the size of the normal one, and the stick stiffness is
// the normal stiffness at first touch, so friction adds no stiffer scale to the tangent.
inline constexpr double kDefaultFrictionPenalty = 1.0;

template <int nt>
struct FrictionPoint {
  using Vec = Eigen::Matrix<double, nt, 1>;
  using Mat = Eigen::Matrix<double, nt, nt>;
  Vec t = Vec::Zero();          // tangential traction
  Mat dt_ds = Mat::Zero();      // ∂t/∂Δs
  Vec dt_dp = Vec::Zero();      // ∂t/∂p
  bool slipping = false;
  double trialNorm = 0.0;       // |t_tr| (its distance from μp says how near the switch a point is)
  double dissipation = 0.0;     // frictional work of the increment per unit area (slip only)
  double energy = 0.0;          // elastic energy of the tangential penalty, |t|²/(2 ε_T), per unit area
};

// mu: friction coefficient, epsT: tangential penalty (MPa/mm, > 0), p: normal pressure (>= 0).
template <int nt>
FrictionPoint<nt> CoulombReturn(double mu, double epsT, double p, const Eigen::Matrix<double, nt, 1> &tOld,
                                const Eigen::Matrix<double, nt, 1> &slip)
{
  using Vec = typename FrictionPoint<nt>::Vec;
  using Mat = typename FrictionPoint<nt>::Mat;
  FrictionPoint<nt> r;
  const Vec tr = tOld - epsT * slip;
  const double ntr = tr.norm(), limit = mu * p;
  r.trialNorm = ntr;
  if (ntr <= limit) {
    r.t = tr;
    r.dt_ds = -epsT * Mat::Identity();
    r.energy = 0.5 * ntr * ntr / epsT;
    return r;
  }
  const Vec e = tr / ntr;
  r.slipping = true;
  r.t = limit * e;
  r.dt_ds = -epsT * limit / ntr * (Mat::Identity() - e * e.transpose());
  r.dt_dp = mu * e;
  // The slip part of the increment, (|t_tr| − μp)/ε_T along e, does work μp per unit slip.
  r.dissipation = limit * (ntr - limit) / epsT;
  r.energy = 0.5 * limit * limit / epsT;
  return r;
}

}  // namespace compax
