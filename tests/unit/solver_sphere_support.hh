// Scaffolding for the 3D element tests: one sphere at the origin discretized with tetrahedra
// (Discretization<3>), its block-sparse matrix, the point storage of one material, and the
// element loop (AssembleCells) called on them. No contact and no Model: these tests check the
// volume discretization alone.
//
// Include after PetscTestMain.hh (which defines main()).
#pragma once

#include <petscmat.h>

#include <algorithm>
#include <vector>

#include "PetscTestMain.hh"
#include "solver/fem/CellKernels.hh"
#include "solver/fem/Discretization.hh"
#include "solver/scene/Scene.hh"

namespace compax::test {

// A sphere of `radius` meshed with h_surface = h_interior = h (uniform) unless hInterior > 0.
inline PetscErrorCode CreateSphere(double radius, double h, int order, Discretization<3> &disc,
                                   double hInterior = 0.0)
{
  Scene scene;
  ParticleDesc p;
  p.radius = radius;
  scene.particles.push_back(p);
  MeshSettings mesh;
  mesh.h_surface = h;
  mesh.h_interior = hInterior > 0.0 ? hInterior : h;
  mesh.order = order;
  PetscFunctionBeginUser;
  PetscCall(disc.create(PETSC_COMM_SELF, scene, mesh, 0));
  PetscFunctionReturn(0);
}

// SeqAIJ matrix with 3x3 blocks, preallocated from the cells' node couplings.
inline PetscErrorCode CreateCellMatrix(const Discretization<3> &disc, Mat *K)
{
  const int nn = disc.numNodes(), nen = disc.nodesPerCell();
  std::vector<std::vector<int>> adj(nn);
  const int *cn = disc.cellNodes().data();
  PetscFunctionBeginUser;
  for (int c = 0; c < disc.numCells(); ++c)
    for (int a = 0; a < nen; ++a)
      for (int b = 0; b < nen; ++b) adj[cn[c * nen + a]].push_back(cn[c * nen + b]);
  std::vector<PetscInt> nnz(nn);
  for (int n = 0; n < nn; ++n) {
    std::sort(adj[n].begin(), adj[n].end());
    nnz[n] = std::unique(adj[n].begin(), adj[n].end()) - adj[n].begin();
  }
  PetscCall(MatCreate(PETSC_COMM_SELF, K));
  PetscCall(MatSetSizes(*K, nn * 3, nn * 3, nn * 3, nn * 3));
  PetscCall(MatSetType(*K, MATSEQAIJ));
  PetscCall(MatSetBlockSize(*K, 3));
  PetscCall(MatXAIJSetPreallocation(*K, 3, nnz.data(), nullptr, nullptr, nullptr));
  PetscCall(MatSetOption(*K, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  PetscFunctionReturn(0);
}

// Point storage of a sphere made of one material, with virgin history.
inline PointStorage MakeStorage(const Discretization<3> &disc, const Material<3> &mat)
{
  PointStorage ps;
  const int nc = disc.numCells(), nqp = disc.quadraturePoints(), hs = mat.historySize();
  ps.histOffset.resize(nc);
  ps.histSize.assign(nc, hs);
  for (int c = 0; c < nc; ++c) ps.histOffset[c] = c * nqp * hs;
  ps.histOld.assign((size_t)nc * nqp * hs, 0.0);
  for (int p = 0; p < nc * nqp && hs; ++p) mat.initHistory(&ps.histOld[(size_t)p * hs]);
  ps.histNew = ps.histOld;
  ps.stress.assign((size_t)nc * nqp * 6, 0.0);
  ps.yielded.assign((size_t)nc * nqp, 0);
  return ps;
}

// Residual R (zeroed first, may be null) and tangent K (zeroed first, may be null) of the
// element loop at displacement u, every cell of material mat.
inline PetscErrorCode AssembleSphere(const Discretization<3> &disc, const Material<3> &mat, Kinematics kin,
                                     const double *u, PointStorage &ps, std::vector<double> *R, Mat K)
{
  const std::vector<const Material<3> *> cellMat(disc.numCells(), &mat);
  CellTotals tot;
  PetscFunctionBeginUser;
  if (R) R->assign(disc.numDofs(), 0.0);
  if (K) PetscCall(MatZeroEntries(K));
  if (disc.nodesPerCell() == 4)
    PetscCall((AssembleCells<3, 4>(disc, cellMat, kin, u, ps, R ? R->data() : nullptr, K, nullptr, nullptr, tot)));
  else
    PetscCall((AssembleCells<3, 10>(disc, cellMat, kin, u, ps, R ? R->data() : nullptr, K, nullptr, nullptr, tot)));
  if (K) {
    PetscCall(MatAssemblyBegin(K, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(K, MAT_FINAL_ASSEMBLY));
  }
  PetscFunctionReturn(0);
}

}  // namespace compax::test
