// Helpers shared by the materials unit tests: the registered models built from their
// representative parameters, finite-difference tangents, material-point drivers (history
// bookkeeping, mixed stress/strain control) and stress measures.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "materials/Material.hh"
#include "materials/MaterialRegistry.hh"

namespace compax::test {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Every registered model, named after itself, built from its representative parameter values.
template <int dim>
std::vector<std::unique_ptr<Material<dim>>> representativeMaterials() {
  std::vector<std::unique_ptr<Material<dim>>> out;
  for (const ModelSpec<dim> &spec : registeredMaterialModels<dim>()) {
    ParameterValues p;
    for (const ParameterSpec &s : spec.parameters) p.set(s.key, s.representative);
    out.push_back(spec.create(spec.model, p));
  }
  return out;
}

// "<model> dim=<dim> small|finite", to say where an expectation failed.
template <int dim>
std::string describe(const Material<dim> &mat, Kinematics kin) {
  return mat.model() + " dim=" + std::to_string(dim) + (kin == Kinematics::Small ? " small" : " finite");
}

inline double relDiff(const Eigen::MatrixXd &a, const Eigen::MatrixXd &b) {
  return (a - b).norm() / b.norm();
}

// In-plane restriction of a 3x3 displacement gradient (plane strain for dim = 2).
template <int dim>
Matrix3d inPlane(const Matrix3d &H) {
  Matrix3d R = Matrix3d::Zero();
  R.topLeftCorner<dim, dim>() = H.topLeftCorner<dim, dim>();
  return R;
}

// Rotation by angle about a unit axis (Rodrigues).
inline Matrix3d rotation(Vector3d axis, double angle) {
  axis.normalize();
  Matrix3d K;
  K << 0, -axis(2), axis(1), axis(2), 0, -axis(0), -axis(1), axis(0), 0;
  return Matrix3d::Identity() + std::sin(angle) * K + (1.0 - std::cos(angle)) * K * K;
}

// Kirchhoff stress from the stress P a material returns: σ itself at small strain, P Fᵀ at finite.
inline Matrix3d kirchhoff(Kinematics kin, const Matrix3d &H, const Matrix3d &P) {
  return kin == Kinematics::Small ? P : Matrix3d(P * (Matrix3d::Identity() + H).transpose());
}

inline double vonMisesStress(const Matrix3d &S) {
  const Matrix3d s = S - S.trace() / 3.0 * Matrix3d::Identity();
  return std::sqrt(1.5) * s.norm();
}

// Central finite difference of P (in-plane components) with respect to the in-plane entries of H,
// at fixed committed history.
template <int dim>
typename PointResponse<dim>::Tangent fdTangent(const Material<dim> &mat, Kinematics kin,
                                               const Matrix3d &H, const double *hist, double h) {
  typename PointResponse<dim>::Tangent A;
  std::vector<double> scratch(std::max(mat.historySize(), 1));
  PointResponse<dim> rp, rm;
  for (int k = 0; k < dim; ++k)
    for (int L = 0; L < dim; ++L) {
      Matrix3d Hp = H, Hm = H;
      Hp(k, L) += h;
      Hm(k, L) -= h;
      mat.evaluate(kin, Hp, hist, scratch.data(), rp, false);
      mat.evaluate(kin, Hm, hist, scratch.data(), rm, false);
      for (int i = 0; i < dim; ++i)
        for (int J = 0; J < dim; ++J) A(i * dim + J, k * dim + L) = (rp.P(i, J) - rm.P(i, J)) / (2.0 * h);
    }
  return A;
}

// One material point: holds the committed history and advances it step by step.
template <int dim>
struct MaterialPoint {
  const Material<dim> &mat;
  Kinematics kin;
  std::vector<double> hist, trial;

  MaterialPoint(const Material<dim> &m, Kinematics k)
      : mat(m), kin(k), hist(std::max(m.historySize(), 1)), trial(hist.size()) {
    mat.initHistory(hist.data());
  }
  PointResponse<dim> evaluate(const Matrix3d &H, bool tangent = true) {
    PointResponse<dim> r;
    mat.evaluate(kin, H, hist.data(), trial.data(), r, tangent);
    return r;
  }
  // Evaluate at H and commit the resulting history.
  PointResponse<dim> step(const Matrix3d &H) {
    PointResponse<dim> r = evaluate(H);
    hist = trial;
    return r;
  }
};

// Uniaxial stress along x: given H11, find the lateral diagonal entries (H22, and H33 in 3D) such
// that P22 (= P33) = 0, by Newton on the material point with its own consistent tangent (which
// converges quadratically only if that tangent is right). In 2D the point is in plane strain, so
// this is uniaxial in-plane stress with ε33 = 0. Commits the history; returns the converged state.
template <int dim>
PointResponse<dim> uniaxialStep(MaterialPoint<dim> &pt, double H11, Matrix3d &H, int *iterations = nullptr) {
  constexpr int m = dim - 1;  // number of lateral unknowns
  H(0, 0) = H11;
  PointResponse<dim> r;
  int it = 0;
  for (; it < 50; ++it) {
    r = pt.evaluate(H);
    Eigen::Matrix<double, m, 1> res;
    Eigen::Matrix<double, m, m> jac;
    for (int a = 0; a < m; ++a) {
      res(a) = r.P(a + 1, a + 1);
      for (int b = 0; b < m; ++b) jac(a, b) = r.A((a + 1) * dim + (a + 1), (b + 1) * dim + (b + 1));
    }
    const double scale = std::max(std::abs(r.P(0, 0)), pt.mat.youngsModulus() * 1e-12);
    if (res.norm() < 1e-13 * scale) break;
    const Eigen::Matrix<double, m, 1> dx = jac.lu().solve(-res);
    for (int a = 0; a < m; ++a) H(a + 1, a + 1) += dx(a);
  }
  if (iterations) *iterations = it;
  pt.hist = pt.trial;
  return r;
}

}  // namespace compax::test
