#include "materials/LinearElastic.hh"

#include <cmath>

#include <Eigen/LU>

#include "materials/TensorFunctions.hh"

namespace compax {

template <int dim>
LinearElastic<dim>::LinearElastic(std::string name, double E, double nu, double density)
    : name_(std::move(name)), E_(E), nu_(nu), density_(density) {
  lambda_ = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  mu_ = E / (2.0 * (1.0 + nu));
}

template <int dim>
ModelSpec<dim> LinearElastic<dim>::spec() {
  return elasticModelSpec<LinearElastic, dim>("elastic", 10000.0, 0.3, 1e-9);
}

template <int dim>
void LinearElastic<dim>::evaluate(Kinematics kin, const Eigen::Matrix3d &H, const double *,
                                  double *, PointResponse<dim> &out, bool want_tangent) const {
  out.yielded = false;
  if (kin == Kinematics::Small)
    evaluateSmall(H, out, want_tangent);
  else
    evaluateFinite(H, out, want_tangent);
}

template <int dim>
void LinearElastic<dim>::evaluateSmall(const Eigen::Matrix3d &H, PointResponse<dim> &out,
                                       bool want_tangent) const {
  const Eigen::Matrix3d eps = 0.5 * (H + H.transpose());
  const double tr = eps.trace();
  out.P = lambda_ * tr * Eigen::Matrix3d::Identity() + 2.0 * mu_ * eps;
  out.psi = 0.5 * lambda_ * tr * tr + mu_ * eps.squaredNorm();
  if (!want_tangent) return;
  // ∂σ_iJ/∂H_kL = λ δ_iJ δ_kL + μ (δ_ik δ_JL + δ_iL δ_Jk): minor symmetry comes from ε = sym(H).
  for (int i = 0; i < dim; ++i)
    for (int J = 0; J < dim; ++J)
      for (int k = 0; k < dim; ++k)
        for (int L = 0; L < dim; ++L)
          out.A(i * dim + J, k * dim + L) =
              lambda_ * (i == J) * (k == L) + mu_ * ((i == k) * (J == L) + (i == L) * (J == k));
}

template <int dim>
void LinearElastic<dim>::evaluateFinite(const Eigen::Matrix3d &H, PointResponse<dim> &out,
                                        bool want_tangent) const {
  const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + H;
  const double J = F.determinant();
  if (!(J > 0.0)) {
    out.setNotANumber();
    return;
  }
  // b − I formed from H directly keeps the strain accurate when it is small.
  const Eigen::Matrix3d bm1 = H + H.transpose() + H * H.transpose();
  const SymmetricSpectrum s = spectralDecomposition(bm1);
  Eigen::Vector3d eps;
  for (int a = 0; a < 3; ++a) eps(a) = 0.5 * std::log1p(s.values(a));
  const double tr = eps.sum();
  const Eigen::Vector3d tauPrincipal = lambda_ * tr * Eigen::Vector3d::Ones() + 2.0 * mu_ * eps;
  const Eigen::Matrix3d tau = spectralSynthesis(s.vectors, tauPrincipal);
  const Eigen::Matrix3d Finv = F.inverse();
  out.P = tau * Finv.transpose();
  out.psi = 0.5 * lambda_ * tr * tr + mu_ * eps.squaredNorm();
  if (!want_tangent) return;
  const double lambda = lambda_, mu = mu_;
  const auto dtau = [lambda, mu](const Eigen::Matrix3d &deps) -> Eigen::Matrix3d {
    return lambda * deps.trace() * Eigen::Matrix3d::Identity() + 2.0 * mu * deps;
  };
  logStrainTangent<dim>(F, Finv, Eigen::Matrix3d::Identity(), log1pSymDerivative(s), tau, dtau, out.A);
}

template class LinearElastic<2>;
template class LinearElastic<3>;

}  // namespace compax
