// A StateArchive (utils/StateArchive.hh) as an HDF5 file: one uint8 dataset per key, in the root
// group. Written as path.tmp, closed and renamed, so a kill at any moment leaves the last complete
// checkpoint in place.
#pragma once

#include <petscsys.h>

#include <string>

#include "utils/StateArchive.hh"

namespace compax {

PetscErrorCode WriteArchive(const StateArchive &archive, const std::string &path);
PetscErrorCode ReadArchive(const std::string &path, StateArchive &archive);

}  // namespace compax
