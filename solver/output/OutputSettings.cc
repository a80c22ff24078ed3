#include "solver/output/OutputSettings.hh"

namespace compax {

PetscErrorCode OutputSettings::setFromOptions(MPI_Comm comm, const std::string &sceneName)
{
  char path[PETSC_MAX_PATH_LEN];
  PetscBool forces = particle_forces ? PETSC_TRUE : PETSC_FALSE;
  const std::string defDir = "out/" + sceneName;
  PetscFunctionBeginUser;
  PetscCall(PetscStrncpy(path, defDir.c_str(), sizeof(path)));
  PetscOptionsBegin(comm, "output_", "Output", "solver");
  PetscCall(PetscOptionsString("-dir", "Directory for results", nullptr, defDir.c_str(), path, sizeof(path),
                               nullptr));
  PetscCall(PetscOptionsInt("-fields_every", "Write fields every N recorded steps (history rows) and at the last",
                            nullptr, fields_every, &fields_every, nullptr));
  PetscCall(PetscOptionsBool("-particle_forces",
                             "history.csv: each rigid body's force and contact width (area in 3D) on each "
                             "particle, columns <body>_p<k>_f<x|y|z> and <body>_p<k>_contact_width|area",
                             nullptr, forces, &forces, nullptr));
  PetscOptionsEnd();
  dir = path;
  particle_forces = forces;
  PetscCheck(!dir.empty(), comm, PETSC_ERR_USER_INPUT, "-output_dir must not be empty");
  PetscCheck(fields_every >= 1, comm, PETSC_ERR_USER_INPUT, "-output_fields_every = %d must be >= 1",
             fields_every);
  PetscFunctionReturn(0);
}

}  // namespace compax
