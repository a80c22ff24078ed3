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
  PetscOptionsBegin(comm, "", "Fracture: stop rule", "solver");
  PetscCall(OptionsInt(PetscOptionsObject, "-stop_fragments",
                            "End the run after the first step whose brittle particles are in at least "
                            "this many pieces (0: off; needs brittle particles)",
                            nullptr, stop_fragments, &stop_fragments, nullptr));
  PetscOptionsEnd();
  PetscCall(CheckPositive(comm, "-fracture_stiffness", stiffness));
  PetscCheck(stop_fragments >= 0, comm, PETSC_ERR_USER_INPUT, "-stop_fragments = %" PetscInt_FMT " must be >= 0 (0: off)",
             stop_fragments);
  PetscFunctionReturn(0);
}

}  // namespace compax
