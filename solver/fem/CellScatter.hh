// Where every cell's tangent entries live in the value array of a sequential AIJ matrix, so the
// element loop adds them there directly instead of through MatSetValuesBlocked.
//
// Why: MatSetValues looks every entry up in its row (12 x 12 per P2 triangle), and that search was
// about half the tangent assembly (perf on plastic_disc_soft: 17% of the run in the AIJ insertion
// against 23% in all of compax's own code). The positions depend on the matrix's nonzero pattern,
// which changes when the solver makes a new matrix for a new contact pattern, or when a contact
// inserts a nonzero outside it: they are rebuilt after any assembly that left the pattern
// different from the one they were built for (identified by the matrix's id and nonzero state).
// The additions happen in the same order as MatSetValues' would, so the matrix is the same to the
// last bit.
#pragma once

#include <petscmat.h>

#include <vector>

namespace compax {

class CellScatter {
 public:
  // The positions are usable for K as it is now (same matrix, same nonzero pattern).
  PetscErrorCode valid(Mat K, bool &yes) const;
  // After an assembly of K: rebuilds the positions if K or its pattern changed. K must be
  // sequential AIJ (otherwise the scatter stays unused) and contain every cell entry.
  PetscErrorCode update(Mat K, const int *cellNodes, int numCells, int nen, int dim);
  // Row-major (nen*dim)^2 positions of cell c's entries in the value array.
  const PetscInt *cell(int c) const { return &pos_[(size_t)c * block_]; }

 private:
  std::vector<PetscInt> pos_;
  size_t block_ = 0;
  PetscObjectId id_ = -1;
  PetscObjectState state_ = 0;
};

}  // namespace compax
