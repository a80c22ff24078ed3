// Unit tests of LinearElastic: closed-form uniaxial and shear responses at small and finite strain
// and the elasticity tensor at the undeformed state. Hyperelastic consistency, plane strain,
// objectivity and the small-strain limit are checked for every elastic model in
// materials_hyperelastic.cc.
#include "materials/LinearElastic.hh"

#include <cmath>

#include "PetscTestMain.hh"
#include "materials_support.hh"

using namespace compax;
using namespace compax::test;

namespace {

constexpr double kE = 10000.0, kNu = 0.3, kRho = 2.7e-9;
const double kMu = kE / (2 * (1 + kNu)), kLambda = kE * kNu / ((1 + kNu) * (1 - 2 * kNu));

template <int dim>
LinearElastic<dim> material() {
  return LinearElastic<dim>("steel", kE, kNu, kRho);
}

}  // namespace

// Requirement: small-strain uniaxial stress gives σ11 = E ε, lateral strain −ν ε (3D); in plane
// strain σ11 = E/(1−ν²) ε, ε22 = −ν/(1−ν) ε, σ33 = ν σ11. Tolerance 1e-12 relative: a linear
// problem solved by Newton to a 1e-13 residual.
TEST(LinearElastic, SmallStrainUniaxial) {
  const double eps = 2e-3;
  {
    auto mat = material<3>();
    MaterialPoint<3> pt(mat, Kinematics::Small);
    Matrix3d H = Matrix3d::Zero();
    const auto r = uniaxialStep(pt, eps, H);
    EXPECT_NEAR(r.P(0, 0), kE * eps, 1e-12 * kE * eps);
    EXPECT_NEAR(H(1, 1), -kNu * eps, 1e-12 * eps);
    EXPECT_NEAR(H(2, 2), -kNu * eps, 1e-12 * eps);
    EXPECT_NEAR(r.psi, 0.5 * kE * eps * eps, 1e-12 * kE * eps * eps);
  }
  {
    auto mat = material<2>();
    MaterialPoint<2> pt(mat, Kinematics::Small);
    Matrix3d H = Matrix3d::Zero();
    const auto r = uniaxialStep(pt, eps, H);
    const double s11 = kE / (1 - kNu * kNu) * eps;
    EXPECT_NEAR(r.P(0, 0), s11, 1e-12 * s11);
    EXPECT_NEAR(H(1, 1), -kNu / (1 - kNu) * eps, 1e-12 * eps);
    EXPECT_NEAR(r.P(2, 2), kNu * s11, 1e-12 * s11);
  }
}

// Requirement: Hencky uniaxial stress at finite strain: lateral stretch λ^−ν and Kirchhoff stress
// τ11 = E ln λ, i.e. P11 = E ln λ / λ (3D); plane strain: ln λ2 = −ν/(1−ν) ln λ,
// τ11 = E/(1−ν²) ln λ. Checked at 30 % tension and compression. Tolerance 1e-12 relative: exact
// closed form, Newton to 1e-13.
TEST(LinearElastic, FiniteStrainUniaxialHencky) {
  for (double stretch : {1.3, 0.7}) {
    const double e = std::log(stretch);
    {
      auto mat = material<3>();
      MaterialPoint<3> pt(mat, Kinematics::Finite);
      Matrix3d H = Matrix3d::Zero();
      const auto r = uniaxialStep(pt, stretch - 1, H);
      EXPECT_NEAR(1 + H(1, 1), std::pow(stretch, -kNu), 1e-12);
      EXPECT_NEAR(1 + H(2, 2), std::pow(stretch, -kNu), 1e-12);
      EXPECT_NEAR(r.P(0, 0), kE * e / stretch, 1e-12 * kE * std::abs(e));
      EXPECT_NEAR(r.psi, 0.5 * kE * e * e, 1e-12 * kE * e * e);
    }
    {
      auto mat = material<2>();
      MaterialPoint<2> pt(mat, Kinematics::Finite);
      Matrix3d H = Matrix3d::Zero();
      const auto r = uniaxialStep(pt, stretch - 1, H);
      EXPECT_NEAR(std::log(1 + H(1, 1)), -kNu / (1 - kNu) * e, 1e-12 * std::abs(e));
      const double tau11 = kE / (1 - kNu * kNu) * e;
      EXPECT_NEAR(r.P(0, 0) * stretch, tau11, 1e-12 * std::abs(tau11));
    }
  }
}

// Requirement: simple shear H = γ e1⊗e2. Small strain: σ12 = μγ, all else zero. Finite (Hencky,
// isochoric): with β = asinh(γ/2), τ12 = 4μβ/√(4+γ²), τ11 = −τ22 = 2μγβ/√(4+γ²), τ33 = 0,
// J = 1 so σ = τ. Checked in 2D and 3D at γ = 0.01 (small) and γ = 0.8 (finite). Tolerance
// 1e-12 relative to μγ: exact closed form, spectral round-off only.
template <int dim>
void checkSimpleShear() {
  auto mat = material<dim>();
  PointResponse<dim> r;
  Matrix3d H = Matrix3d::Zero();
  H(0, 1) = 0.01;
  mat.evaluate(Kinematics::Small, H, nullptr, nullptr, r, false);
  Matrix3d expected = Matrix3d::Zero();
  expected(0, 1) = expected(1, 0) = kMu * 0.01;
  EXPECT_LT((r.P - expected).norm(), 1e-12 * kMu * 0.01);

  const double g = 0.8, beta = std::asinh(g / 2), root = std::sqrt(4 + g * g);
  H(0, 1) = g;
  mat.evaluate(Kinematics::Finite, H, nullptr, nullptr, r, false);
  const Matrix3d tau = kirchhoff(Kinematics::Finite, H, r.P);
  expected.setZero();
  expected(0, 1) = expected(1, 0) = 4 * kMu * beta / root;
  expected(0, 0) = 2 * kMu * g * beta / root;
  expected(1, 1) = -expected(0, 0);
  EXPECT_LT((tau - expected).norm(), 1e-12 * kMu * g);
  EXPECT_NEAR(r.psi, 2 * kMu * beta * beta, 1e-12 * kMu * beta * beta);
}
TEST(LinearElastic, SimpleShear2D) { checkSimpleShear<2>(); }
TEST(LinearElastic, SimpleShear3D) { checkSimpleShear<3>(); }

// Requirement: the finite-strain tangent at the undeformed state (three equal eigenvalues of b)
// is exactly the small-strain elasticity tensor. Tolerance 1e-15 relative: identity eigenvectors,
// only the rounding of λ and μ products remains.
TEST(LinearElastic, UndeformedTangentIsElasticityTensor) {
  auto mat = material<3>();
  PointResponse<3> rs, rf;
  mat.evaluate(Kinematics::Small, Matrix3d::Zero(), nullptr, nullptr, rs, true);
  mat.evaluate(Kinematics::Finite, Matrix3d::Zero(), nullptr, nullptr, rf, true);
  EXPECT_LT(relDiff(rf.A, rs.A), 1e-15);
  EXPECT_EQ(rf.P.norm(), 0.0);
  EXPECT_NEAR(rs.A(0, 0), kLambda + 2 * kMu, 1e-12 * kE);
}
