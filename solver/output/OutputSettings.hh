// Where and how often a run writes its results (-output_*; Recorder).
#pragma once

#include <petscsys.h>

#include <string>

namespace compax {

struct OutputSettings {
  std::string dir;
  int fields_every = 1;
  bool particle_forces = false;  // history.csv: each rigid body's force and contact area per particle

  // Reads and checks -output_*; the directory defaults to out/<sceneName>.
  PetscErrorCode setFromOptions(MPI_Comm comm, const std::string &sceneName);
};

}  // namespace compax
