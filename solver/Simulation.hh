// One compax run: reads the scene, builds the model, solves, records. main() only calls this.
#pragma once

#include <petscsys.h>

#include <string>

namespace compax {

// sceneName: the scene file's base name (names the default output directory).
PetscErrorCode RunSimulation(MPI_Comm comm, const std::string &sceneName);

}  // namespace compax
