// Compressible neo-Hookean hyperelasticity (model "neo_hookean"), for soft polymer and excipient
// particles that deform elastically far beyond the small-strain range.
//
// Finite strain, total Lagrangian, F = I + H, J = det F, b = F Fᵀ, with the energy
//   ψ = μ/2 (I₁ − 3) − μ ln J + λ/2 (ln J)²,  I₁ = tr C = F:F
// (the compressible neo-Hookean form of Bonet & Wood, Nonlinear Continuum Mechanics for Finite
// Element Analysis, ch. 6), whose stress and exact consistent tangent are
//   P = ∂ψ/∂F = μ (F − F⁻ᵀ) + λ ln J F⁻ᵀ = τ F⁻ᵀ,  τ = μ (b − I) + λ ln J I,
//   A_iJkL = ∂P_iJ/∂F_kL = μ δ_ik δ_JL + (μ − λ ln J) F⁻¹_Jk F⁻¹_Li + λ F⁻¹_Ji F⁻¹_Lk,
// major-symmetric since P derives from ψ. Why this form: it is stress free at F = I and its
// initial moduli are exactly the Lamé constants λ, μ of (E, ν), so E and ν mean what they mean for
// the other models; ψ → ∞ as J → 0, so no finite work compresses an element to zero volume, which
// matters in compaction; and it is the simplest such law (no parameter beyond E and ν). Its
// volumetric part stays convex for J < exp(1 + μ/λ) > e, far beyond any dilation compaction
// produces.
//
// Small kinematics is the linearisation at F = I, which is exactly linear elasticity
// σ = λ tr(ε) I + 2μ ε (evaluated by LinearElastic): the same initial moduli, no geometric terms.
//
// Plane strain as for the other materials: the caller's H has a zero third row and column, so
// F₃₃ = 1 and P₃₃ = λ ln J is returned; the tangent covers the in-plane components only.
#pragma once

#include "materials/LinearElastic.hh"

namespace compax {

template <int dim>
class NeoHookean : public Material<dim> {
 public:
  NeoHookean(std::string name, double E, double nu, double density);
  static ModelSpec<dim> spec();

  void evaluate(Kinematics kin, const Eigen::Matrix3d &H, const double *hist_old, double *hist_new,
                PointResponse<dim> &out, bool want_tangent) const override;

  double youngsModulus() const override { return linear_.youngsModulus(); }
  double poissonRatio() const override { return linear_.poissonRatio(); }
  double density() const override { return linear_.density(); }
  const std::string &name() const override { return linear_.name(); }
  const std::string &model() const override { return model_; }

 private:
  void evaluateFinite(const Eigen::Matrix3d &H, PointResponse<dim> &out, bool want_tangent) const;

  LinearElastic<dim> linear_;  // the small-strain law, and the constants λ, μ
  std::string model_ = "neo_hookean";
};

}  // namespace compax
