#include "solver/stages/StableTimeStep.hh"

#include <algorithm>
#include <cmath>

namespace compax {

template <int dim>
StableTimeStep<dim>::~StableTimeStep()
{
  if (K_) MatDestroy(&K_);
  if (x_) VecDestroy(&x_);
  if (y_) VecDestroy(&y_);
  if (s_) VecDestroy(&s_);
}

template <int dim>
PetscErrorCode StableTimeStep<dim>::estimate(Model<dim> &model, Vec U, const std::vector<double> &m,
                                             double &omega, bool gershgorin)
{
  PetscScalar *a;
  PetscInt n;
  PetscFunctionBeginUser;
  bool changed;
  PetscCall(model.updateContactPattern(U, changed));
  if (changed && K_) PetscCall(MatDestroy(&K_));
  if (!K_) PetscCall(model.createMatrix(&K_));
  PetscCall(model.probeStiffness(U, K_));
  if (!x_) {
    PetscCall(model.createVector(&x_));
    PetscCall(model.createVector(&y_));
    PetscCall(model.createVector(&s_));
  }
  PetscCall(VecGetLocalSize(s_, &n));
  PetscCheck((size_t)n == m.size(), PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ,
             "stable time step: %d masses for %d dofs", (int)m.size(), (int)n);
  PetscCall(VecGetArray(s_, &a));
  for (PetscInt i = 0; i < n; ++i) {
    PetscCheck(m[i] > 0.0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT,
               "lumped mass of dof %d is %g: every particle material needs -mat_<name>_density > 0 "
               "for an explicit stage", (int)i, m[i]);
    a[i] = 1.0 / std::sqrt(m[i]);
  }
  PetscCall(VecRestoreArray(s_, &a));
  if (gershgorin) {
    std::vector<double> rows;
    PetscCall(rowAbsSums(rows));
    double lam = 0.0;
    for (PetscInt i = 0; i < n; ++i) lam = std::max(lam, rows[i] / m[i]);
    PetscCheck(std::isfinite(lam) && lam > 0.0, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED,
               "stable time step: the Gershgorin bound of M^-1 K came out %g", lam);
    its_ = 0;
    omega = std::sqrt(lam);
    PetscFunctionReturn(0);
  }
  // Start: the last eigenvector (the stiffest mode moves little between estimates) plus a fresh
  // pseudo-random vector of equal weight, so a newly stiffest spot (a contact just formed) has a
  // component to grow from. Deterministic (xorshift) so runs are reproducible.
  {
    PetscReal nx;
    PetscCall(VecNorm(x_, NORM_2, &nx));
    PetscCall(VecGetArray(x_, &a));
    for (PetscInt i = 0; i < n; ++i) {
      seed_ ^= seed_ << 13, seed_ ^= seed_ >> 7, seed_ ^= seed_ << 17;
      const double r = (double)(seed_ >> 11) / 9007199254740992.0 - 0.5;
      a[i] = (nx > 0.0 ? a[i] / nx : 0.0) + r / std::sqrt((double)n / 12.0);
    }
    PetscCall(VecRestoreArray(x_, &a));
  }
  // Power iteration with the Rayleigh quotient; stop when it changes by less than 1e-4 over five
  // iterations (it approaches ω_max² from below: the safety factor covers the remainder).
  double lam = 0.0, lamOld = 0.0;
  its_ = 0;
  for (int it = 0; it < 400; ++it) {
    PetscReal nx, xy;
    PetscCall(VecNorm(x_, NORM_2, &nx));
    PetscCall(VecScale(x_, 1.0 / nx));
    PetscCall(VecPointwiseMult(y_, x_, s_));
    PetscCall(MatMult(K_, y_, x_));
    PetscCall(VecPointwiseMult(x_, x_, s_));  // x = M^-1/2 K M^-1/2 x_old
    PetscCall(VecPointwiseDivide(y_, y_, s_));  // back to x_old
    PetscCall(VecDot(x_, y_, &xy));
    lam = xy;
    its_ = it + 1;
    if (it % 5 == 4) {
      if (it >= 19 && std::abs(lam - lamOld) <= 1e-4 * std::abs(lam)) break;
      lamOld = lam;
    }
  }
  PetscCheck(std::isfinite(lam) && lam > 0.0, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED,
             "stable time step: the largest eigenvalue of M^-1 K came out %g (tangent not positive)", lam);
  omega = std::sqrt(lam);
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StableTimeStep<dim>::rowAbsSums(std::vector<double> &rows) const
{
  PetscInt m, n;
  PetscFunctionBeginUser;
  PetscCheck(K_, PETSC_COMM_SELF, PETSC_ERR_ORDER, "stable time step: no tangent estimated yet");
  PetscCall(MatGetSize(K_, &m, &n));
  rows.assign(m, 0.0);
  for (PetscInt i = 0; i < m; ++i) {
    PetscInt nc;
    const PetscScalar *v;
    PetscCall(MatGetRow(K_, i, &nc, nullptr, &v));
    for (PetscInt k = 0; k < nc; ++k) rows[i] += std::abs(v[k]);
    PetscCall(MatRestoreRow(K_, i, &nc, nullptr, &v));
  }
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StableTimeStep<dim>::save(StateArchive &a) const
{
  PetscFunctionBeginUser;
  a.put("stable.seed", seed_);
  a.put("stable.has_x", (bool)x_);
  if (x_) PetscCall(a.putVec("stable.x", x_));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StableTimeStep<dim>::load(Model<dim> &model, const StateArchive &a)
{
  bool hasX;
  PetscFunctionBeginUser;
  PetscCall(a.get("stable.seed", seed_));
  PetscCall(a.get("stable.has_x", hasX));
  if (hasX && !x_) {
    PetscCall(model.createVector(&x_));
    PetscCall(model.createVector(&y_));
    PetscCall(model.createVector(&s_));
  }
  if (hasX) PetscCall(a.getVec("stable.x", x_));
  PetscFunctionReturn(0);
}

template class StableTimeStep<2>;
template class StableTimeStep<3>;

}  // namespace compax
