// Brittle particle material (model "rankine"): isotropic elasticity in the elements (the bulk of a
// brittle particle does not yield) and fracture in the cohesive links between them, which open
// when the normal traction on the facet reaches the tensile strength (a Rankine criterion on the
// facets the mesh offers) and soften so that each unit of crack area dissipates the fracture
// energy (materials/CohesiveLaw.hh; the links live in solver/fracture/CohesiveZone.hh).
#pragma once

#include "materials/Fracturing.hh"
#include "materials/LinearElastic.hh"

namespace compax {

template <int dim>
class Rankine : public Material<dim>, public Fracturing {
 public:
  Rankine(std::string name, double E, double nu, double density, double tensileStrength,
          double fractureEnergy);
  static ModelSpec<dim> spec();

  // The bulk is elastic: no history, no return mapping.
  void evaluate(Kinematics kin, const Eigen::Matrix3d &H, const double *hist_old, double *hist_new,
                PointResponse<dim> &out, bool want_tangent) const override
  {
    bulk_.evaluate(kin, H, hist_old, hist_new, out, want_tangent);
  }
  double tensileStrength() const override { return ft_; }
  double fractureEnergy() const override { return Gf_; }
  double youngsModulus() const override { return bulk_.youngsModulus(); }
  double poissonRatio() const override { return bulk_.poissonRatio(); }
  double density() const override { return bulk_.density(); }
  const std::string &name() const override { return bulk_.name(); }
  const std::string &model() const override { return model_; }

 private:
  LinearElastic<dim> bulk_;
  std::string model_ = "rankine";
  double ft_, Gf_;
};

}  // namespace compax
