#include "solver/stages/EnergyGuard.hh"

#include <cmath>

#include "utils/Format.hh"

namespace compax {

PetscErrorCode EnergyGuard::setFromOptions(MPI_Comm comm)
{
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "", "Energy balance of explicit stages", "solver");
  // 0.1: a tenth of the work done on the system unaccounted for. The largest error of a run we
  // trust is 4.3% (case 1, very coarse mesh, hybrid); the broken case-2 run jumped from 1% to 56%
  // within one output interval, so the bound separates the two with margin either way.
  PetscCall(PetscOptionsReal("-explicit_energy_tolerance",
                             "Stop when an explicit stage's energy_error exceeds this (after it has once "
                             "been at most half of it; 0: no check)",
                             nullptr, tol_, &tol_, nullptr));
  PetscOptionsEnd();
  PetscCheck(tol_ >= 0.0 && tol_ < 1.0 && std::isfinite(tol_), comm, PETSC_ERR_USER_INPUT,
             "-explicit_energy_tolerance = %s must be in [0, 1) (0: no check)", FormatReals({tol_}).c_str());
  PetscFunctionReturn(0);
}

void EnergyGuard::check(double energyError, bool explicitStage, double t, StopReason &stop)
{
  if (tol_ <= 0.0 || stop.set()) return;
  if (!armed_) {
    armed_ = energyError <= 0.5 * tol_;
    return;
  }
  if (!explicitStage || energyError <= tol_) return;
  stop = {StopReason::Kind::Failed, "energy balance lost at t = " + FormatReals({t}) + ": energy_error " +
                                      FormatReals({energyError}) + " exceeds -explicit_energy_tolerance " +
                                      FormatReals({tol_}) + ": work unaccounted for (the balance's terms are in history.csv)"};
}

}  // namespace compax
