// Unit tests of VonMises: closed-form uniaxial and shear responses with hardening at small and
// finite strain, return to the yield surface, plastic work, objectivity with history, plane strain
// and the small-strain limit.
#include "materials/VonMises.hh"

#include "materials/TensorFunctions.hh"

#include <cmath>
#include <iostream>

#include "PetscTestMain.hh"
#include "materials_support.hh"

using namespace compax;
using namespace compax::test;

namespace {

// Ductile metal-like parameters with the paper's hardening modulus; yield strain ≈ 1.4e-3.
constexpr double kE = 70000.0, kNu = 0.33, kRho = 2.7e-9, kSy = 100.0, kH = 500.0;
const double kG = kE / (2 * (1 + kNu));

template <int dim>
VonMises<dim> material(double sy = kSy, double h = kH) {
  return VonMises<dim>("ductile", kE, kNu, kRho, sy, h);
}

// Uniaxial stress, monotonic, in terms of the total axial (log) strain e: Kirchhoff axial stress,
// equivalent plastic strain and lateral (log) strain. σ = σy0 + H ε̄p, e = σ/E + ε̄p.
struct Uniaxial {
  double tau, ebar, lateral;
};
Uniaxial uniaxialClosedForm(double e) {
  const double s = e >= 0 ? 1.0 : -1.0;
  if (kE * std::abs(e) <= kSy) return {kE * e, 0.0, -kNu * e};
  const double tau = s * (kSy + kH * std::abs(e)) / (1 + kH / kE);
  const double ebar = std::abs(e) - std::abs(tau) / kE;
  return {tau, ebar, -kNu * tau / kE - 0.5 * s * ebar};
}

// Shear stress for monotonic (engineering) shear strain γ along a radial deviatoric path:
// √3 τ = σy0 + H ε̄p with ε̄p = γp/√3 and γ = τ/G + γp.
double shearClosedForm(double gamma) {
  if (std::sqrt(3.0) * kG * gamma <= kSy) return kG * gamma;
  return (kSy / std::sqrt(3.0) + kH * gamma / 3) / (1 + kH / (3 * kG));
}

double plasticWorkClosedForm(double ebar) { return kSy * ebar + 0.5 * kH * ebar * ebar; }

}  // namespace

// Requirement: small-strain uniaxial tension with hardening follows σ = (σy0 + Hε)/(1 + H/E) past
// yield, with ε̄p = ε − σ/E, lateral strain −νσ/E − ε̄p/2 and plastic work σy0 ε̄p + ½Hε̄p²; the
// Newton iteration for the lateral strains converges in a few iterations (consistent tangent).
// Tolerance 1e-10 relative: the radial return is exact on this radial path, the only error is the
// 1e-13 Newton residual and round-off.
TEST(VonMises, SmallStrainUniaxialWithHardening) {
  auto mat = material<3>();
  MaterialPoint<3> pt(mat, Kinematics::Small);
  Matrix3d H = Matrix3d::Zero();
  int maxIterations = 0;
  for (int n = 1; n <= 40; ++n) {
    const double e = 0.02 * n / 40;
    int it = 0;
    const auto r = uniaxialStep(pt, e, H, &it);
    maxIterations = std::max(maxIterations, it);
    const Uniaxial ref = uniaxialClosedForm(e);
    EXPECT_NEAR(r.P(0, 0), ref.tau, 1e-10 * std::abs(ref.tau));
    EXPECT_NEAR(mat.equivalentPlasticStrain(pt.hist.data()), ref.ebar, 1e-10 * e);
    EXPECT_NEAR(H(1, 1), ref.lateral, 1e-10 * e);
    EXPECT_NEAR(H(2, 2), ref.lateral, 1e-10 * e);
    EXPECT_NEAR(mat.dissipatedEnergy(pt.hist.data()), plasticWorkClosedForm(ref.ebar), 1e-10 * kSy * e);
    EXPECT_EQ(r.yielded, ref.ebar > 0);
  }
  EXPECT_LE(maxIterations, 6);
}

// Requirement: finite-strain uniaxial stress with hardening, in tension (λ up to 1.5) and compression
// (λ down to 0.6): Kirchhoff τ11 = (σy0 + H ln λ)/(1 + H/E), ε̄p = ln λ − τ/E, lateral log strain
// −ντ/E − ε̄p/2, P11 = τ11/λ. Principal axes are fixed, so the exponential map is exact on this
// path for any step size. Tolerance 1e-10 relative, as above.
TEST(VonMises, FiniteStrainUniaxialWithHardening) {
  for (double stretchEnd : {1.5, 0.6}) {
    auto mat = material<3>();
    MaterialPoint<3> pt(mat, Kinematics::Finite);
    Matrix3d H = Matrix3d::Zero();
    for (int n = 1; n <= 30; ++n) {
      const double stretch = 1 + (stretchEnd - 1) * n / 30;
      const double e = std::log(stretch);
      const auto r = uniaxialStep(pt, stretch - 1, H);
      const Uniaxial ref = uniaxialClosedForm(e);
      EXPECT_NEAR(r.P(0, 0) * stretch, ref.tau, 1e-10 * std::abs(ref.tau));
      EXPECT_NEAR(std::log(1 + H(1, 1)), ref.lateral, 1e-10 * std::abs(e));
      EXPECT_NEAR(std::log(1 + H(2, 2)), ref.lateral, 1e-10 * std::abs(e));
      EXPECT_NEAR(mat.equivalentPlasticStrain(pt.hist.data()), ref.ebar, 1e-10 * std::abs(e));
      EXPECT_NEAR(mat.dissipatedEnergy(pt.hist.data()), plasticWorkClosedForm(ref.ebar), 1e-10 * kSy * std::abs(e));
    }
  }
}

// Requirement: small-strain simple shear H = γ e1⊗e2 gives σ12 = τ(γ) of the closed form
// τ = (σy0/√3 + Hγ/3)/(1 + H/(3G)) after yield, zero normal stresses, ε̄p = (γ − τ/G)/√3.
// Checked in 2D and 3D. Tolerance 1e-10 relative (radial path, exact return).
template <int dim>
void checkSmallShear() {
  auto mat = material<dim>();
  MaterialPoint<dim> pt(mat, Kinematics::Small);
  for (int n = 1; n <= 20; ++n) {
    const double g = 0.03 * n / 20;
    Matrix3d H = Matrix3d::Zero();
    H(0, 1) = g;
    const auto r = pt.step(H);
    const double tau = shearClosedForm(g);
    EXPECT_NEAR(r.P(0, 1), tau, 1e-10 * tau);
    EXPECT_LT(r.P.diagonal().norm(), 1e-10 * tau);
    EXPECT_NEAR(mat.equivalentPlasticStrain(pt.hist.data()), (g - tau / kG) / std::sqrt(3.0), 1e-10 * g);
  }
}
TEST(VonMises, SmallStrainSimpleShear2D) { checkSmallShear<2>(); }
TEST(VonMises, SmallStrainSimpleShear3D) { checkSmallShear<3>(); }

// Requirement: finite-strain pure shear F = diag(e^β, e^−β, 1) (fixed principal axes, radial in log
// space) gives τ = τs diag(1, −1, 0) with τs = shear closed form at engineering log shear 2β,
// isochoric (J = 1, so Cauchy = Kirchhoff). Checked in 2D and 3D up to β = 0.4. Tolerance 1e-10.
template <int dim>
void checkFinitePureShear() {
  auto mat = material<dim>();
  MaterialPoint<dim> pt(mat, Kinematics::Finite);
  for (int n = 1; n <= 20; ++n) {
    const double beta = 0.4 * n / 20;
    Matrix3d H = Matrix3d::Zero();
    H(0, 0) = std::expm1(beta);
    H(1, 1) = std::expm1(-beta);
    const auto r = pt.step(H);
    const double ts = shearClosedForm(2 * beta);
    const Matrix3d tau = kirchhoff(Kinematics::Finite, H, r.P);
    const Matrix3d expected = Vector3d(ts, -ts, 0).asDiagonal();
    EXPECT_LT((tau - expected).norm(), 1e-10 * ts);
    EXPECT_NEAR(mat.equivalentPlasticStrain(pt.hist.data()), (2 * beta - ts / kG) / std::sqrt(3.0), 1e-10 * beta);
  }
}
TEST(VonMises, FinitePureShear2D) { checkFinitePureShear<2>(); }
TEST(VonMises, FinitePureShear3D) { checkFinitePureShear<3>(); }

// Requirement: one finite-strain simple-shear step from the virgin state (γ = 0.5) returns the
// exact algorithmic answer: trial log strain β(n1⊗n1 − n2⊗n2) with β = asinh(γ/2) and
// tan 2θ = 2/γ, radially returned: τs = (q_trial − 3GΔγ)/√3, τ12 = 2τs/√(4+γ²),
// τ11 = −τ22 = γτs/√(4+γ²). (A single step is not the physical path response, whose principal axes
// rotate; this pins down the exponential-map algorithm itself.) Tolerance 1e-12 relative.
TEST(VonMises, FiniteSimpleShearSingleStep) {
  auto mat = material<3>();
  MaterialPoint<3> pt(mat, Kinematics::Finite);
  const double g = 0.5, beta = std::asinh(g / 2), root = std::sqrt(4 + g * g);
  Matrix3d H = Matrix3d::Zero();
  H(0, 1) = g;
  const auto r = pt.step(H);
  const double qTrial = 2 * std::sqrt(3.0) * kG * beta;
  const double dgamma = (qTrial - kSy) / (3 * kG + kH);
  const double ts = (qTrial - 3 * kG * dgamma) / std::sqrt(3.0);
  const Matrix3d tau = kirchhoff(Kinematics::Finite, H, r.P);
  Matrix3d expected = Matrix3d::Zero();
  expected(0, 1) = expected(1, 0) = 2 * ts / root;
  expected(0, 0) = g * ts / root;
  expected(1, 1) = -expected(0, 0);
  EXPECT_TRUE(r.yielded);
  EXPECT_LT((tau - expected).norm(), 1e-12 * ts);
  EXPECT_NEAR(mat.equivalentPlasticStrain(pt.hist.data()), dgamma, 1e-12 * dgamma);
}

// Requirement: after every plastic step the returned stress lies on the yield surface,
// q(τ) = σy(ε̄p_{n+1}), to 1e-10 relative, for proportional, non-proportional and cyclic strain
// paths, small and finite strain, 2D and 3D. (The return is closed form, so the actual error is
// round-off, ~1e-15.)
template <int dim>
double worstYieldSurfaceError(Kinematics kin) {
  auto mat = material<dim>();
  Matrix3d dirs[3];
  dirs[0] << 1.0, 0.0, 0.0, 0.0, -0.5, 0.0, 0.0, 0.0, -0.5;
  dirs[1] << 0.2, 0.8, -0.3, 0.1, -0.4, 0.5, 0.6, -0.2, 0.3;
  dirs[2] << -0.5, -0.3, 0.4, 0.7, 0.9, -0.1, 0.2, 0.3, -0.6;
  double worst = 0.0;
  int plasticSteps = 0;
  for (int path = 0; path < 3; ++path) {
    MaterialPoint<dim> pt(mat, kin);
    for (int n = 1; n <= 60; ++n) {
      const double t = n / 60.0;
      Matrix3d H;
      if (path == 0)  // proportional
        H = 0.05 * t * dirs[1];
      else if (path == 1)  // non-proportional: rotating strain direction
        H = 0.04 * (std::cos(3 * t) * dirs[0] + std::sin(3 * t) * dirs[1]) * t;
      else  // cyclic along one direction, then another
        H = 0.02 * std::sin(2 * M_PI * t) * dirs[2] + 0.01 * t * dirs[0];
      const auto r = pt.step(inPlane<dim>(H));
      if (!r.yielded) continue;
      ++plasticSteps;
      const double sy = mat.yieldStress(mat.equivalentPlasticStrain(pt.hist.data()));
      const double q = vonMisesStress(kirchhoff(kin, inPlane<dim>(H), r.P));
      worst = std::max(worst, std::abs(q - sy) / sy);
    }
  }
  EXPECT_GT(plasticSteps, 100);
  return worst;
}
TEST(VonMises, ReturnLiesOnYieldSurface) {
  double worst = 0.0;
  for (Kinematics kin : {Kinematics::Small, Kinematics::Finite}) {
    worst = std::max(worst, worstYieldSurfaceError<2>(kin));
    worst = std::max(worst, worstYieldSurfaceError<3>(kin));
  }
  std::cout << "[ measured ] worst |q - sigma_y|/sigma_y after plastic steps: " << worst << "\n";
  EXPECT_LT(worst, 1e-10);
}

// Requirement: elastic unloading from a plastic state is elastic (yielded = false, ε̄p frozen, slope
// E), and re-evaluating a just-returned state with its committed history is not a new plastic step.
// Tolerance 1e-10 relative (linear elastic response on top of the committed state).
TEST(VonMises, UnloadingIsElastic) {
  auto mat = material<3>();
  MaterialPoint<3> pt(mat, Kinematics::Small);
  Matrix3d H = Matrix3d::Zero();
  const auto loaded = uniaxialStep(pt, 0.01, H);
  const double ebar = mat.equivalentPlasticStrain(pt.hist.data());
  ASSERT_GT(ebar, 0.0);
  const auto again = pt.evaluate(H);
  EXPECT_FALSE(again.yielded);
  EXPECT_LT(relDiff(again.P, loaded.P), 1e-14);
  const auto unloaded = uniaxialStep(pt, 0.01 - 1e-3, H);
  EXPECT_FALSE(unloaded.yielded);
  EXPECT_EQ(mat.equivalentPlasticStrain(pt.hist.data()), ebar);
  EXPECT_NEAR(loaded.P(0, 0) - unloaded.P(0, 0), kE * 1e-3, 1e-10 * kE * 1e-3);
}

// Requirement: objectivity with history. Driving one point with F_n and another with R_n F_n (a
// different rigid rotation every step) gives identical history (Cp⁻¹ and ε̄p are referential),
// P → R_n P, unchanged τ invariants and ψ. 2D (rotations about z) and 3D. Tolerance 1e-12
// relative: round-off accumulated over 20 steps of spectral decompositions.
template <int dim>
void checkObjectivityWithHistory() {
  auto mat = material<dim>();
  MaterialPoint<dim> a(mat, Kinematics::Finite), b(mat, Kinematics::Finite);
  Matrix3d dir;
  dir << 0.3, 0.5, -0.2, -0.1, -0.4, 0.3, 0.2, 0.1, 0.2;
  for (int n = 1; n <= 20; ++n) {
    const double t = n / 20.0;
    const Matrix3d H = inPlane<dim>(0.3 * t * dir + 0.05 * std::sin(5 * t) * dir.transpose());
    const Matrix3d R = dim == 2 ? rotation(Vector3d::UnitZ(), 0.7 * n) : rotation(Vector3d(1, n, -2), 0.7 * n);
    const Matrix3d Hr = R * (Matrix3d::Identity() + H) - Matrix3d::Identity();
    const auto ra = a.step(H);
    const auto rb = b.step(Hr);
    EXPECT_LT(relDiff(rb.P, R * ra.P), 1e-12);
    const Matrix3d ta = kirchhoff(Kinematics::Finite, H, ra.P), tb = kirchhoff(Kinematics::Finite, Hr, rb.P);
    EXPECT_NEAR(tb.trace(), ta.trace(), 1e-12 * ta.norm());
    EXPECT_NEAR(tb.norm(), ta.norm(), 1e-12 * ta.norm());
    EXPECT_NEAR(tb.determinant(), ta.determinant(), 1e-12 * std::pow(ta.norm(), 3));
    EXPECT_NEAR(rb.psi, ra.psi, 1e-12 * ra.psi);
    EXPECT_EQ(ra.yielded, rb.yielded);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(b.hist[i], a.hist[i], 1e-12 * (1 + std::abs(a.hist[i]))) << i;
  }
  EXPECT_GT(mat.equivalentPlasticStrain(a.hist.data()), 0.05);
}
TEST(VonMises, ObjectivityWithHistory2D) { checkObjectivityWithHistory<2>(); }
TEST(VonMises, ObjectivityWithHistory3D) { checkObjectivityWithHistory<3>(); }

// Requirement: at strains of 1e-6 the finite-strain model reduces to small-strain radial return,
// elastic and plastic (a yield stress of 0.002 MPa puts the yield strain at 3e-8), over several
// steps with history: P, A, ε̄p and the plastic tensor (Cp⁻¹ − I ≈ −2 εp) agree to relative order
// |H| (the neglected geometric terms are quadratic in H). Tolerance 3 |H|.
TEST(VonMises, FiniteReducesToSmall) {
  auto mat = material<3>(0.002, kH);
  MaterialPoint<3> small(mat, Kinematics::Small), finite(mat, Kinematics::Finite);
  Matrix3d dir;
  dir << 0.7, -0.3, 0.2, 0.4, -0.5, 0.1, -0.6, 0.3, 0.9;
  dir /= dir.norm();
  Matrix3d turn;
  turn << -0.2, 0.5, 0.1, 0.3, 0.4, -0.6, 0.2, 0.0, -0.3;
  turn /= turn.norm();
  double worst = 0.0;
  for (int n = 1; n <= 5; ++n) {
    // Growing magnitude with a turning direction: non-proportional, yet plastic at every step.
    const Matrix3d H = 2e-7 * (n * dir + 0.1 * (n - 1) * (n - 1) * turn);
    const auto rs = small.step(H);
    const auto rf = finite.step(H);
    EXPECT_TRUE(rs.yielded);
    EXPECT_TRUE(rf.yielded);
    const double es = mat.equivalentPlasticStrain(small.hist.data());
    const double diffs[] = {relDiff(rf.P, rs.P), relDiff(rf.A, rs.A),
                            std::abs(mat.equivalentPlasticStrain(finite.hist.data()) - es) / es,
                            relDiff(-0.5 * unpackSymmetric(finite.hist.data()), unpackSymmetric(small.hist.data()))};
    for (double d : diffs) {
      EXPECT_LT(d, 3 * H.norm());
      worst = std::max(worst, d / H.norm());
    }
  }
  std::cout << "[ measured ] finite vs small at 1e-6 strain, worst relative difference / |H|: " << worst << "\n";
}

// Requirement: the plastic work accumulates ∫σy dε̄p (= σy0 ε̄p + ½Hε̄p² since ε̄p only grows), and
// with ψ closes the energy balance: the external work ∫P:dH along a non-proportional finite-strain
// path equals ψ + w_p up to the O(Δt) error of backward-Euler stepping. Checked by halving the
// step: the mismatch must shrink at least like first order (ratio > 1.8) and be below 1e-5 of the
// total work at 4000 steps
// (measured 1.3e-6). Also: det Cp⁻¹ stays 1 and w_p matches its closed form after all steps.
TEST(VonMises, PlasticWorkClosesEnergyBalance) {
  auto mat = material<3>();
  Matrix3d d1, d2;
  d1 << 0.2, 0.1, 0.0, 0.0, -0.1, 0.05, 0.0, 0.0, -0.1;
  d2 << -0.1, 0.0, 0.2, 0.15, 0.1, 0.0, -0.05, 0.0, 0.0;
  const auto mismatch = [&](int steps, double &total) {
    MaterialPoint<3> pt(mat, Kinematics::Finite);
    Matrix3d Hold = Matrix3d::Zero(), Pold = Matrix3d::Zero();
    double work = 0.0;
    PointResponse<3> r;
    for (int n = 1; n <= steps; ++n) {
      const double t = double(n) / steps;
      const Matrix3d H = t * d1 + std::sin(M_PI * t) * d2;
      r = pt.step(H);
      work += 0.5 * (r.P + Pold).cwiseProduct(H - Hold).sum();
      Hold = H, Pold = r.P;
    }
    const double ebar = mat.equivalentPlasticStrain(pt.hist.data());
    EXPECT_NEAR(mat.dissipatedEnergy(pt.hist.data()), plasticWorkClosedForm(ebar), 1e-12 * plasticWorkClosedForm(ebar));
    // Plastic flow is isochoric and the exponential map preserves det Cp⁻¹ = 1 exactly, so after
    // thousands of steps only round-off drift (~1e-13) may remain.
    EXPECT_NEAR((Matrix3d::Identity() + unpackSymmetric(pt.hist.data())).determinant(), 1.0, 1e-11);
    total = work;
    return std::abs(work - r.psi - mat.dissipatedEnergy(pt.hist.data()));
  };
  double total = 0.0;
  const double coarse = mismatch(2000, total), fine = mismatch(4000, total);
  std::cout << "[ measured ] energy balance mismatch / total work: " << coarse / total << " (2000 steps), "
            << fine / total << " (4000 steps)\n";
  EXPECT_GT(coarse / fine, 1.8);
  EXPECT_LT(fine / total, 1e-5);
}

// Requirement: the 2D material is the 3D one restricted to plane strain, including the history
// it builds over a plastic path (P33 ≠ 0 is returned). Tolerance 1e-12 relative.
TEST(VonMises, PlaneStrainMatches3D) {
  auto m2 = material<2>();
  auto m3 = material<3>();
  for (Kinematics kin : {Kinematics::Small, Kinematics::Finite}) {
    MaterialPoint<2> p2(m2, kin);
    MaterialPoint<3> p3(m3, kin);
    for (int n = 1; n <= 10; ++n) {
      Matrix3d H = Matrix3d::Zero();
      H.topLeftCorner<2, 2>() << 0.01 * n, 0.004 * n * n, -0.003 * n, -0.005 * n;
      const auto r2 = p2.step(H);
      const auto r3 = p3.step(H);
      EXPECT_LT(relDiff(r2.P, r3.P), 1e-12);
      EXPECT_GT(std::abs(r2.P(2, 2)), 1.0);
      for (int i = 0; i < 8; ++i) EXPECT_NEAR(p2.hist[i], p3.hist[i], 1e-12 * (1 + std::abs(p3.hist[i])));
    }
  }
}

// Requirement: an inverted element (det F <= 0) yields NaN stress and leaves the history unchanged.
TEST(VonMises, InvertedElementGivesNaNAndKeepsHistory) {
  auto mat = material<3>();
  MaterialPoint<3> pt(mat, Kinematics::Finite);
  Matrix3d H = Matrix3d::Zero();
  uniaxialStep(pt, 0.1, H);
  const std::vector<double> committed = pt.hist;
  H(0, 0) = -1.2;
  const auto r = pt.evaluate(H);
  EXPECT_TRUE(std::isnan(r.P(0, 0)));
  EXPECT_EQ(pt.trial, committed);
}
