#include "solver/fracture/FractureSettings.hh"

#include <cmath>

#include "utils/Format.hh"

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
  PetscCheck(stiffness > 0.0 && std::isfinite(stiffness), comm, PETSC_ERR_USER_INPUT,
             "-fracture_stiffness = %s must be positive and finite", FormatReal(stiffness).c_str());
  PetscFunctionReturn(0);
}

}  // namespace compax
