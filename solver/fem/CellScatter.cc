#include "solver/fem/CellScatter.hh"

#include <algorithm>

namespace compax {

PetscErrorCode CellScatter::valid(Mat K, bool &yes) const
{
  PetscObjectId id;
  PetscObjectState state;
  PetscFunctionBeginUser;
  yes = false;
  if (id_ < 0) PetscFunctionReturn(0);
  PetscCall(PetscObjectGetId((PetscObject)K, &id));
  PetscCall(MatGetNonzeroState(K, &state));
  yes = id == id_ && state == state_;
  PetscFunctionReturn(0);
}

PetscErrorCode CellScatter::update(Mat K, const int *cellNodes, int numCells, int nen, int dim)
{
  bool current;
  PetscBool seq, done;
  PetscInt n;
  PetscObjectId id;
  const PetscInt *ia, *ja;
  PetscObjectState state;
  PetscFunctionBeginUser;
  PetscCall(valid(K, current));
  if (current) PetscFunctionReturn(0);
  id_ = -1;
  PetscCall(PetscObjectTypeCompare((PetscObject)K, MATSEQAIJ, &seq));
  if (!seq) PetscFunctionReturn(0);
  PetscCall(MatGetRowIJ(K, 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done));
  if (!done) PetscFunctionReturn(0);
  const int ndof = nen * dim;
  block_ = (size_t)ndof * ndof;
  pos_.resize((size_t)numCells * block_);
  bool complete = true;
  for (int c = 0; c < numCells && complete; ++c) {
    const int *nodes = &cellNodes[(size_t)c * nen];
    PetscInt *p = &pos_[(size_t)c * block_];
    for (int a = 0; a < nen && complete; ++a)
      for (int i = 0; i < dim && complete; ++i) {
        const PetscInt row = (PetscInt)nodes[a] * dim + i, *b0 = ja + ia[row], *b1 = ja + ia[row + 1];
        for (int b = 0; b < nen; ++b) {
          // A node's dim columns are consecutive integers, so consecutive in the sorted row.
          const PetscInt col = (PetscInt)nodes[b] * dim;
          const PetscInt *hit = std::lower_bound(b0, b1, col);
          if (hit + dim > b1 || *hit != col || hit[dim - 1] != col + dim - 1) {
            complete = false;
            break;
          }
          for (int k = 0; k < dim; ++k) p[(size_t)(a * dim + i) * ndof + b * dim + k] = (hit - ja) + k;
        }
      }
  }
  PetscCall(MatRestoreRowIJ(K, 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done));
  if (!complete) PetscFunctionReturn(0);
  PetscCall(PetscObjectGetId((PetscObject)K, &id));
  PetscCall(MatGetNonzeroState(K, &state));
  id_ = id;
  state_ = state;
  PetscFunctionReturn(0);
}

}  // namespace compax
