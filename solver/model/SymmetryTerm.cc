#include "solver/model/SymmetryTerm.hh"

#include <algorithm>
#include <utility>

namespace compax {

SymmetryTerm::~SymmetryTerm()
{
  if (diag_) VecDestroy(&diag_);
}

void SymmetryTerm::setup(std::vector<PetscInt> dofs, std::vector<int> plane, int numPlanes)
{
  dofs_ = std::move(dofs);
  plane_ = std::move(plane);
  reactions_.assign(numPlanes, 0.0);
  diagonal_.resize(dofs_.size());
}

PetscErrorCode SymmetryTerm::evaluate(const TermInput &, double *R, Mat)
{
  if (!R) return 0;
  std::fill(reactions_.begin(), reactions_.end(), 0.0);
  // R = f_int − f_ext: at equilibrium the plane supplies what the other forces leave, R itself.
  for (size_t i = 0; i < dofs_.size(); ++i) {
    reactions_[plane_[i]] += R[dofs_[i]];
    R[dofs_[i]] = 0.0;
  }
  return 0;
}

bool SymmetryTerm::crossed(const double *x, int &plane, PetscInt &dof) const
{
  for (size_t p = 0; p < watched_.size(); ++p)
    for (PetscInt i : watched_[p].dofs)
      if (x[i] < watched_[p].offset) {
        plane = (int)p, dof = i;
        return true;
      }
  return false;
}

PetscErrorCode SymmetryTerm::assembled(Mat K)
{
  const PetscScalar *d;
  PetscFunctionBeginUser;
  if (!diag_) PetscCall(MatCreateVecs(K, &diag_, nullptr));
  PetscCall(MatGetDiagonal(K, diag_));
  PetscCall(VecGetArrayRead(diag_, &d));
  for (size_t i = 0; i < dofs_.size(); ++i) diagonal_[i] = d[dofs_[i]];
  PetscCall(VecRestoreArrayRead(diag_, &d));
  // Zeroing keeps the nonzero pattern (AIJ), so a factorization's symbolic analysis stays valid;
  // the diagonal goes back in place as it was.
  PetscCall(MatZeroRowsColumns(K, (PetscInt)dofs_.size(), dofs_.data(), 0.0, nullptr, nullptr));
  for (size_t i = 0; i < dofs_.size(); ++i)
    PetscCall(MatSetValue(K, dofs_[i], dofs_[i], diagonal_[i] != 0.0 ? diagonal_[i] : 1.0, INSERT_VALUES));
  PetscCall(MatAssemblyBegin(K, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(K, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

}  // namespace compax
