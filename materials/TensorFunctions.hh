// Fixed-size helpers for isotropic functions of symmetric 3x3 tensors (spectral decomposition,
// logarithm, exponential) and their exact derivatives, used by the log-strain finite-strain
// materials. Nothing here allocates: everything is fixed-size Eigen, so the helpers can run at
// every quadrature point of every Newton iteration.
//
// Accuracy near the identity matters (undeformed and slightly deformed states are the common
// case), so the logarithm is offered as log1p of a shifted argument X − I, the exponential as expm1,
// and the divided differences are evaluated in a cancellation-free form that stays exact when
// eigenvalues coincide.
#pragma once

#include <Eigen/Core>

namespace compax {

// X = Q diag(values) Qᵀ with orthonormal eigenvector columns Q.
struct SymmetricSpectrum {
  Eigen::Vector3d values;
  Eigen::Matrix3d vectors;
};

// Spectral decomposition of a symmetric tensor (only the lower triangle is read).
SymmetricSpectrum spectralDecomposition(const Eigen::Matrix3d &X);

// Q diag(f) Qᵀ.
Eigen::Matrix3d spectralSynthesis(const Eigen::Matrix3d &Q, const Eigen::Vector3d &f);

// ln(I + Xm1) for symmetric Xm1 with eigenvalues > −1. Passing X − I instead of X keeps full
// relative accuracy at small strain, where the eigenvalues of X itself are all close to 1.
Eigen::Matrix3d log1pSym(const Eigen::Matrix3d &Xm1);
// ln X for symmetric positive definite X.
Eigen::Matrix3d logSym(const Eigen::Matrix3d &X);
// exp(X) − I and exp(X) for symmetric X.
Eigen::Matrix3d expm1Sym(const Eigen::Matrix3d &X);
Eigen::Matrix3d expSym(const Eigen::Matrix3d &X);

// Divided differences of f(x) = ln(1 + x) and f(x) = exp(x) (the same for expm1):
// (f(a) − f(b))/(a − b), and f'(a) when a == b. Both are written as a smooth function of the
// midpoint and half-difference, so they are continuous and accurate across a == b (no branch on
// |a − b| that would lose digits to cancellation just outside the branch).
double log1pDividedDifference(double a, double b);
double expDividedDifference(double a, double b);

// Fréchet derivative of an isotropic tensor function f at X = Q diag(λ) Qᵀ (Daleckii–Krein):
//   Df(X)[dX] = Q (Θ ∘ (Qᵀ dX Q)) Qᵀ,  Θ_ij = (f(λi) − f(λj))/(λi − λj),  Θ_ii = f'(λi).
struct SpectralDerivative {
  Eigen::Matrix3d Q;
  Eigen::Matrix3d Theta;

  // Derivative applied to a symmetric increment given in the global frame.
  Eigen::Matrix3d apply(const Eigen::Matrix3d &dX) const {
    return Q * Theta.cwiseProduct(Q.transpose() * dX * Q) * Q.transpose();
  }
  // Same, with dX and the result both expressed in the eigenbasis Q.
  Eigen::Matrix3d applyPrincipal(const Eigen::Matrix3d &dXq) const { return Theta.cwiseProduct(dXq); }
};

// D ln at X = I + Xm1, given the spectrum of Xm1 (the eigenvectors of X and X − I coincide).
SpectralDerivative log1pSymDerivative(const SymmetricSpectrum &spectrumOfXm1);
// D exp at X (equally D expm1), given the spectrum of X.
SpectralDerivative expSymDerivative(const SymmetricSpectrum &spectrumOfX);

// Exact consistent tangent A = ∂P/∂F over the dim x dim in-plane directions for the family
//   b = F G Fᵀ,  ε = ½ ln b,  τ = τ̂(ε),  P = τ F⁻ᵀ,
// where G is a fixed symmetric tensor (G = I for hyperelasticity, G = Cp⁻¹ of the committed state
// for multiplicative plasticity). dlog is D ln at b, so dε = ½ dlog[db]. The stress function enters
// only through dtauPrincipal(dεq) -> dτq, its linearisation expressed in the eigenbasis of b:
// that frame is available to every isotropic model (τ is coaxial with b), and working in it saves
// two rotations per direction. Directional derivatives are taken along dF = e_k ⊗ e_L, for which
//   Qᵀ db Q = g + gᵀ with g = (Qᵀ e_k) ⊗ (Qᵀ F G e_L),
//   dP = dτ F⁻ᵀ − τ F⁻ᵀ dFᵀ F⁻ᵀ = dτ F⁻ᵀ − (τ F⁻ᵀ e_L) ⊗ (F⁻¹ e_k).
// Column index k*dim + L, row index i*dim + J, as in PointResponse.
template <int dim, class PrincipalTangent>
void logStrainTangent(const Eigen::Matrix3d &F, const Eigen::Matrix3d &Finv, const Eigen::Matrix3d &G,
                      const SpectralDerivative &dlog, const Eigen::Matrix3d &tau,
                      const PrincipalTangent &dtauPrincipal,
                      Eigen::Matrix<double, dim * dim, dim * dim> &A) {
  const Eigen::Matrix3d &Q = dlog.Q;
  const Eigen::Matrix3d M = Q.transpose() * F * G;
  const Eigen::Matrix3d FinvT = Finv.transpose();
  const Eigen::Matrix3d tauFinvT = tau * FinvT;
  for (int k = 0; k < dim; ++k) {
    const Eigen::Vector3d qk = Q.row(k).transpose();
    for (int L = 0; L < dim; ++L) {
      const Eigen::Matrix3d g = qk * M.col(L).transpose();
      const Eigen::Matrix3d depsq = 0.5 * dlog.applyPrincipal(g + g.transpose());
      const Eigen::Matrix3d dtau = Q * dtauPrincipal(depsq) * Q.transpose();
      const Eigen::Matrix3d dP = dtau * FinvT - tauFinvT.col(L) * FinvT.row(k);
      for (int i = 0; i < dim; ++i)
        for (int J = 0; J < dim; ++J) A(i * dim + J, k * dim + L) = dP(i, J);
    }
  }
}

// Symmetric tensor <-> 6 doubles (xx, yy, zz, xy, yz, xz), the layout used in history arrays.
inline void packSymmetric(const Eigen::Matrix3d &S, double *v) {
  v[0] = S(0, 0), v[1] = S(1, 1), v[2] = S(2, 2), v[3] = S(0, 1), v[4] = S(1, 2), v[5] = S(0, 2);
}
inline Eigen::Matrix3d unpackSymmetric(const double *v) {
  Eigen::Matrix3d S;
  S << v[0], v[3], v[5], v[3], v[1], v[4], v[5], v[4], v[2];
  return S;
}

}  // namespace compax
