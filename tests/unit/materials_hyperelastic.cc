// Properties every registered model without history must have at finite strain, checked for each
// with its representative parameters (a newly registered elastic model is tested here with no
// edit): stress free when undeformed, hyperelastic (P = ∂ψ/∂F, so that the energy balance
// W_ext = ψ closes without dissipation), objective with a symmetric Cauchy stress, plane strain as
// the 3D law restricted, reducing to its small-strain law at small strain, and refusing inverted
// elements.
#include <cmath>

#include "PetscTestMain.hh"
#include "materials_support.hh"

using namespace compax;
using namespace compax::test;

namespace {

// A strongly deformed, non-symmetric, non-coaxial state (J ≈ 0.98).
Matrix3d deformed() {
  Matrix3d H;
  H << 0.2, -0.1, 0.05, 0.15, -0.25, 0.1, -0.05, 0.3, 0.1;
  return H;
}

// The registered models without history, built from their representative parameters.
template <int dim>
std::vector<std::unique_ptr<Material<dim>>> elasticMaterials() {
  std::vector<std::unique_ptr<Material<dim>>> out;
  for (auto &mat : representativeMaterials<dim>())
    if (mat->historySize() == 0) out.push_back(std::move(mat));
  return out;
}

}  // namespace

// Requirement: the undeformed state carries no stress and no energy, in both kinematics.
TEST(Hyperelastic, UndeformedIsStressFree) {
  for (const auto &mat : elasticMaterials<3>())
    for (Kinematics kin : {Kinematics::Small, Kinematics::Finite}) {
      PointResponse<3> r;
      mat->evaluate(kin, Matrix3d::Zero(), nullptr, nullptr, r, false);
      EXPECT_EQ(r.P.norm(), 0.0) << describe(*mat, kin);
      EXPECT_EQ(r.psi, 0.0) << describe(*mat, kin);
    }
}

// Requirement: at finite strain P = ∂ψ/∂H (central differences of ψ at a strongly deformed
// state). Tolerance 1e-8 relative: step 1e-6 on ψ ~ 0.1 E gives round-off 1e-16·0.1 E/1e-6 ~
// 1e-11 E against |P| ~ 0.3 E, and truncation ~(1e-6)² relative.
TEST(Hyperelastic, StressIsEnergyGradient) {
  for (const auto &mat : elasticMaterials<3>()) {
    PointResponse<3> r, rp, rm;
    const Matrix3d H = deformed();
    mat->evaluate(Kinematics::Finite, H, nullptr, nullptr, r, false);
    Matrix3d dpsi;
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        Matrix3d Hp = H, Hm = H;
        Hp(i, j) += h, Hm(i, j) -= h;
        mat->evaluate(Kinematics::Finite, Hp, nullptr, nullptr, rp, false);
        mat->evaluate(Kinematics::Finite, Hm, nullptr, nullptr, rm, false);
        dpsi(i, j) = (rp.psi - rm.psi) / (2 * h);
      }
    EXPECT_LT(relDiff(r.P, dpsi), 1e-8) << mat->model();
  }
}

// Requirement: the 2D material is the 3D one restricted to plane strain: same P (including P33)
// and the in-plane block of the 3D tangent, in both kinematics. Tolerance 1e-14: identical
// arithmetic up to the ordering inside the eigen solver.
TEST(Hyperelastic, PlaneStrainMatches3D) {
  const auto m2 = elasticMaterials<2>();
  const auto m3 = elasticMaterials<3>();
  ASSERT_EQ(m2.size(), m3.size());
  Matrix3d H = Matrix3d::Zero();
  H.topLeftCorner<2, 2>() << 0.12, -0.3, 0.05, -0.2;
  for (size_t m = 0; m < m2.size(); ++m)
    for (Kinematics kin : {Kinematics::Small, Kinematics::Finite}) {
      PointResponse<2> r2;
      PointResponse<3> r3;
      m2[m]->evaluate(kin, H, nullptr, nullptr, r2, true);
      m3[m]->evaluate(kin, H, nullptr, nullptr, r3, true);
      EXPECT_LT(relDiff(r2.P, r3.P), 1e-14) << describe(*m3[m], kin);
      Eigen::Matrix4d block;
      for (int i = 0; i < 2; ++i)
        for (int J = 0; J < 2; ++J)
          for (int k = 0; k < 2; ++k)
            for (int L = 0; L < 2; ++L) block(i * 2 + J, k * 2 + L) = r3.A(i * 3 + J, k * 3 + L);
      EXPECT_LT(relDiff(r2.A, block), 1e-14) << describe(*m3[m], kin);
    }
}

// Requirement: objectivity. A rigid rotation F → R F maps P → R P and A_iJkL → R_ia R_kb A_aJbL,
// leaves ψ and the invariants of τ unchanged, and the Cauchy stress σ = P Fᵀ/J is symmetric.
// Tolerance 1e-13 relative: a few 3x3 products and an eigen-decomposition of a rotated tensor,
// each at round-off.
template <int dim>
void checkObjectivity(const Material<dim> &mat, const Matrix3d &R) {
  Matrix3d H = Matrix3d::Zero();
  H.topLeftCorner<dim, dim>() = Matrix3d((Matrix3d() << 0.25, -0.1, 0.05, 0.2, -0.15, 0.1, 0.0, 0.12, 0.08).finished())
                                    .topLeftCorner<dim, dim>();
  PointResponse<dim> r, rr;
  mat.evaluate(Kinematics::Finite, H, nullptr, nullptr, r, true);
  const Matrix3d Hr = R * (Matrix3d::Identity() + H) - Matrix3d::Identity();
  mat.evaluate(Kinematics::Finite, Hr, nullptr, nullptr, rr, true);
  const std::string where = describe(mat, Kinematics::Finite);
  EXPECT_LT(relDiff(rr.P, R * r.P), 1e-13) << where;
  const Matrix3d tau = kirchhoff(Kinematics::Finite, H, r.P), taur = kirchhoff(Kinematics::Finite, Hr, rr.P);
  EXPECT_LT(relDiff(taur.transpose(), taur), 1e-13) << where;
  EXPECT_NEAR(taur.trace(), tau.trace(), 1e-13 * tau.norm()) << where;
  EXPECT_NEAR(taur.squaredNorm(), tau.squaredNorm(), 1e-13 * tau.squaredNorm()) << where;
  EXPECT_NEAR(taur.determinant(), tau.determinant(), 1e-13 * std::pow(tau.norm(), 3)) << where;
  typename PointResponse<dim>::Tangent Arot = PointResponse<dim>::Tangent::Zero();
  for (int i = 0; i < dim; ++i)
    for (int J = 0; J < dim; ++J)
      for (int k = 0; k < dim; ++k)
        for (int L = 0; L < dim; ++L)
          for (int a = 0; a < dim; ++a)
            for (int b = 0; b < dim; ++b) Arot(i * dim + J, k * dim + L) += R(i, a) * R(k, b) * r.A(a * dim + J, b * dim + L);
  EXPECT_LT(relDiff(rr.A, Arot), 1e-13) << where;
  EXPECT_NEAR(rr.psi, r.psi, 1e-13 * r.psi) << where;
}
TEST(Hyperelastic, Objectivity2D) {
  for (const auto &mat : elasticMaterials<2>()) checkObjectivity<2>(*mat, rotation(Vector3d::UnitZ(), 1.1));
}
TEST(Hyperelastic, Objectivity3D) {
  for (const auto &mat : elasticMaterials<3>()) checkObjectivity<3>(*mat, rotation(Vector3d(0.3, -1.0, 2.0), 2.3));
}

// Requirement: at strains of 1e-6 the finite-strain response equals the small-strain one to
// relative order |H| (geometric terms are quadratic in H): tolerance 5e-6 on P, A and ψ.
TEST(Hyperelastic, FiniteReducesToSmall) {
  Matrix3d H;
  H << 0.7, -0.3, 0.2, 0.4, -0.5, 0.1, -0.6, 0.3, 0.9;
  H *= 1e-6;
  for (const auto &mat : elasticMaterials<3>()) {
    PointResponse<3> rs, rf;
    mat->evaluate(Kinematics::Small, H, nullptr, nullptr, rs, true);
    mat->evaluate(Kinematics::Finite, H, nullptr, nullptr, rf, true);
    EXPECT_LT(relDiff(rf.P, rs.P), 5e-6) << mat->model();
    EXPECT_LT(relDiff(rf.A, rs.A), 5e-6) << mat->model();
    EXPECT_NEAR(rf.psi, rs.psi, 5e-6 * rs.psi) << mat->model();
  }
}

// Requirement: an inverted element (det F <= 0) yields NaN stress rather than a plausible number.
TEST(Hyperelastic, InvertedElementGivesNaN) {
  Matrix3d H = Matrix3d::Zero();
  H(0, 0) = -1.5;
  for (const auto &mat : elasticMaterials<3>()) {
    PointResponse<3> r;
    mat->evaluate(Kinematics::Finite, H, nullptr, nullptr, r, true);
    EXPECT_TRUE(std::isnan(r.P(0, 0))) << mat->model();
  }
}
