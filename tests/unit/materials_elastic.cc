// Unit tests of LinearElastic: closed-form uniaxial and shear responses at small and finite strain,
// hyperelastic consistency, plane strain, objectivity and the small-strain limit.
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

// Requirement: the finite-strain model is hyperelastic, P = ∂ψ/∂H (checked by central differences
// of ψ at a strongly deformed state). Tolerance 1e-8 relative: step 1e-6 on ψ ~ 1e3 gives
// round-off 1e-13·1e3/1e-6 ~ 1e-4 MPa against |P| ~ 1e4 MPa, truncation ~1e-12.
TEST(LinearElastic, FiniteStrainIsHyperelastic) {
  auto mat = material<3>();
  Matrix3d H;
  H << 0.2, -0.1, 0.05, 0.15, -0.25, 0.1, -0.05, 0.3, 0.1;
  PointResponse<3> r, rp, rm;
  mat.evaluate(Kinematics::Finite, H, nullptr, nullptr, r, false);
  Matrix3d dpsi;
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Matrix3d Hp = H, Hm = H;
      Hp(i, j) += h, Hm(i, j) -= h;
      mat.evaluate(Kinematics::Finite, Hp, nullptr, nullptr, rp, false);
      mat.evaluate(Kinematics::Finite, Hm, nullptr, nullptr, rm, false);
      dpsi(i, j) = (rp.psi - rm.psi) / (2 * h);
    }
  EXPECT_LT(relDiff(r.P, dpsi), 1e-8);
}

// Requirement: the 2D material is the 3D one restricted to plane strain: same P (including P33)
// and the in-plane block of the 3D tangent. Tolerance 1e-14: identical arithmetic up to the
// ordering inside the eigen solver.
TEST(LinearElastic, PlaneStrainMatches3D) {
  auto m2 = material<2>();
  auto m3 = material<3>();
  Matrix3d H = Matrix3d::Zero();
  H.topLeftCorner<2, 2>() << 0.12, -0.3, 0.05, -0.2;
  for (Kinematics kin : {Kinematics::Small, Kinematics::Finite}) {
    PointResponse<2> r2;
    PointResponse<3> r3;
    m2.evaluate(kin, H, nullptr, nullptr, r2, true);
    m3.evaluate(kin, H, nullptr, nullptr, r3, true);
    EXPECT_LT(relDiff(r2.P, r3.P), 1e-14);
    Eigen::Matrix4d block;
    for (int i = 0; i < 2; ++i)
      for (int J = 0; J < 2; ++J)
        for (int k = 0; k < 2; ++k)
          for (int L = 0; L < 2; ++L) block(i * 2 + J, k * 2 + L) = r3.A(i * 3 + J, k * 3 + L);
    EXPECT_LT(relDiff(r2.A, block), 1e-14);
  }
}

// Requirement: objectivity. A rigid rotation F → R F leaves the invariants of τ unchanged and maps
// P → R P and A_iJkL → R_ia R_kb A_aJbL. Tolerance 1e-13 relative: a few 3x3 products and an
// eigen-decomposition of a rotated tensor, each at round-off.
template <int dim>
void checkObjectivity(const Matrix3d &R) {
  auto mat = material<dim>();
  Matrix3d H = Matrix3d::Zero();
  H.topLeftCorner<dim, dim>() = Matrix3d((Matrix3d() << 0.25, -0.1, 0.05, 0.2, -0.15, 0.1, 0.0, 0.12, 0.08).finished())
                                    .topLeftCorner<dim, dim>();
  PointResponse<dim> r, rr;
  mat.evaluate(Kinematics::Finite, H, nullptr, nullptr, r, true);
  const Matrix3d Hr = R * (Matrix3d::Identity() + H) - Matrix3d::Identity();
  mat.evaluate(Kinematics::Finite, Hr, nullptr, nullptr, rr, true);
  EXPECT_LT(relDiff(rr.P, R * r.P), 1e-13);
  const Matrix3d tau = kirchhoff(Kinematics::Finite, H, r.P), taur = kirchhoff(Kinematics::Finite, Hr, rr.P);
  EXPECT_NEAR(taur.trace(), tau.trace(), 1e-13 * tau.norm());
  EXPECT_NEAR(taur.squaredNorm(), tau.squaredNorm(), 1e-13 * tau.squaredNorm());
  EXPECT_NEAR(taur.determinant(), tau.determinant(), 1e-13 * std::pow(tau.norm(), 3));
  typename PointResponse<dim>::Tangent Arot = PointResponse<dim>::Tangent::Zero();
  for (int i = 0; i < dim; ++i)
    for (int J = 0; J < dim; ++J)
      for (int k = 0; k < dim; ++k)
        for (int L = 0; L < dim; ++L)
          for (int a = 0; a < dim; ++a)
            for (int b = 0; b < dim; ++b) Arot(i * dim + J, k * dim + L) += R(i, a) * R(k, b) * r.A(a * dim + J, b * dim + L);
  EXPECT_LT(relDiff(rr.A, Arot), 1e-13);
  EXPECT_NEAR(rr.psi, r.psi, 1e-13 * r.psi);
}
TEST(LinearElastic, Objectivity2D) { checkObjectivity<2>(rotation(Vector3d::UnitZ(), 1.1)); }
TEST(LinearElastic, Objectivity3D) { checkObjectivity<3>(rotation(Vector3d(0.3, -1.0, 2.0), 2.3)); }

// Requirement: at strains of 1e-6 the finite-strain response equals the small-strain one to
// relative order |H| (geometric terms are quadratic in H): tolerance 5e-6 on P, A and ψ.
TEST(LinearElastic, FiniteReducesToSmall) {
  auto mat = material<3>();
  Matrix3d H;
  H << 0.7, -0.3, 0.2, 0.4, -0.5, 0.1, -0.6, 0.3, 0.9;
  H *= 1e-6;
  PointResponse<3> rs, rf;
  mat.evaluate(Kinematics::Small, H, nullptr, nullptr, rs, true);
  mat.evaluate(Kinematics::Finite, H, nullptr, nullptr, rf, true);
  EXPECT_LT(relDiff(rf.P, rs.P), 5e-6);
  EXPECT_LT(relDiff(rf.A, rs.A), 5e-6);
  EXPECT_NEAR(rf.psi, rs.psi, 5e-6 * rs.psi);
}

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

// Requirement: an inverted element (det F <= 0) yields NaN stress rather than a plausible number.
TEST(LinearElastic, InvertedElementGivesNaN) {
  auto mat = material<3>();
  PointResponse<3> r;
  Matrix3d H = Matrix3d::Zero();
  H(0, 0) = -1.5;
  mat.evaluate(Kinematics::Finite, H, nullptr, nullptr, r, true);
  EXPECT_TRUE(std::isnan(r.P(0, 0)));
}
