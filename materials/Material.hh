// Point-level constitutive interface shared by every particle material.
//
// A material sees one quadrature point at a time: the displacement gradient H = ∇_X u and the
// committed history in, stress, consistent tangent and trial history out. Plane strain is handled
// by the caller passing a 3x3 H whose third row and column are zero; the material always works with
// full 3x3 tensors (σzz matters for plasticity) but returns the tangent only over the dim x dim
// in-plane components, so 2D kernels do no 3D work they do not need.
//
// What only some models can do is a separate capability interface that those models also derive
// from (fracture: materials/Fracturing.hh), not a member of this one.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

namespace compax {

// Small strain: P is the Cauchy stress σ(ε), ε = sym(H). Finite strain: P is the first
// Piola-Kirchhoff stress of F = I + H (total Lagrangian).
enum class Kinematics { Small, Finite };

template <int dim>
struct PointResponse {
  using Tangent = Eigen::Matrix<double, dim * dim, dim * dim>;
  Eigen::Matrix3d P;  // stress conjugate to H
  Tangent A;          // ∂P_iJ/∂H_kL, row index i*dim+J, column k*dim+L (in-plane only)
  double psi = 0.0;   // recoverable strain energy per unit reference volume
  bool yielded = false;  // the point left the elastic domain in this evaluation

  // The response of an inverted or degenerate element (det F <= 0), which has no physical stress:
  // NaN makes the failure visible to the solver, which rejects the step, instead of returning a
  // plausible number (such as the stress of a mirror image).
  void setNotANumber() {
    P.setConstant(std::numeric_limits<double>::quiet_NaN());
    A.setConstant(std::numeric_limits<double>::quiet_NaN());
    psi = std::numeric_limits<double>::quiet_NaN();
  }
};

template <int dim>
class Material {
 public:
  virtual ~Material() = default;

  // Number of doubles of history per quadrature point (0 for elastic materials).
  virtual int historySize() const { return 0; }
  // History of a virgin point.
  virtual void initHistory(double *hist) const {}

  // Evaluate at one point. hist_old is the committed history (historySize() doubles), hist_new
  // receives the trial history; both may be null when historySize() == 0. The tangent is only
  // computed when want_tangent is true.
  virtual void evaluate(Kinematics kin, const Eigen::Matrix3d &H, const double *hist_old,
                        double *hist_new, PointResponse<dim> &out, bool want_tangent) const = 0;

  // Derived quantities read from the committed history (for output and energy accounting).
  virtual double equivalentPlasticStrain(const double *hist) const { return 0.0; }
  virtual double dissipatedEnergy(const double *hist) const { return 0.0; }  // per reference volume
  // True when the consistent tangent has major symmetry (lets the solver use Cholesky).
  virtual bool symmetricTangent(Kinematics kin) const { return true; }

  // Elastic constants every material has: used for penalty scaling and stable time steps.
  virtual double youngsModulus() const = 0;
  virtual double poissonRatio() const = 0;
  virtual double density() const = 0;
  virtual const std::string &name() const = 0;
  virtual const std::string &model() const = 0;
};

}  // namespace compax
