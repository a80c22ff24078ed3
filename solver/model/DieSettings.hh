// A die: the rigid bodies whose particle-side half-planes bound it (DieMeasures), and the relative
// density at which the run ends.
#pragma once

#include <petscsys.h>

#include <string>
#include <vector>

namespace compax {

struct DieSettings {
  std::vector<std::string> walls;      // -die_walls (empty: no die, no die columns)
  double stop_relative_density = 0.0;  // end the run when the relative density reaches it (0: off)

  // Reads and checks -die_walls, which must name distinct bodies of rigidBodies (-rigid_bodies),
  // and -stop_relative_density, which needs them.
  PetscErrorCode setFromOptions(MPI_Comm comm, const std::vector<std::string> &rigidBodies);

 private:
  PetscErrorCode check(MPI_Comm comm, const std::vector<std::string> &rigidBodies) const;
};

}  // namespace compax
