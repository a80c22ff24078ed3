#include "materials/TensorFunctions.hh"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <utility>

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

namespace {

// The in-plane block [[a, b], [b, c]] and the decoupled third axis: one Jacobi rotation diagonalises
// the block in closed form (Golub & Van Loan, Algorithm 8.4.1). Every quantity is formed without
// cancellation (t = tan θ is the smaller root, |t| <= 1), so the rotation is backward stable also
// when the two eigenvalues nearly coincide, the regime where the closed-form cubic is not.
SymmetricSpectrum blockSpectrum(const Eigen::Matrix3d &X) {
  const double a = X(0, 0), b = X(1, 0), c = X(1, 1);
  double t = 0.0;
  if (b != 0.0) {
    const double tau = (c - a) / (2.0 * b);
    // sqrt(1 + tau²) rather than hypot (measured: glibc's hypot took 5% of an explicit run); past
    // 1e150 the 1 is below round-off and tau² would overflow.
    const double at = std::abs(tau), root = at < 1e150 ? std::sqrt(1.0 + at * at) : at;
    t = (tau >= 0.0 ? 1.0 : -1.0) / (at + root);
  }
  const double cs = 1.0 / std::sqrt(1.0 + t * t), sn = t * cs;
  const double lam[3] = {a - t * b, c + t * b, X(2, 2)};
  const double vec[3][3] = {{cs, -sn, 0.0}, {sn, cs, 0.0}, {0.0, 0.0, 1.0}};
  // Ascending order, as the general solver returns them.
  int o[3] = {0, 1, 2};
  if (lam[o[1]] < lam[o[0]]) std::swap(o[0], o[1]);
  if (lam[o[2]] < lam[o[1]]) std::swap(o[1], o[2]);
  if (lam[o[1]] < lam[o[0]]) std::swap(o[0], o[1]);
  SymmetricSpectrum s;
  for (int k = 0; k < 3; ++k) {
    s.values(k) = lam[o[k]];
    for (int i = 0; i < 3; ++i) s.vectors(i, k) = vec[o[k]][i];
  }
  return s;
}

}  // namespace

SymmetricSpectrum spectralDecomposition(const Eigen::Matrix3d &X) {
  // Plane strain (every 2D state here) leaves the third axis decoupled: measured on the case-2
  // mixture (explicit, 42500 steps), the general solver took 16% of the run.
  if (X(2, 0) == 0.0 && X(2, 1) == 0.0) return blockSpectrum(X);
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
