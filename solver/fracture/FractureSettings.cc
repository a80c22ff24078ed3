#include "solver/fracture/FractureSettings.hh"

#include <cmath>

#include "utils/Format.hh"
#include "utils/Options.hh"

namespace compax {

PetscErrorCode FractureSettings::setFromOptions(MPI_Comm comm)
{
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "fracture_", "Fracture of brittle particles", "solver");
  PetscCall(PetscOptionsReal("-stiffness",
                             "Elastic stiffness of the cohesive links K0 = alpha E/h, as alpha "
                             "(their compliance is about 1/alpha of the elements')",
                             nullptr, stiffness, &stiffness, nullptr));
  PetscOptionsEnd();
  PetscCall(CheckPositive(comm, "-fracture_stiffness", stiffness));
  PetscFunctionReturn(0);
}

}  // namespace compax
