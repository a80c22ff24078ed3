// The element loop over all particle cells: residual (internal forces) and consistent tangent, as
// a template on the dimension and the nodes per cell so the inner loops unroll.
//
// Total Lagrangian: H = ∇_X u at each Gauss point from the precomputed reference gradients; the
// material returns P (σ for small strain) and A = ∂P/∂H; r_a = ∫ P ∇N_a dV, K_ab = ∫ ∇N_a·A·∇N_b dV.
#pragma once

#include <petscmat.h>

#include <Eigen/Dense>
#include <vector>

#include "materials/Material.hh"
#include "solver/fem/CellScatter.hh"
#include "solver/fem/Discretization.hh"

namespace compax {

// Per-point state the loop reads and writes, indexed by (cell, quadrature point).
struct PointStorage {
  std::vector<int> histOffset;      // per cell: first double of the cell's history block
  std::vector<int> histSize;        // per cell: doubles per point
  std::vector<double> histOld, histNew;
  std::vector<double> stress;       // cells x nqp x 6 Cauchy stress (xx yy zz xy yz xz), trial
  std::vector<unsigned char> yielded;  // cells x nqp, trial
};

struct CellTotals {
  double strainEnergy = 0.0;       // Σ ψ dV, trial state
  double incrementalEnergy = 0.0;  // Σ (ψ + dissipation since the committed state) dV
  int yieldedPoints = 0;
};

// K's cell entries go through MatSetValuesBlocked, or, with `scatter` (positions valid for K's
// pattern) and `kv` (K's value array), straight into kv.
template <int dim, int nen>
PetscErrorCode AssembleCells(const Discretization<dim> &disc,
                             const std::vector<const Material<dim> *> &cellMaterial, Kinematics kin,
                             const double *u, PointStorage &ps, double *R, Mat K, const CellScatter *scatter,
                             PetscScalar *kv, CellTotals &tot)
{
  constexpr int ndof = nen * dim;
  using Tangent = typename PointResponse<dim>::Tangent;
  const int nqp = disc.quadraturePoints(), nc = disc.numCells();
  const int *cn = disc.cellNodes().data();
  const double *G = disc.gradN().data(), *W = disc.wdetJ().data();
  PointResponse<dim> resp;
  Eigen::Matrix<double, ndof, ndof> Ke;
  Eigen::Matrix<double, ndof, 1> re;
  double ue[nen][dim];
  PetscInt idx[nen];
  PetscFunctionBeginUser;
  tot = CellTotals();
  for (int c = 0; c < nc; ++c) {
    const int *nodes = &cn[(size_t)c * nen];
    const Material<dim> &mat = *cellMaterial[c];
    const int hs = ps.histSize[c];
    for (int a = 0; a < nen; ++a)
      for (int i = 0; i < dim; ++i) ue[a][i] = u[(size_t)nodes[a] * dim + i];
    re.setZero();
    if (K) Ke.setZero();
    for (int q = 0; q < nqp; ++q) {
      const size_t cq = (size_t)c * nqp + q;
      const double *g = &G[cq * nen * dim];
      const double w = W[cq];
      Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
      for (int a = 0; a < nen; ++a)
        for (int i = 0; i < dim; ++i)
          for (int J = 0; J < dim; ++J) H(i, J) += ue[a][i] * g[a * dim + J];
      const double *ho = hs ? &ps.histOld[ps.histOffset[c] + (size_t)q * hs] : nullptr;
      double *hn = hs ? &ps.histNew[ps.histOffset[c] + (size_t)q * hs] : nullptr;
      mat.evaluate(kin, H, ho, hn, resp, K != nullptr);
      tot.strainEnergy += resp.psi * w;
      // Incremental potential of the step (variational updates: P = ∂W/∂H), the merit function of
      // the energy line search.
      tot.incrementalEnergy += (resp.psi + (hs ? mat.dissipatedEnergy(hn) - mat.dissipatedEnergy(ho) : 0.0)) * w;
      tot.yieldedPoints += resp.yielded;
      ps.yielded[cq] = resp.yielded;
      // Cauchy stress for output: σ = P Fᵀ/J at finite strain, P itself at small strain.
      Eigen::Matrix3d sig = resp.P;
      if (kin == Kinematics::Finite) {
        const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + H;
        sig = resp.P * F.transpose() / F.determinant();
      }
      double *s = &ps.stress[cq * 6];
      s[0] = sig(0, 0), s[1] = sig(1, 1), s[2] = sig(2, 2);
      s[3] = 0.5 * (sig(0, 1) + sig(1, 0)), s[4] = 0.5 * (sig(1, 2) + sig(2, 1));
      s[5] = 0.5 * (sig(0, 2) + sig(2, 0));
      for (int a = 0; a < nen; ++a)
        for (int i = 0; i < dim; ++i) {
          double v = 0.0;
          for (int J = 0; J < dim; ++J) v += resp.P(i, J) * g[a * dim + J];
          re(a * dim + i) += v * w;
        }
      if (!K) continue;
      const Tangent &A = resp.A;
      // B_(iJ),(b k) = δ_ik ∇N_b,J: K = Σ_q Bᵀ A B w, done as (A·G_b) then G_aᵀ·(...).
      for (int b = 0; b < nen; ++b) {
        double AG[dim * dim][dim];  // AG[(iJ)][k] = Σ_L A_(iJ),(kL) G_b,L
        for (int r = 0; r < dim * dim; ++r)
          for (int k = 0; k < dim; ++k) {
            double v = 0.0;
            for (int L = 0; L < dim; ++L) v += A(r, k * dim + L) * g[b * dim + L];
            AG[r][k] = v * w;
          }
        for (int a = 0; a < nen; ++a)
          for (int i = 0; i < dim; ++i)
            for (int k = 0; k < dim; ++k) {
              double v = 0.0;
              for (int J = 0; J < dim; ++J) v += g[a * dim + J] * AG[i * dim + J][k];
              Ke(a * dim + i, b * dim + k) += v;
            }
      }
    }
    if (R)
      for (int a = 0; a < nen; ++a)
        for (int i = 0; i < dim; ++i) R[(size_t)nodes[a] * dim + i] += re(a * dim + i);
    if (K) {
      // Eigen is column-major; PETSc (and the scatter) take row-major values.
      Eigen::Matrix<double, ndof, ndof, Eigen::RowMajor> Kr = Ke;
      if (scatter) {
        const PetscInt *p = scatter->cell(c);
        const double *v = Kr.data();
        for (int e = 0; e < ndof * ndof; ++e) kv[p[e]] += v[e];
      } else {
        for (int a = 0; a < nen; ++a) idx[a] = nodes[a];
        PetscCall(MatSetValuesBlocked(K, nen, idx, nen, idx, Kr.data(), ADD_VALUES));
      }
    }
  }
  PetscFunctionReturn(0);
}

}  // namespace compax
