// Unit tests of the spectral tensor helpers: log/exp of symmetric tensors and their Daleckii–Krein
// derivatives, with emphasis on repeated and nearly repeated eigenvalues.
#include "materials/TensorFunctions.hh"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "PetscTestMain.hh"
#include "materials_support.hh"

using namespace compax;
using compax::test::relDiff;
using compax::test::rotation;

namespace {

Eigen::Matrix3d rotated(const Eigen::Vector3d &lambda, const Eigen::Matrix3d &R) {
  return R * lambda.asDiagonal() * R.transpose();
}

const Eigen::Matrix3d kR = rotation(Eigen::Vector3d(1.0, -2.0, 0.7), 0.9);

// Symmetric test increment with no special structure.
Eigen::Matrix3d testIncrement() {
  Eigen::Matrix3d dX;
  dX << 0.3, -0.7, 0.2, -0.7, 1.1, 0.5, 0.2, 0.5, -0.4;
  return dX;
}

}  // namespace

// Requirement: log/exp agree with the scalar functions on the eigenvalues of a rotated diagonal
// tensor. Tolerance 1e-14: a handful of rotations of O(1) numbers, each rounding at 1e-16.
TEST(TensorFunctions, LogExpMatchScalarFunctions) {
  const Eigen::Vector3d lam(0.5, 1.3, 2.9);
  const Eigen::Matrix3d X = rotated(lam, kR);
  const Eigen::Vector3d logLam(std::log(lam(0)), std::log(lam(1)), std::log(lam(2)));
  EXPECT_LT(relDiff(logSym(X), rotated(logLam, kR)), 1e-14);
  const Eigen::Vector3d expLam(std::exp(lam(0)), std::exp(lam(1)), std::exp(lam(2)));
  EXPECT_LT(relDiff(expSym(X), rotated(expLam, kR)), 1e-14);
  EXPECT_LT(relDiff(expSym(logSym(X)), X), 1e-14);
}

// Requirement: log1p/expm1 keep full relative accuracy for tiny arguments, where forming I + X
// first would lose digits. Tolerance 1e-13 relative on a tensor of size 1e-10 (a naive log of
// I + X would be off by ~1e-6 relative).
TEST(TensorFunctions, ShiftedVariantsAccurateNearIdentity) {
  const Eigen::Vector3d mu(1e-10, -3e-11, 2e-10);
  const Eigen::Matrix3d Xm1 = rotated(mu, kR);
  const Eigen::Vector3d ref(std::log1p(mu(0)), std::log1p(mu(1)), std::log1p(mu(2)));
  EXPECT_LT(relDiff(log1pSym(Xm1), rotated(ref, kR)), 1e-13);
  const Eigen::Vector3d refE(std::expm1(mu(0)), std::expm1(mu(1)), std::expm1(mu(2)));
  EXPECT_LT(relDiff(expm1Sym(Xm1), rotated(refE, kR)), 1e-13);
}

// Requirement: the divided differences equal f' at a == b and stay accurate for nearly equal
// arguments (where the naive quotient loses all digits). References: for separations >= 1e-3 the
// quotient in long double (error ~1e-19/d <= 1e-16, tolerance 1e-14); for separations <= 1e-6 the
// derivative at the midpoint (Taylor remainder f'''d²/24 below 1e-12 relative, tolerance 1e-12).
TEST(TensorFunctions, DividedDifferencesAcrossCoincidence) {
  for (double a : {-0.4, 0.0, 0.3, 2.0}) {
    EXPECT_NEAR(log1pDividedDifference(a, a), 1.0 / (1.0 + a), 1e-15 / (1.0 + a));
    EXPECT_NEAR(expDividedDifference(a, a), std::exp(a), 1e-15 * std::exp(a));
    for (double d : {1e-14, 1e-9, 1e-6, 1e-3, 1e-1}) {
      const double b = a + d;
      double refLog, refExp, tol;
      if (d >= 1e-3) {
        const long double la = a, lb = b;
        refLog = (double)((log1pl(lb) - log1pl(la)) / (lb - la));
        refExp = (double)((expl(lb) - expl(la)) / (lb - la));
        tol = 1e-14;
      } else {
        const double m = 0.5 * (a + b);
        refLog = 1.0 / (1.0 + m);
        refExp = std::exp(m);
        tol = 1e-12;
      }
      EXPECT_NEAR(log1pDividedDifference(b, a), refLog, tol * std::abs(refLog)) << a << " " << d;
      EXPECT_NEAR(expDividedDifference(b, a), refExp, tol * std::abs(refExp)) << a << " " << d;
      EXPECT_EQ(log1pDividedDifference(b, a), log1pDividedDifference(a, b));
    }
  }
}

// Requirement: the Daleckii–Krein derivative equals a central finite difference of the function, for
// distinct, two-equal, all-equal and nearly equal eigenvalues. Tolerance 1e-8: FD step 1e-5 on O(1)
// eigenvalues gives truncation ~1e-10 and round-off ~1e-11.
TEST(TensorFunctions, DerivativeMatchesFiniteDifference) {
  const Eigen::Matrix3d dX = testIncrement();
  const double h = 1e-5;
  const Eigen::Vector3d spectra[] = {{0.6, 1.4, 2.1}, {0.7, 0.7, 1.8}, {1.3, 1.3, 1.3},
                                     {1.0, 1.0 + 1e-9, 1.2}, {1.0, 1.0, 1.0}};
  for (const Eigen::Vector3d &lam : spectra) {
    const Eigen::Matrix3d X = rotated(lam, kR);
    const Eigen::Matrix3d Xm1 = X - Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d fdLog = (logSym(X + h * dX) - logSym(X - h * dX)) / (2 * h);
    const Eigen::Matrix3d dLog = log1pSymDerivative(spectralDecomposition(Xm1)).apply(dX);
    EXPECT_LT(relDiff(dLog, fdLog), 1e-8) << lam.transpose();
    const Eigen::Matrix3d fdExp = (expSym(X + h * dX) - expSym(X - h * dX)) / (2 * h);
    const Eigen::Matrix3d dExp = expSymDerivative(spectralDecomposition(X)).apply(dX);
    EXPECT_LT(relDiff(dExp, fdExp), 1e-8) << lam.transpose();
  }
}

// Requirement: at X = I (all eigenvalues equal, the undeformed state) D ln[dX] = dX and
// D exp[dX] = e dX exactly, whatever eigenvectors the solver picks. Tolerance: round-off of two
// orthogonal rotations, 1e-15.
TEST(TensorFunctions, DerivativeExactAtIdentity) {
  const Eigen::Matrix3d dX = testIncrement();
  const SpectralDerivative dl = log1pSymDerivative(spectralDecomposition(Eigen::Matrix3d::Zero()));
  EXPECT_LT(relDiff(dl.apply(dX), dX), 1e-15);
  const SpectralDerivative de = expSymDerivative(spectralDecomposition(Eigen::Matrix3d::Zero()));
  EXPECT_LT(relDiff(de.apply(dX), dX), 1e-15);
  const Eigen::Matrix3d X = 0.4 * Eigen::Matrix3d::Identity();
  EXPECT_LT(relDiff(expSymDerivative(spectralDecomposition(X)).apply(dX), std::exp(0.4) * dX), 1e-15);
}

// Requirement: the derivative of ln is the inverse of the derivative of exp (chain rule through
// exp(ln X) = X). Tolerance 1e-13: products of O(1) operators.
TEST(TensorFunctions, LogAndExpDerivativesAreInverse) {
  const Eigen::Matrix3d X = rotated(Eigen::Vector3d(0.5, 0.5 + 1e-7, 3.0), kR);
  const Eigen::Matrix3d L = logSym(X);
  const SpectralDerivative dl = log1pSymDerivative(spectralDecomposition(X - Eigen::Matrix3d::Identity()));
  const SpectralDerivative de = expSymDerivative(spectralDecomposition(L));
  const Eigen::Matrix3d dX = testIncrement();
  EXPECT_LT(relDiff(de.apply(dl.apply(dX)), dX), 1e-13);
}

// Requirement: symmetric packing round-trips exactly (history storage).
TEST(TensorFunctions, PackRoundTrip) {
  const Eigen::Matrix3d S = testIncrement();
  double v[6];
  packSymmetric(S, v);
  EXPECT_EQ(unpackSymmetric(v), S);
}

// Requirement: a tensor whose third axis is decoupled (every plane-strain state) gets the spectrum
// of the general solver from the closed-form rotation of its in-plane block: the same ascending
// eigenvalues, orthonormal vectors, and X Q = Q Λ, also for eigenvalues equal to 1e-12 relative and
// for a third eigenvalue between the in-plane two. Tolerance 1e-14 relative to |X|: a 2x2 rotation
// of O(1) numbers rounds a few times at 1e-16; the reference is Eigen's QR solver.
TEST(TensorFunctions, DecoupledThirdAxisMatchesGeneralSolver) {
  const double angles[] = {0.0, 0.3, -1.2, 2.5};
  const Eigen::Vector3d spectra[] = {{0.5, 1.3, 0.9}, {-0.2, -0.2 * (1.0 + 1e-12), 0.4},
                                     {1e-10, -3e-11, 2e-10}, {2.0, -1.0, 5.0}};
  for (double th : angles)
    for (const Eigen::Vector3d &lam : spectra) {
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      R.topLeftCorner<2, 2>() << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
      Eigen::Matrix3d X = rotated(lam, R);
      X(0, 2) = X(2, 0) = X(1, 2) = X(2, 1) = 0.0;  // exactly decoupled, as plane strain makes it
      const SymmetricSpectrum s = spectralDecomposition(X);
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ref(X);
      const double scale = X.norm();
      EXPECT_LT((s.values - ref.eigenvalues()).norm(), 1e-14 * scale) << "theta " << th;
      EXPECT_LT((s.vectors.transpose() * s.vectors - Eigen::Matrix3d::Identity()).norm(), 1e-14);
      EXPECT_LT((X * s.vectors - s.vectors * s.values.asDiagonal()).norm(), 1e-14 * scale) << "theta " << th;
      EXPECT_LE(s.values(0), s.values(1));
      EXPECT_LE(s.values(1), s.values(2));
    }
}
