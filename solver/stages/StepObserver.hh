// What the stage controller tells the output about each recorded state. The observer only writes:
// it returns nothing the controller acts on (errors aside), so output never drives control.
#pragma once

#include <petscsys.h>

#include "solver/model/StateMeasures.hh"
#include "solver/stages/SolverStats.hh"
#include "utils/StateArchive.hh"

namespace compax {

template <int dim>
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // After every implicit step, every -explicit_output_every explicit steps and at the end of each
  // explicit stage. last: the state is at the end of the load.
  virtual PetscErrorCode record(const SolverStats &st, const typename StateMeasures<dim>::Values &v, bool last) = 0;
  // A checkpoint: the controller's archive of the run's state, to which the observer adds what it
  // has written so far (the rows, the field frames) and which it writes out; load: its part back
  // on restart.
  virtual PetscErrorCode checkpoint(StateArchive &a) { return 0; }
  virtual PetscErrorCode load(const StateArchive &a) { return 0; }
};

}  // namespace compax
