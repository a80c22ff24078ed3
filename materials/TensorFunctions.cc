#include "materials/TensorFunctions.hh"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace compax {

namespace {

// Below this argument the truncated Taylor series is exact to double precision (the first omitted
// term is ~x⁶ ≈ 1e-18 relative); above it the library function has no cancellation left to fear.
constexpr double kSeriesThreshold = 1e-3;

// atanh(t)/t, smooth through t = 0.
double atanhc(double t) {
  if (std::abs(t) < kSeriesThreshold) {
    const double t2 = t * t;
    return 1.0 + t2 * (1.0 / 3.0 + t2 / 5.0);
  }
  return std::atanh(t) / t;
}

// sinh(x)/x, smooth through x = 0.
double sinhc(double x) {
  if (std::abs(x) < kSeriesThreshold) {
    const double x2 = x * x;
    return 1.0 + x2 * (1.0 / 6.0 + x2 / 120.0);
  }
  return std::sinh(x) / x;
}

}  // namespace

SymmetricSpectrum spectralDecomposition(const Eigen::Matrix3d &X) {
  // The iterative (QR) solver rather than computeDirect(): the closed-form cubic loses accuracy in
  // the eigenvectors when eigenvalues nearly coincide, which is exactly the regime near the
  // undeformed state. Fixed-size, so no allocation.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(X, Eigen::ComputeEigenvectors);
  return {solver.eigenvalues(), solver.eigenvectors()};
}

Eigen::Matrix3d spectralSynthesis(const Eigen::Matrix3d &Q, const Eigen::Vector3d &f) {
  return Q * f.asDiagonal() * Q.transpose();
}

Eigen::Matrix3d log1pSym(const Eigen::Matrix3d &Xm1) {
  const SymmetricSpectrum s = spectralDecomposition(Xm1);
  const Eigen::Vector3d f(std::log1p(s.values(0)), std::log1p(s.values(1)), std::log1p(s.values(2)));
  return spectralSynthesis(s.vectors, f);
}

Eigen::Matrix3d logSym(const Eigen::Matrix3d &X) {
  return log1pSym(X - Eigen::Matrix3d::Identity());
}

Eigen::Matrix3d expm1Sym(const Eigen::Matrix3d &X) {
  const SymmetricSpectrum s = spectralDecomposition(X);
  const Eigen::Vector3d f(std::expm1(s.values(0)), std::expm1(s.values(1)), std::expm1(s.values(2)));
  return spectralSynthesis(s.vectors, f);
}

Eigen::Matrix3d expSym(const Eigen::Matrix3d &X) {
  return expm1Sym(X) + Eigen::Matrix3d::Identity();
}

double log1pDividedDifference(double a, double b) {
  // With m = 1 + (a+b)/2 and d = (a−b)/2: ln(1+a) − ln(1+b) = ln((m+d)/(m−d)) = 2 atanh(d/m),
  // hence Θ = atanh(t)/(t m) with t = d/m ∈ (−1, 1). Every operation is relatively accurate.
  const double m = 1.0 + 0.5 * (a + b);
  const double t = 0.5 * (a - b) / m;
  return atanhc(t) / m;
}

double expDividedDifference(double a, double b) {
  // (e^a − e^b)/(a − b) = e^((a+b)/2) sinh(d)/d with d = (a−b)/2.
  return std::exp(0.5 * (a + b)) * sinhc(0.5 * (a - b));
}

SpectralDerivative log1pSymDerivative(const SymmetricSpectrum &s) {
  SpectralDerivative d;
  d.Q = s.vectors;
  for (int i = 0; i < 3; ++i) {
    d.Theta(i, i) = log1pDividedDifference(s.values(i), s.values(i));
    for (int j = 0; j < i; ++j) d.Theta(i, j) = d.Theta(j, i) = log1pDividedDifference(s.values(i), s.values(j));
  }
  return d;
}

SpectralDerivative expSymDerivative(const SymmetricSpectrum &s) {
  SpectralDerivative d;
  d.Q = s.vectors;
  for (int i = 0; i < 3; ++i) {
    d.Theta(i, i) = expDividedDifference(s.values(i), s.values(i));
    for (int j = 0; j < i; ++j) d.Theta(i, j) = d.Theta(j, i) = expDividedDifference(s.values(i), s.values(j));
  }
  return d;
}

}  // namespace compax
