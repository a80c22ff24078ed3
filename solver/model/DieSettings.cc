#include "solver/model/DieSettings.hh"

#include <algorithm>

#include "utils/Format.hh"
#include "utils/Options.hh"

namespace compax {

PetscErrorCode DieSettings::setFromOptions(MPI_Comm comm, const std::vector<std::string> &rigidBodies)
{
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "", "Die: compaction quantities", "solver");
  PetscCall(OptionsStringList(comm, "", "-die_walls",
                              "Rigid bodies bounding the die (the particle sides of their faces): adds "
                              "relative density and die stresses to history.csv",
                              nullptr, walls, nullptr));
  PetscCall(PetscOptionsReal("-stop_relative_density",
                             "End the run after the first step whose relative density reaches this "
                             "(0: off; needs -die_walls)",
                             nullptr, stop_relative_density, &stop_relative_density, nullptr));
  PetscOptionsEnd();
  PetscCall(check(comm, rigidBodies));
  PetscFunctionReturn(0);
}

PetscErrorCode DieSettings::check(MPI_Comm comm, const std::vector<std::string> &rigidBodies) const
{
  PetscFunctionBeginUser;
  for (size_t w = 0; w < walls.size(); ++w) {
    PetscCheck(std::find(rigidBodies.begin(), rigidBodies.end(), walls[w]) != rigidBodies.end(), comm,
               PETSC_ERR_USER_INPUT, "-die_walls: '%s' is not a rigid body (-rigid_bodies: %s)", walls[w].c_str(),
               Join(rigidBodies).c_str());
    PetscCheck(std::find(walls.begin(), walls.begin() + w, walls[w]) == walls.begin() + w, comm,
               PETSC_ERR_USER_INPUT, "-die_walls names '%s' twice", walls[w].c_str());
  }
  PetscCheck(stop_relative_density >= 0.0 && stop_relative_density <= 1.0, comm, PETSC_ERR_USER_INPUT,
             "-stop_relative_density = %s must be in [0, 1] (0: off)", FormatReal(stop_relative_density).c_str());
  PetscCheck(stop_relative_density == 0.0 || !walls.empty(), comm, PETSC_ERR_USER_INPUT,
             "-stop_relative_density needs -die_walls (the rigid bodies that bound the die)");
  PetscFunctionReturn(0);
}

}  // namespace compax
