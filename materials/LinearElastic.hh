// Isotropic elasticity (model "elastic").
//
// Small strain: σ = λ tr(ε) I + 2μ ε with ε = sym(H); P is σ and the tangent is the constant
// elasticity tensor. Finite strain: Hencky hyperelasticity, i.e. the same linear law between the
// Kirchhoff stress and the logarithmic (Hencky) strain,
//   τ = λ tr(ε) I + 2μ ε,  ε = ½ ln b,  b = F Fᵀ,  F = I + H,  P = τ F⁻ᵀ,
//   ψ = ½ λ tr(ε)² + μ ε:ε,
// which reproduces the small-strain law to first order, is exactly hyperelastic (P = ∂ψ/∂F, hence a
// major-symmetric tangent) and stays well behaved in strong compression, unlike St Venant–Kirchhoff.
// Elastic particles carry no history and do no return mapping.
#pragma once

#include "materials/ModelSpec.hh"

namespace compax {

template <int dim>
class LinearElastic : public Material<dim> {
 public:
  LinearElastic(std::string name, double E, double nu, double density);
  static ModelSpec<dim> spec();

  void evaluate(Kinematics kin, const Eigen::Matrix3d &H, const double *hist_old, double *hist_new,
                PointResponse<dim> &out, bool want_tangent) const override;

  double youngsModulus() const override { return E_; }
  double poissonRatio() const override { return nu_; }
  double density() const override { return density_; }
  const std::string &name() const override { return name_; }
  const std::string &model() const override { return model_; }

  double lameLambda() const { return lambda_; }
  double shearModulus() const { return mu_; }

 private:
  void evaluateSmall(const Eigen::Matrix3d &H, PointResponse<dim> &out, bool want_tangent) const;
  void evaluateFinite(const Eigen::Matrix3d &H, PointResponse<dim> &out, bool want_tangent) const;

  std::string name_;
  std::string model_ = "elastic";
  double E_, nu_, density_;
  double lambda_, mu_;
};

}  // namespace compax
