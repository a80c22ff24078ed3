// The nonzero pattern of the tangent: the cells, the cohesive links, and the pairs of surface
// faces that may come into contact within the next steps; and the matrices made with it (with
// each particle's rigid-body modes as the near-null space, for algebraic multigrid).
#pragma once

#include <petscmat.h>

#include <utility>
#include <vector>

#include "utils/StateArchive.hh"
#include "contact/ParticleContact.hh"
#include "solver/fem/Discretization.hh"

namespace compax {

template <int dim>
class Sparsity {
 public:
  // particles: null where particles cannot meet. pairMargin: the distance within which two faces
  // may touch within a step (one surface element plus the halo). symmetric: the tangent is.
  void setup(const Discretization<dim> *disc, ParticleContact<dim> *particles, double pairMargin, bool symmetric)
  {
    disc_ = disc;
    particles_ = particles;
    pairMargin_ = pairMargin;
    symmetric_ = symmetric;
  }
  // Matrices made from now on carry each particle's rigid-body modes as their near-null space
  // (what algebraic multigrid needs for elasticity; unused by direct solvers).
  void setNearNullSpace(bool on) { nearNullSpace_ = on; }
  // Re-detects the face pairs that may touch at coordinates x; `changed` when the pattern must
  // grow to hold them (matrices must then be made anew).
  void updateContactPattern(const double *x, bool &changed);
  PetscErrorCode createMatrix(Mat *K) const;
  // The pairs held (a checkpoint: the pattern only grows, and when it grows decides when the
  // Newton matrix is recreated).
  void save(StateArchive &a) const
  {
    a.put("sparsity.pairs", pairs_);
    a.put("sparsity.margin", pairMargin_);
  }
  PetscErrorCode load(const StateArchive &a)
  {
    PetscFunctionBeginUser;
    PetscCall(a.get("sparsity.pairs", pairs_));
    PetscCall(a.get("sparsity.margin", pairMargin_));
    PetscFunctionReturn(0);
  }

 private:
  PetscErrorCode attachRigidBodyModes(Mat K) const;

  // A new pattern holds the pairs within this many margins, so that the next few steps' pairs fit
  // in it: each new pattern costs a new matrix and a symbolic factorization (with the pattern cut
  // to one margin they recurred in 970 of the 1064 solves of case1_mesh_fine).
  static constexpr double kPatternSlack = 2.0;
  const Discretization<dim> *disc_ = nullptr;
  ParticleContact<dim> *particles_ = nullptr;
  std::vector<std::pair<int, int>> pairs_;  // face pairs held in the pattern
  double pairMargin_ = 0.0;
  bool symmetric_ = false, nearNullSpace_ = false;
};

}  // namespace compax
