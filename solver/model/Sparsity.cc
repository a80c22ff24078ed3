#include "solver/model/Sparsity.hh"

#include <Eigen/Core>
#include <algorithm>

namespace compax {

template <int dim>
void Sparsity<dim>::updateContactPattern(const double *x, bool &changed)
{
  std::vector<std::pair<int, int>> pairs;
  changed = false;
  if (!particles_) return;
  particles_->candidatePairs(x, pairMargin_, pairs);
  std::sort(pairs.begin(), pairs.end());
  changed = !std::includes(pairs_.begin(), pairs_.end(), pairs.begin(), pairs.end());
  if (!changed) return;
  particles_->candidatePairs(x, kPatternSlack * pairMargin_, pairs);
  std::sort(pairs.begin(), pairs.end());
  pairs_ = std::move(pairs);
}

template <int dim>
PetscErrorCode Sparsity<dim>::createMatrix(Mat *K) const
{
  const int nn = disc_->numNodes(), nen = disc_->nodesPerCell();
  PetscFunctionBeginUser;
  // Block sparsity from the cells: contact with rigid bodies adds only diagonal-block terms.
  std::vector<std::vector<int>> adj(nn);
  const int *cn = disc_->cellNodes().data();
  for (int c = 0; c < disc_->numCells(); ++c)
    for (int a = 0; a < nen; ++a)
      for (int b = 0; b < nen; ++b) adj[cn[c * nen + a]].push_back(cn[c * nen + b]);
  // Cohesive links couple their two sides' nodes.
  const int nln = 2 * disc_->surface().nfn;
  for (int l = 0; l < disc_->numLinks(); ++l)
    for (int a = 0; a < nln; ++a)
      for (int b = 0; b < nln; ++b) adj[disc_->linkNodes()[(size_t)l * nln + a]].push_back(disc_->linkNodes()[(size_t)l * nln + b]);
  const SurfaceMesh &surf = disc_->surface();
  // A pair couples the slave face's nodes with the master face's and with its neighbours' (they
  // shape the master's smoothed normal).
  for (const auto &[fa, fb] : pairs_)
    for (int g : {fb, surf.facePrev[fb], surf.faceNext[fb]}) {
      if (g < 0) continue;
      for (int a = 0; a < surf.nfn; ++a)
        for (int b = 0; b < surf.nfn; ++b) {
          const int na = surf.faceNodes[(size_t)fa * surf.nfn + a], nb = surf.faceNodes[(size_t)g * surf.nfn + b];
          adj[na].push_back(nb);
          adj[nb].push_back(na);
        }
    }
  std::vector<PetscInt> nnz(nn), onnz(nn, 0);
  for (int n = 0; n < nn; ++n) {
    std::sort(adj[n].begin(), adj[n].end());
    nnz[n] = std::unique(adj[n].begin(), adj[n].end()) - adj[n].begin();
  }
  PetscCall(MatCreate(PetscObjectComm((PetscObject)disc_->dm()), K));
  PetscCall(MatSetSizes(*K, nn * dim, nn * dim, PETSC_DETERMINE, PETSC_DETERMINE));
  PetscCall(MatSetType(*K, MATAIJ));
  PetscCall(MatSetBlockSize(*K, dim));
  PetscCall(MatXAIJSetPreallocation(*K, dim, nnz.data(), onnz.data(), nullptr, nullptr));
  // Contact pairs beyond the detected ones (a particle moving farther than the margin within one
  // step) are accepted at the cost of a reallocation, and picked up by the next pattern update.
  PetscCall(MatSetOption(*K, MAT_NEW_NONZERO_ALLOCATION_ERR, particles_ ? PETSC_FALSE : PETSC_TRUE));
  if (symmetric_) {
    PetscCall(MatSetOption(*K, MAT_SYMMETRIC, PETSC_TRUE));
    PetscCall(MatSetOption(*K, MAT_SYMMETRY_ETERNAL, PETSC_TRUE));
  }
  if (nearNullSpace_) PetscCall(attachRigidBodyModes(*K));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Sparsity<dim>::attachRigidBodyModes(Mat K) const
{
  // Per particle: dim translations and dim(dim-1)/2 rotations about its centroid, nonzero on its
  // own nodes only (separate particles move as separate rigid bodies), orthonormalised by modified
  // Gram-Schmidt within the particle (modes of different particles are disjoint, so orthogonal).
  constexpr int nm = dim * (dim + 1) / 2;
  const int np = disc_->numParticles(), nn = disc_->numNodes();
  const std::vector<double> &X = disc_->X();
  const std::vector<int> &owner = disc_->nodeParticle();
  std::vector<Eigen::Matrix<double, dim, 1>> centre(np, Eigen::Matrix<double, dim, 1>::Zero());
  std::vector<int> count(np, 0);
  for (int n = 0; n < nn; ++n) {
    centre[owner[n]] += Eigen::Map<const Eigen::Matrix<double, dim, 1>>(&X[(size_t)n * dim]);
    count[owner[n]]++;
  }
  std::vector<Vec> modes((size_t)np * nm);
  PetscFunctionBeginUser;
  for (int k = 0; k < np; ++k) centre[k] /= std::max(count[k], 1);
  for (int k = 0; k < np; ++k) {
    Vec *v = &modes[(size_t)k * nm];
    for (int m = 0; m < nm; ++m) {
      PetscScalar *a;
      PetscCall(disc_->createVector(&v[m]));
      PetscCall(VecGetArray(v[m], &a));
      for (int n = 0; n < nn; ++n) {
        if (owner[n] != k) continue;
        const Eigen::Matrix<double, dim, 1> r = Eigen::Map<const Eigen::Matrix<double, dim, 1>>(&X[(size_t)n * dim]) - centre[k];
        double *an = &a[(size_t)n * dim];
        if (m < dim) an[m] = 1.0;
        else if constexpr (dim == 2) an[0] = -r(1), an[1] = r(0);
        else {
          // Rotation about axis m - dim: ω × r with ω the unit axis.
          const int ax = m - dim, i = (ax + 1) % 3, j = (ax + 2) % 3;
          an[i] = -r(j), an[j] = r(i);
        }
      }
      PetscCall(VecRestoreArray(v[m], &a));
      for (int l = 0; l < m; ++l) {
        PetscScalar dot;
        PetscCall(VecDot(v[m], v[l], &dot));
        PetscCall(VecAXPY(v[m], -dot, v[l]));
      }
      PetscCall(VecNormalize(v[m], nullptr));
    }
  }
  MatNullSpace ns;
  PetscCall(MatNullSpaceCreate(PetscObjectComm((PetscObject)K), PETSC_FALSE, (PetscInt)modes.size(), modes.data(), &ns));
  PetscCall(MatSetNearNullSpace(K, ns));
  PetscCall(MatNullSpaceDestroy(&ns));
  for (Vec &v : modes) PetscCall(VecDestroy(&v));
  PetscFunctionReturn(0);
}

template class Sparsity<2>;
template class Sparsity<3>;

}  // namespace compax
