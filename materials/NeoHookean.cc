#include "materials/NeoHookean.hh"

#include <cmath>

#include <Eigen/LU>

namespace compax {

template <int dim>
NeoHookean<dim>::NeoHookean(std::string name, double E, double nu, double density)
    : linear_(std::move(name), E, nu, density) {}

// Representative values: a soft pharmaceutical polymer (E of a few hundred MPa, nearly
// incompressible, density 1200 kg/m³).
template <int dim>
ModelSpec<dim> NeoHookean<dim>::spec() {
  return elasticModelSpec<NeoHookean, dim>("neo_hookean", 300.0, 0.4, 1.2e-9);
}

template <int dim>
void NeoHookean<dim>::evaluate(Kinematics kin, const Eigen::Matrix3d &H, const double *hist_old,
                               double *hist_new, PointResponse<dim> &out, bool want_tangent) const {
  if (kin == Kinematics::Small)
    linear_.evaluate(kin, H, hist_old, hist_new, out, want_tangent);
  else
    evaluateFinite(H, out, want_tangent);
}

template <int dim>
void NeoHookean<dim>::evaluateFinite(const Eigen::Matrix3d &H, PointResponse<dim> &out,
                                     bool want_tangent) const {
  out.yielded = false;
  const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + H;
  const double detF = F.determinant();
  if (!(detF > 0.0)) {
    out.setNotANumber();  // ln J is undefined
    return;
  }
  const double lambda = linear_.lameLambda(), mu = linear_.shearModulus();
  // J − 1 = tr H + I₂(H) + det H and b − I = H + Hᵀ + H Hᵀ are formed from H rather than by
  // subtracting 1 and I, so that the stress keeps its relative accuracy at small strain (where
  // F − F⁻ᵀ would cancel to a few digits). Far from J = 1 the determinant itself is the accurate
  // one: in strong compression the sum for J − 1 cancels instead.
  const double trH = H.trace();
  const double Jm1 = trH + 0.5 * (trH * trH - (H * H).trace()) + H.determinant();
  const double lnJ = std::abs(Jm1) < 0.5 ? std::log1p(Jm1) : std::log(detF);
  const Eigen::Matrix3d bm1 = H + H.transpose() + H * H.transpose();
  const Eigen::Matrix3d tau = mu * bm1 + lambda * lnJ * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d Finv = F.inverse();
  out.P = tau * Finv.transpose();
  // The first two terms of ψ cancel to first order in H: its relative round-off, ~1e-16/|H|, is
  // harmless for the energy accounting that reads it.
  out.psi = 0.5 * mu * bm1.trace() - mu * lnJ + 0.5 * lambda * lnJ * lnJ;
  if (!want_tangent) return;
  const double c = mu - lambda * lnJ;
  for (int i = 0; i < dim; ++i)
    for (int J = 0; J < dim; ++J)
      for (int k = 0; k < dim; ++k)
        for (int L = 0; L < dim; ++L)
          out.A(i * dim + J, k * dim + L) =
              mu * (i == k) * (J == L) + c * Finv(J, k) * Finv(L, i) + lambda * Finv(J, i) * Finv(L, k);
}

template class NeoHookean<2>;
template class NeoHookean<3>;

}  // namespace compax
