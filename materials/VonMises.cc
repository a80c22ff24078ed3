#include "materials/VonMises.hh"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "materials/TensorFunctions.hh"

namespace compax {

namespace {

// A trial state counts as plastic only if it exceeds the yield stress by more than round-off.
// Re-evaluating a just-returned state (same H, committed history) reproduces a trial stress on the
// yield surface up to ~1e-16 relative; without this margin that noise would register as a
// spurious plastic step.
constexpr double kYieldTolerance = 1e-12;

const double kSqrt3Over2 = std::sqrt(1.5);

Eigen::Matrix3d deviator(const Eigen::Matrix3d &X) {
  return X - (X.trace() / 3.0) * Eigen::Matrix3d::Identity();
}

}  // namespace

template <int dim>
VonMises<dim>::VonMises(std::string name, double E, double nu, double density, double yield_stress,
                        double hardening_modulus)
    : name_(std::move(name)), E_(E), nu_(nu), density_(density), sigmaY0_(yield_stress),
      hardening_(hardening_modulus) {
  G_ = E / (2.0 * (1.0 + nu));
  K_ = E / (3.0 * (1.0 - 2.0 * nu));
}

// Representative values: a light alloy with the paper's hardening modulus, yield strain 1.4e-3.
template <int dim>
ModelSpec<dim> VonMises<dim>::spec() {
  std::vector<ParameterSpec> parameters = elasticConstantSpecs(70000.0, 0.33, 2.7e-9);
  parameters.push_back(
      {"yield_stress", "Initial yield stress sigma_y0 (MPa) [von_mises, required]", Bound::Positive, 100.0});
  parameters.push_back(
      {"hardening_modulus",
       "Linear isotropic hardening dsigma_y/d(equivalent log plastic strain) (MPa) [von_mises, required]",
       Bound::NonNegative, 500.0});
  return {"von_mises", parameters,
          [](const std::string &name, const ParameterValues &p) -> std::unique_ptr<Material<dim>> {
            return std::make_unique<VonMises<dim>>(name, p["E"], p["nu"], p["density"], p["yield_stress"],
                                                   p["hardening_modulus"]);
          }};
}

template <int dim>
void VonMises<dim>::initHistory(double *hist) const {
  std::fill(hist, hist + kHistorySize, 0.0);
}

template <int dim>
typename VonMises<dim>::Return VonMises<dim>::radialReturn(const Eigen::Matrix3d &epsTrial,
                                                           double ebar) const {
  Return r;
  const double tr = epsTrial.trace();
  const Eigen::Matrix3d sTrial = 2.0 * G_ * deviator(epsTrial);
  const double sNorm = sTrial.norm();
  const double qTrial = kSqrt3Over2 * sNorm;
  const double yieldOld = yieldStress(ebar);
  const double f = qTrial - yieldOld;
  const Eigen::Matrix3d volumetric = K_ * tr * Eigen::Matrix3d::Identity();
  if (!(f > kYieldTolerance * yieldOld)) {
    r.stress = volumetric + sTrial;
    r.epsE = epsTrial;
    return r;
  }
  // Linear hardening makes the consistency condition q_trial − 3G Δγ = σy(ε̄p + Δγ) linear in Δγ,
  // so the return is closed form: no local Newton iteration and the state lands on the yield
  // surface to round-off.
  r.plastic = true;
  r.dgamma = f / (3.0 * G_ + hardening_);
  r.n = sTrial / sNorm;
  const double shrink = 1.0 - 3.0 * G_ * r.dgamma / qTrial;
  r.stress = volumetric + shrink * sTrial;
  r.epsE = epsTrial - (kSqrt3Over2 * r.dgamma) * r.n;
  // de Souza Neto et al. (7.120): D = K I⊗I + 2G shrink I_dev − 6G² (1/(3G+H) − Δγ/q_trial) n⊗n.
  r.a = shrink;
  r.b = 3.0 * G_ * (1.0 / (3.0 * G_ + hardening_) - r.dgamma / qTrial);
  return r;
}

template <int dim>
Eigen::Matrix3d VonMises<dim>::algorithmicTangent(const Return &r, const Eigen::Matrix3d &deps) const {
  Eigen::Matrix3d dsigma = K_ * deps.trace() * Eigen::Matrix3d::Identity() + 2.0 * G_ * r.a * deviator(deps);
  if (r.plastic) dsigma -= (2.0 * G_ * r.b * r.n.cwiseProduct(deps).sum()) * r.n;
  return dsigma;
}

template <int dim>
double VonMises<dim>::elasticEnergy(const Eigen::Matrix3d &epsE) const {
  const double tr = epsE.trace();
  return 0.5 * K_ * tr * tr + G_ * deviator(epsE).squaredNorm();
}

template <int dim>
void VonMises<dim>::updateScalars(const Return &r, const double *hist_old, double *hist_new) const {
  const double ebarOld = hist_old[kEquivalentPlasticStrain];
  const double ebarNew = ebarOld + r.dgamma;
  hist_new[kEquivalentPlasticStrain] = ebarNew;
  hist_new[kPlasticWork] =
      hist_old[kPlasticWork] + 0.5 * r.dgamma * (yieldStress(ebarOld) + yieldStress(ebarNew));
}

template <int dim>
void VonMises<dim>::evaluate(Kinematics kin, const Eigen::Matrix3d &H, const double *hist_old,
                             double *hist_new, PointResponse<dim> &out, bool want_tangent) const {
  if (kin == Kinematics::Small)
    evaluateSmall(H, hist_old, hist_new, out, want_tangent);
  else
    evaluateFinite(H, hist_old, hist_new, out, want_tangent);
}

template <int dim>
void VonMises<dim>::evaluateSmall(const Eigen::Matrix3d &H, const double *hist_old, double *hist_new,
                                  PointResponse<dim> &out, bool want_tangent) const {
  const Eigen::Matrix3d epsP = unpackSymmetric(hist_old + kPlasticTensor);
  const Return r = radialReturn(0.5 * (H + H.transpose()) - epsP, hist_old[kEquivalentPlasticStrain]);
  out.P = r.stress;
  out.psi = elasticEnergy(r.epsE);
  out.yielded = r.plastic;
  // Written after every read of hist_old, so aliased history arrays are safe.
  if (r.plastic)
    packSymmetric(epsP + (kSqrt3Over2 * r.dgamma) * r.n, hist_new + kPlasticTensor);
  else
    packSymmetric(epsP, hist_new + kPlasticTensor);
  updateScalars(r, hist_old, hist_new);
  if (!want_tangent) return;
  // ∂σ_iJ/∂H_kL: the algorithmic tangent written out on the in-plane components.
  const double c1 = K_ - 2.0 * G_ * r.a / 3.0, c2 = G_ * r.a, c3 = 2.0 * G_ * r.b;
  for (int i = 0; i < dim; ++i)
    for (int J = 0; J < dim; ++J)
      for (int k = 0; k < dim; ++k)
        for (int L = 0; L < dim; ++L) {
          double v = c1 * (i == J) * (k == L) + c2 * ((i == k) * (J == L) + (i == L) * (J == k));
          if (r.plastic) v -= c3 * r.n(i, J) * r.n(k, L);
          out.A(i * dim + J, k * dim + L) = v;
        }
}

template <int dim>
void VonMises<dim>::evaluateFinite(const Eigen::Matrix3d &H, const double *hist_old, double *hist_new,
                                   PointResponse<dim> &out, bool want_tangent) const {
  const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + H;
  if (!(F.determinant() > 0.0)) {
    // No physical stress for an inverted element: NaN lets the solver reject the step. The
    // committed state is carried over unchanged so a rejected iterate cannot corrupt it.
    out.setNotANumber();
    out.yielded = false;
    if (hist_new != hist_old) std::copy(hist_old, hist_old + kHistorySize, hist_new);
    return;
  }
  const Eigen::Matrix3d D = unpackSymmetric(hist_old + kPlasticTensor);  // Cp⁻¹ − I
  const Eigen::Matrix3d Cpinv = Eigen::Matrix3d::Identity() + D;
  // be_trial − I = (F Fᵀ − I) + F (Cp⁻¹ − I) Fᵀ, formed without adding and subtracting I so that
  // small elastic strains keep their relative accuracy.
  const Eigen::Matrix3d bm1 = H + H.transpose() + H * H.transpose();
  const Eigen::Matrix3d beTrialm1 = bm1 + F * D * F.transpose();
  const SymmetricSpectrum s = spectralDecomposition(beTrialm1);
  Eigen::Matrix3d epsTrial = Eigen::Matrix3d::Zero();
  for (int a = 0; a < 3; ++a) epsTrial(a, a) = 0.5 * std::log1p(s.values(a));
  // τ is an isotropic function of εe_trial, so the return runs in its eigenbasis, where every
  // tensor involved is diagonal.
  const Return r = radialReturn(epsTrial, hist_old[kEquivalentPlasticStrain]);
  const Eigen::Matrix3d tau = s.vectors * r.stress * s.vectors.transpose();
  const Eigen::Matrix3d Finv = F.inverse();
  out.P = tau * Finv.transpose();
  out.psi = elasticEnergy(r.epsE);
  out.yielded = r.plastic;
  if (r.plastic) {
    // be − I = exp(2 εe) − I; then Cp⁻¹ − I = F⁻¹ (be − I − (b − I)) F⁻ᵀ, again shift-free.
    Eigen::Vector3d bem1Principal;
    for (int a = 0; a < 3; ++a) bem1Principal(a) = std::expm1(2.0 * r.epsE(a, a));
    const Eigen::Matrix3d bem1 = spectralSynthesis(s.vectors, bem1Principal);
    const Eigen::Matrix3d Dnew = Finv * (bem1 - bm1) * Finv.transpose();
    packSymmetric(0.5 * (Dnew + Dnew.transpose()), hist_new + kPlasticTensor);
  } else {
    packSymmetric(D, hist_new + kPlasticTensor);
  }
  updateScalars(r, hist_old, hist_new);
  if (!want_tangent) return;
  const auto dtau = [this, &r](const Eigen::Matrix3d &deps) { return algorithmicTangent(r, deps); };
  logStrainTangent<dim>(F, Finv, Cpinv, log1pSymDerivative(s), tau, dtau, out.A);
}

template class VonMises<2>;
template class VonMises<3>;

}  // namespace compax
