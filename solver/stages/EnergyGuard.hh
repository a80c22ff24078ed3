// Stops a run whose explicit stage has lost its energy balance.
//
// The kinetic-energy test of the explicit stage (ExplicitSolver::step) catches an unstable
// increment: the motion then grows exponentially within a few steps. It does not catch energy
// that the contact law creates and damping removes again. Measured on case 2 with brittle
// particles at f_t = 200 MPa (docs/fracture.md): a burst of fragmentation pushed points deep into
// neighbouring bodies, contact pushed them out, the local damping absorbed the work, and the run
// went on to density 0.92 with D_damping 166 N mm/mm against W_ext 128 and energy_error 56-64%.
// Such a run's forces are not to be trusted: the guard ends it with a diagnosis.
//
// The balance is the one of history.csv (energy_error, solver/model/StateMeasures.hh). It is defined relative to the
// larger side, so it is 1 at the first rows of a run from rest; the guard arms once the error has
// been at most half the tolerance, and then checks every recorded row of an explicit stage
// (implicit steps have no damping to hide a defect in, and their error is that of the load-step
// quadrature).
#pragma once

#include <petscsys.h>

#include <string>

#include "solver/stages/SolverStats.hh"

namespace compax {

class EnergyGuard {
 public:
  // -explicit_energy_tolerance (0: off).
  PetscErrorCode setFromOptions(MPI_Comm comm);
  // After a recorded row: sets `stop` (if not already set) to a Failed reason when the balance is
  // lost.
  void check(double energyError, bool explicitStage, double t, StopReason &stop);
  double tolerance() const { return tol_; }
  bool armed() const { return armed_; }
  void setArmed(bool on) { armed_ = on; }  // a restart

 private:
  double tol_ = 0.1;
  bool armed_ = false;
};

}  // namespace compax
