// Stable time step of central differences with a lumped mass: Δt_crit = 2/ω_max, with ω_max² the
// largest eigenvalue of M⁻¹K for the current tangent K (elements and every active contact,
// including the halo law's stiffness k·t/(t−x)², which grows without bound as x → t).
//
// Why the global eigenvalue rather than element wave speeds h/c: the contact springs are stiffer
// than the elements they load (k/t = 10E/h at first touch with the default halo), so the limit is
// set where contact and element stiffness meet, which no per-element formula sees; and a bound
// such as Irons' (largest element eigenvalue) is conservative by a shape-dependent factor, while
// the test of an estimate is that 1.1x of it diverges. A power iteration on M^-1/2 K M^-1/2 gives
// ω_max from below in a few dozen products with K: cheap next to the assembly of K itself.
#pragma once

#include <petscmat.h>

#include <vector>

#include "utils/StateArchive.hh"
#include "solver/model/Model.hh"

namespace compax {

template <int dim>
class StableTimeStep {
 public:
  ~StableTimeStep();
  // ω_max of M⁻¹K at U (the model's trial time), M the lumped mass per dof (dim per node). With
  // gershgorin, the bound max_i Σ_j |K_ij| / m_i instead of the power iteration: every eigenvalue
  // of M⁻¹K lies in a Gershgorin disc of its rows, so the bound is never below ω_max², for any
  // tangent (unsymmetric contact terms included) and however localized the stiffest mode. It is
  // what per-node mass scaling sets the masses by, so with it the increment is the target.
  PetscErrorCode estimate(Model<dim> &model, Vec U, const std::vector<double> &massPerDof, double &omega,
                          bool gershgorin = false);
  int lastIterations() const { return its_; }
  // Per dof: Σ_j |K_ij| of the tangent of the last estimate (for per-node mass scaling).
  PetscErrorCode rowAbsSums(std::vector<double> &rows) const;
  // The power iteration's warm start and random state (a checkpoint); dropMatrix: the probe's
  // tangent is recreated from the model's pattern at the next estimate (see
  // QuasiStaticSolver::rebuildMatrix).
  PetscErrorCode save(StateArchive &a) const;
  PetscErrorCode load(Model<dim> &model, const StateArchive &a);
  PetscErrorCode dropMatrix() { return K_ ? MatDestroy(&K_) : 0; }

 private:
  Mat K_ = nullptr;
  Vec x_ = nullptr, y_ = nullptr, s_ = nullptr;  // iterate, product, M^-1/2
  int its_ = 0;
  unsigned long long seed_ = 88172645463325252ull;
};

}  // namespace compax
