// J2 (von Mises) plasticity with linear isotropic hardening (model "von_mises").
//
// Hardening law: σy(ε̄p) = σy0 + H ε̄p, where ε̄p = ∫ √(2/3 dεp:dεp) is the equivalent plastic
// strain (logarithmic at finite strain) and H is the slope of the true (Kirchhoff, see below) yield
// stress versus ε̄p. This is how we read the paper's "Hardening modulus 500 N/mm²": H = dσy/dε̄p,
// the plastic modulus, not the elastoplastic tangent Et = E H/(E + H) of the uniaxial stress versus
// total strain curve. In uniaxial tension the model gives σ = σy0 + H ε̄p with total log strain
// ε = σ/E + ε̄p.
//
// Small strain: additive split ε = εe + εp, classic radial return, consistent (algorithmic) tangent.
//
// Finite strain: multiplicative split F = Fe Fp, Hencky elasticity τ = K tr(εe) I + 2G dev(εe) with
// εe = ½ ln be, and the exponential-map return (Simo 1992; de Souza Neto, Perić & Owen, ch. 14):
//   be_trial = F Cp⁻¹ Fᵀ,  εe_trial = ½ ln be_trial,  radial return in log space (the very same
//   algorithm as small strain),  be = exp(2 εe),  Cp⁻¹ = F⁻¹ be F⁻ᵀ,  P = τ F⁻ᵀ.
// The yield function is written on the Kirchhoff stress τ = J σ. Since plastic flow is isochoric,
// J = exp(tr εe) departs from 1 only by the elastic volume change (≈ (1 − 2ν) σ/E, ~1e-3 for
// metals), so σy is the Cauchy yield stress to that accuracy.
//
// History (historySize() = 8 doubles per point):
//   [0..5] plastic tensor, symmetric, stored (xx, yy, zz, xy, yz, xz):
//          Small: εp.   Finite: Cp⁻¹ − I (zero when virgin; stored shifted to keep digits at
//          small plastic strain; to first order it equals −2 εp).
//          The meaning depends on the kinematics, so one history array serves one kinematics.
//   [6]    ε̄p, equivalent plastic strain.
//   [7]    plastic work density w_p = ∫ σy dε̄p per unit reference volume, accumulated per step as
//          Δε̄p (σy(ε̄p_n) + σy(ε̄p_n+1))/2, the exact integral for linear hardening. It equals
//          ∫ τ:dεp along the return path and, with ψ, closes the energy balance W_ext = ψ + w_p.
//          It includes the part ½ H ε̄p² that a thermodynamic split would call stored (hardening)
//          energy; for compaction energy accounting all of it is the work lost to plasticity.
//
// Tangent symmetry: the small-strain algorithmic tangent is symmetric. So is the finite-strain one
// for this model: with isotropic Hencky elasticity and associative J2 flow the exponential-map
// update derives from an incremental potential W(ε_trial) (τ = ∂W/∂ε_trial), and since τ is coaxial
// with be_trial, P = τ F⁻ᵀ = ∂W(½ ln(F Cp⁻¹ Fᵀ))/∂F; the consistent tangent is the Hessian of W
// with respect to F, major-symmetric (checked to round-off by the unit tests).
#pragma once

#include "materials/ModelSpec.hh"

namespace compax {

template <int dim>
class VonMises : public Material<dim> {
 public:
  static constexpr int kHistorySize = 8;
  static constexpr int kPlasticTensor = 0;  // 6 doubles
  static constexpr int kEquivalentPlasticStrain = 6;
  static constexpr int kPlasticWork = 7;

  VonMises(std::string name, double E, double nu, double density, double yield_stress,
           double hardening_modulus);
  static ModelSpec<dim> spec();

  int historySize() const override { return kHistorySize; }
  void initHistory(double *hist) const override;

  // hist_old and hist_new must both point to historySize() doubles (they may alias the same
  // storage only if the caller does not need hist_old afterwards).
  void evaluate(Kinematics kin, const Eigen::Matrix3d &H, const double *hist_old, double *hist_new,
                PointResponse<dim> &out, bool want_tangent) const override;

  double equivalentPlasticStrain(const double *hist) const override { return hist[kEquivalentPlasticStrain]; }
  double dissipatedEnergy(const double *hist) const override { return hist[kPlasticWork]; }
  bool symmetricTangent(Kinematics) const override { return true; }

  double youngsModulus() const override { return E_; }
  double poissonRatio() const override { return nu_; }
  double density() const override { return density_; }
  const std::string &name() const override { return name_; }
  const std::string &model() const override { return model_; }

  double yieldStress(double ebar) const { return sigmaY0_ + hardening_ * ebar; }
  double initialYieldStress() const { return sigmaY0_; }
  double hardeningModulus() const { return hardening_; }
  double shearModulus() const { return G_; }
  double bulkModulus() const { return K_; }

 private:
  // Outcome of the radial return for a trial elastic strain (small strain, or log strain in the
  // eigenbasis of be_trial at finite strain). The algorithmic tangent is
  //   dσ = K tr(dε) I + 2G a dev(dε) − 2G b (n:dε) n,
  // with a = 1, b = 0 on the elastic branch.
  struct Return {
    Eigen::Matrix3d stress;   // σ (small) or τ (finite)
    Eigen::Matrix3d epsE;     // elastic strain after the return
    Eigen::Matrix3d n;        // unit deviatoric flow direction (plastic branch only)
    double dgamma = 0.0;      // Δε̄p
    double a = 1.0, b = 0.0;
    bool plastic = false;
  };
  Return radialReturn(const Eigen::Matrix3d &epsTrial, double ebar) const;
  Eigen::Matrix3d algorithmicTangent(const Return &r, const Eigen::Matrix3d &deps) const;
  double elasticEnergy(const Eigen::Matrix3d &epsE) const;
  void updateScalars(const Return &r, const double *hist_old, double *hist_new) const;

  void evaluateSmall(const Eigen::Matrix3d &H, const double *hist_old, double *hist_new,
                     PointResponse<dim> &out, bool want_tangent) const;
  void evaluateFinite(const Eigen::Matrix3d &H, const double *hist_old, double *hist_new,
                      PointResponse<dim> &out, bool want_tangent) const;

  std::string name_;
  std::string model_ = "von_mises";
  double E_, nu_, density_, sigmaY0_, hardening_;
  double G_, K_;
};

}  // namespace compax
