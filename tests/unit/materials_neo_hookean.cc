// Unit tests of NeoHookean against closed forms: uniaxial strain, rotated, and hydrostatic
// compression; uniaxial stress with the lateral stretch solved; simple shear; small kinematics as
// linear elasticity; the tangent in strong compression and dilation. The properties every elastic
// model must have (stress free at F = I, P = ∂ψ/∂F, objectivity with a symmetric Cauchy stress,
// plane strain, the small-strain limit, the tangent against finite differences in the generic
// states) are checked for it with the other registered models in materials_hyperelastic.cc and
// materials_tangent.cc; the first test here makes sure it is among them.
#include "materials/NeoHookean.hh"

#include <algorithm>
#include <cmath>

#include "PetscTestMain.hh"
#include "materials_support.hh"

using namespace compax;
using namespace compax::test;

namespace {

constexpr double kE = 300.0, kNu = 0.4, kRho = 1.2e-9;
const double kMu = kE / (2 * (1 + kNu)), kLambda = kE * kNu / ((1 + kNu) * (1 - 2 * kNu));

template <int dim>
const NeoHookean<dim> &polymer() {
  static const NeoHookean<dim> mat("polymer", kE, kNu, kRho);
  return mat;
}

// ψ for principal stretches (s1, s2, s3).
double energy(double s1, double s2, double s3) {
  const double lnJ = std::log(s1 * s2 * s3);
  return 0.5 * kMu * (s1 * s1 + s2 * s2 + s3 * s3 - 3) - kMu * lnJ + 0.5 * kLambda * lnJ * lnJ;
}

// Principal Kirchhoff stress along a stretch s when ln J = lnJ: μ (s² − 1) + λ ln J.
double principalTau(double s, double lnJ) { return kMu * (s * s - 1) + kLambda * lnJ; }

}  // namespace

// Requirement: neo_hookean is a registered model without history, so that the generic elastic
// and tangent tests run over it.
TEST(NeoHookean, IsRegisteredAsElasticModel) {
  const auto models = knownMaterialModels();
  EXPECT_NE(std::find(models.begin(), models.end(), "neo_hookean"), models.end());
  for (const auto &mat : representativeMaterials<3>())
    if (mat->model() == "neo_hookean") EXPECT_EQ(mat->historySize(), 0);
}

// Requirement: uniaxial strain F = diag(s, 1, 1) gives P11 = μ (s − 1/s) + λ ln(s)/s,
// P22 = P33 = λ ln s, no shear, ψ = μ/2 (s² − 1) − μ ln s + λ/2 ln² s, in 3D and in plane strain,
// in tension and in strong compression; the same stretch after a rotation R gives the Kirchhoff
// stress R τ Rᵀ, symmetric, and the same ψ. Tolerance 1e-13 relative to λ + 2μ: closed forms
// evaluated at round-off.
template <int dim>
void checkUniaxialStrain(const Matrix3d &R) {
  const NeoHookean<dim> &mat = polymer<dim>();
  const double scale = kLambda + 2 * kMu;
  for (double s : {1.3, 0.7, 0.3}) {
    Matrix3d H = Matrix3d::Zero();
    H(0, 0) = s - 1;
    PointResponse<dim> r;
    mat.evaluate(Kinematics::Finite, H, nullptr, nullptr, r, false);
    Matrix3d expected = Matrix3d::Zero();
    expected(0, 0) = kMu * (s - 1 / s) + kLambda * std::log(s) / s;
    expected(1, 1) = expected(2, 2) = kLambda * std::log(s);
    EXPECT_LT((r.P - expected).norm(), 1e-13 * scale) << "s = " << s;
    EXPECT_NEAR(r.psi, energy(s, 1, 1), 1e-13 * scale) << "s = " << s;

    const Matrix3d Hr = inPlane<dim>(R * (Matrix3d::Identity() + H) - Matrix3d::Identity());
    mat.evaluate(Kinematics::Finite, Hr, nullptr, nullptr, r, false);
    const Matrix3d tau = kirchhoff(Kinematics::Finite, Hr, r.P);
    const Matrix3d tau0 = Vector3d(principalTau(s, std::log(s)), principalTau(1, std::log(s)),
                                   principalTau(1, std::log(s))).asDiagonal();
    EXPECT_LT((tau - R * tau0 * R.transpose()).norm(), 1e-13 * scale) << "rotated, s = " << s;
    EXPECT_LT((tau - tau.transpose()).norm(), 1e-13 * scale) << "rotated, s = " << s;
    EXPECT_NEAR(r.psi, energy(s, 1, 1), 1e-13 * scale) << "rotated, s = " << s;
  }
}
TEST(NeoHookean, UniaxialStrain2D) { checkUniaxialStrain<2>(rotation(Vector3d::UnitZ(), 0.7)); }
TEST(NeoHookean, UniaxialStrain3D) { checkUniaxialStrain<3>(rotation(Vector3d(1.0, 2.0, -0.5), 1.9)); }

// Requirement: hydrostatic compression F = s I gives P = (μ (s − 1/s) + 3λ ln(s)/s) I and
// ψ = 3μ/2 (s² − 1) − 3μ ln s + 9λ/2 ln² s, which increases all the way as the volume goes to
// zero (where it is unbounded). Tolerance 1e-13 relative: closed forms at round-off.
TEST(NeoHookean, HydrostaticCompression) {
  const NeoHookean<3> &mat = polymer<3>();
  double psiBefore = 0.0;
  for (double s : {0.9, 0.5, 0.1, 0.01}) {
    PointResponse<3> r;
    mat.evaluate(Kinematics::Finite, (s - 1) * Matrix3d::Identity(), nullptr, nullptr, r, false);
    const double p = kMu * (s - 1 / s) + 3 * kLambda * std::log(s) / s;
    EXPECT_LT((r.P - p * Matrix3d::Identity()).norm(), 1e-13 * std::abs(p)) << "s = " << s;
    EXPECT_NEAR(r.psi, energy(s, s, s), 1e-13 * r.psi) << "s = " << s;
    EXPECT_GT(r.psi, psiBefore) << "s = " << s;
    psiBefore = r.psi;
  }
}

// The lateral stretch t of uniaxial stress at axial stretch s, where the lateral principal
// Kirchhoff stress μ (t² − 1) + λ ln(s t^m) vanishes (m = 2 lateral directions in 3D, 1 in plane
// strain). The residual increases with t, so bisection finds it independently of the material.
double lateralStretch(double s, int m) {
  double lo = 1e-3, hi = 10.0;
  for (int it = 0; it < 200; ++it) {
    const double t = 0.5 * (lo + hi);
    if (principalTau(t, std::log(s) + m * std::log(t)) > 0)
      hi = t;
    else
      lo = t;
  }
  return 0.5 * (lo + hi);
}

// Requirement: uniaxial stress (in 2D, uniaxial in-plane stress in plane strain) reaches the
// lateral stretch of the closed-form condition and P11 = μ (s − 1/s) + λ ln(J)/s, with
// J = s t^m; the material's own tangent drives the Newton iteration for the lateral strains to a
// 1e-13 residual in at most 6 iterations (quadratic convergence). Tolerance 1e-11: the Newton
// residual relative to the lateral stiffness.
template <int dim>
void checkUniaxialStress() {
  const NeoHookean<dim> &mat = polymer<dim>();
  constexpr int m = dim - 1;
  for (double s : {1.3, 0.7, 0.4}) {
    MaterialPoint<dim> pt(mat, Kinematics::Finite);
    Matrix3d H = Matrix3d::Zero();
    int iterations = 0;
    const auto r = uniaxialStep(pt, s - 1, H, &iterations);
    const double t = lateralStretch(s, m), lnJ = std::log(s) + m * std::log(t);
    EXPECT_LE(iterations, 6) << "s = " << s;
    for (int a = 1; a <= m; ++a) EXPECT_NEAR(1 + H(a, a), t, 1e-11) << "s = " << s;
    const double P11 = kMu * (s - 1 / s) + kLambda * lnJ / s;
    EXPECT_NEAR(r.P(0, 0), P11, 1e-11 * std::abs(P11)) << "s = " << s;
    if (dim == 2) EXPECT_NEAR(r.P(2, 2), kLambda * lnJ, 1e-11 * std::abs(P11)) << "s = " << s;
  }
}
TEST(NeoHookean, UniaxialStress2D) { checkUniaxialStress<2>(); }
TEST(NeoHookean, UniaxialStress3D) { checkUniaxialStress<3>(); }

// Requirement: simple shear F = I + γ e1⊗e2 is isochoric (J = 1), and τ = μ (b − I): τ12 = μγ,
// τ11 = μγ² (the normal stress difference of rubber), τ22 = τ33 = 0, ψ = μγ²/2. Checked in 2D and
// 3D at γ = 0.8. Tolerance 1e-13 relative to μ.
template <int dim>
void checkSimpleShear() {
  const NeoHookean<dim> &mat = polymer<dim>();
  const double g = 0.8;
  Matrix3d H = Matrix3d::Zero();
  H(0, 1) = g;
  PointResponse<dim> r;
  mat.evaluate(Kinematics::Finite, H, nullptr, nullptr, r, false);
  Matrix3d expected = Matrix3d::Zero();
  expected(0, 1) = expected(1, 0) = kMu * g;
  expected(0, 0) = kMu * g * g;
  EXPECT_LT((kirchhoff(Kinematics::Finite, H, r.P) - expected).norm(), 1e-13 * kMu);
  EXPECT_NEAR(r.psi, 0.5 * kMu * g * g, 1e-13 * kMu);
}
TEST(NeoHookean, SimpleShear2D) { checkSimpleShear<2>(); }
TEST(NeoHookean, SimpleShear3D) { checkSimpleShear<3>(); }

// Requirement: with small kinematics the model is linear elasticity with the same E and ν: stress,
// tangent and energy equal LinearElastic's exactly, in 2D and 3D.
template <int dim>
void checkSmallIsLinear() {
  const NeoHookean<dim> &mat = polymer<dim>();
  const LinearElastic<dim> linear("linear", kE, kNu, kRho);
  Matrix3d H;
  H << 2e-3, -1e-3, 5e-4, 7e-4, -3e-3, 1e-3, -2e-4, 6e-4, 1.5e-3;
  H = inPlane<dim>(H);
  PointResponse<dim> a, b;
  mat.evaluate(Kinematics::Small, H, nullptr, nullptr, a, true);
  linear.evaluate(Kinematics::Small, H, nullptr, nullptr, b, true);
  EXPECT_EQ((a.P - b.P).norm(), 0.0);
  EXPECT_EQ((a.A - b.A).norm(), 0.0);
  EXPECT_EQ(a.psi, b.psi);
}
TEST(NeoHookean, SmallKinematicsIsLinearElasticity2D) { checkSmallIsLinear<2>(); }
TEST(NeoHookean, SmallKinematicsIsLinearElasticity3D) { checkSmallIsLinear<3>(); }

// Requirement: the tangent matches central differences of P where the λ ln J terms dominate it,
// in strong compression (J ≈ 0.08 in 3D, 0.15 in plane strain) and strong dilation (J ≈ 2.6 and
// 2.1), in 2D and 3D. Tolerance 1e-6 as in materials_tangent.cc: step 1e-7 against the smallest
// stretch, 0.35, on which P bends gives truncation ~1e-13, and round-off ~1e-16 |P|/h is ~1e-9 |A|.
template <int dim>
void checkExtremeTangent() {
  const NeoHookean<dim> &mat = polymer<dim>();
  Matrix3d shear;
  shear << 0, 0.1, -0.05, 0.08, 0, 0.06, 0.03, -0.07, 0;
  for (const Vector3d &stretch : {Vector3d(0.35, 0.45, 0.5), Vector3d(1.6, 1.3, 1.25)}) {
    const Matrix3d H = inPlane<dim>(Matrix3d(stretch.asDiagonal()) - Matrix3d::Identity() + shear);
    PointResponse<dim> r;
    mat.evaluate(Kinematics::Finite, H, nullptr, nullptr, r, true);
    EXPECT_LT(relDiff(r.A, fdTangent(mat, Kinematics::Finite, H, nullptr, 1e-7)), 1e-6) << stretch.transpose();
  }
}
TEST(NeoHookean, TangentInStrongCompressionAndDilation2D) { checkExtremeTangent<2>(); }
TEST(NeoHookean, TangentInStrongCompressionAndDilation3D) { checkExtremeTangent<3>(); }
