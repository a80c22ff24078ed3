// Small text outputs (history.csv, summary.json) are rewritten whole under a temporary name and
// renamed into place: a reader never sees a half-written file, and a failing run never destroys
// what an earlier step or run wrote.
#pragma once

#include <petscsys.h>

#include <string>

namespace compax {

PetscErrorCode WriteFileAtomically(const std::string &path, const std::string &content);
// mkdir -p
PetscErrorCode MakeDirectories(const std::string &dir);

}  // namespace compax
