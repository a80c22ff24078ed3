// Brittle particles (model rankine): the stiffness of the cohesive links between their elements.
#pragma once

#include <petscsys.h>

namespace compax {

struct FractureSettings {
  // α of the links' elastic stiffness K0 = α E/h (h the link's length): the links add about 1/α
  // of the elements' compliance, and the explicit stable step shrinks by about √α.
  double stiffness = 50.0;

  // Reads and checks -fracture_stiffness.
  PetscErrorCode setFromOptions(MPI_Comm comm);
};

}  // namespace compax
