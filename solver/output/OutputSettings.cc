#include "solver/output/OutputSettings.hh"

#include "utils/Options.hh"

namespace compax {

PetscErrorCode OutputSettings::setFromOptions(MPI_Comm comm, const std::string &sceneName)
{
  char path[PETSC_MAX_PATH_LEN];
  PetscBool forces = particle_forces ? PETSC_TRUE : PETSC_FALSE;
  const std::string defDir = "out/" + sceneName;
  PetscBool everySet = PETSC_FALSE, framesSet = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(PetscStrncpy(path, defDir.c_str(), sizeof(path)));
  PetscOptionsBegin(comm, "output_", "Output", "solver");
  PetscCall(PetscOptionsString("-dir", "Directory for results", nullptr, defDir.c_str(), path, sizeof(path),
                               nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-fields_every",
                            "Write fields every N recorded steps (history rows) and at the last (default: "
                            "-output_fields_frames)",
                            nullptr, fields_every, &fields_every, &everySet));
  PetscCall(OptionsInt(PetscOptionsObject, "-fields_frames",
                            "Write at most this many field frames, one as the load time passes each of N equal "
                            "intervals, plus the last (unless -output_fields_every is given)",
                            nullptr, fields_frames, &fields_frames, &framesSet));
  PetscCall(PetscOptionsBool("-particle_forces",
                             "history.csv: each rigid body's force and contact width (area in 3D) on each "
                             "particle, columns <body>_p<k>_f<x|y|z> and <body>_p<k>_contact_width|area",
                             nullptr, forces, &forces, nullptr));
  PetscOptionsEnd();
  dir = path;
  particle_forces = forces;
  PetscCheck(!dir.empty(), comm, PETSC_ERR_USER_INPUT, "-output_dir must not be empty");
  PetscCheck(!everySet || fields_every >= 1, comm, PETSC_ERR_USER_INPUT,
             "-output_fields_every = %d must be >= 1", fields_every);
  PetscCheck(fields_frames >= 1, comm, PETSC_ERR_USER_INPUT, "-output_fields_frames = %d must be >= 1",
             fields_frames);
  PetscCheck(!(everySet && framesSet), comm, PETSC_ERR_USER_INPUT,
             "-output_fields_frames has no effect with -output_fields_every (clear the scene's with "
             "-output_fields_every '')");
  PetscFunctionReturn(0);
}

}  // namespace compax
