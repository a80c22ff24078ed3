// Brittle particles (model rankine): the stiffness of the cohesive links between their elements.
#pragma once

#include <petscsys.h>

namespace compax {

struct FractureSettings {
  // α of the links' elastic stiffness K0 = α E/h (h the link's length): the links add about 1/α
  // of the elements' compliance, and the explicit stable step shrinks by about √α.
  double stiffness = 50.0;
  // End the run after the first step whose brittle particles are in at least this many pieces
  // (0: off): a splitting test ends at its split, as a laboratory test ends at failure.
  PetscInt stop_fragments = 0;

  // Reads and checks -fracture_stiffness and -stop_fragments.
  PetscErrorCode setFromOptions(MPI_Comm comm);
};

}  // namespace compax
