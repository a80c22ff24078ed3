#include "solver/stages/LoadSettings.hh"

#include <cmath>
#include <utility>

#include "utils/Format.hh"
#include "utils/Options.hh"

namespace compax {

PetscErrorCode LoadSettings::setFromOptions(MPI_Comm comm)
{
  const char *kins[] = {"small", "finite"};
  PetscInt kin = kinematics == Kinematics::Small ? 0 : 1;
  PetscBool elsFlag = energy_linesearch ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "", "Load stepping and kinematics", "solver");
  PetscCall(PetscOptionsEList("-kinematics", "small strain, or finite strain (total Lagrangian)",
                              nullptr, kins, 2, kins[kin], &kin, nullptr));
  PetscCall(PetscOptionsReal("-load_t_end", "End of load time (0: last rigid-body history time)",
                             nullptr, t_end, &t_end, nullptr));
  PetscCall(PetscOptionsReal("-load_dt", "First load step (0: t_end/1000)", nullptr, dt, &dt, nullptr));
  PetscCall(PetscOptionsReal("-load_dt_min", "Smallest load step before giving up (0: 1e-6 t_end)",
                             nullptr, dt_min, &dt_min, nullptr));
  PetscCall(PetscOptionsReal("-load_dt_max", "Largest load step (0: t_end/10)", nullptr, dt_max, &dt_max,
                             nullptr));
  PetscCall(PetscOptionsReal("-load_grow", "Step growth factor after an easy step", nullptr, grow, &grow,
                             nullptr));
  PetscCall(PetscOptionsReal("-load_cutback", "Step reduction factor after a failed step", nullptr,
                             cutback, &cutback, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-load_easy_its", "Newton iterations at or below which a step is easy",
                            nullptr, easy_its, &easy_its, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-load_max_steps",
                            "Accepted load steps after which the run stops, all output written", nullptr,
                            max_steps, &max_steps, nullptr));
  PetscCall(PetscOptionsReal("-load_max_wall_time",
                             "Wall time (s) from start-up after which the run stops, within a Newton iteration or "
                             "an explicit sub-step, all output of the last accepted state written (0: off)", nullptr, max_wall_time, &max_wall_time, nullptr));
  PetscCall(PetscOptionsReal("-load_entry_factor",
                             "Shorten a step whose predicted penetration ratio exceeds this multiple "
                             "of the last accepted one (0: off)",
                             nullptr, entry_factor, &entry_factor, nullptr));
  PetscCall(PetscOptionsBool("-solver_energy_linesearch",
                             "Line search on the incremental potential (elastic + dissipated + contact "
                             "energy) instead of the residual norm",
                             nullptr, elsFlag, &elsFlag, nullptr));
  PetscCall(PetscOptionsReal("-load_entry_floor",
                             "Predicted penetration ratio always allowed by the entry control", nullptr,
                             entry_floor, &entry_floor, nullptr));
  PetscCall(PetscOptionsReal("-solver_regularization",
                             "Spring to the last accepted state, relative to E/L^2 per unit volume: "
                             "removes the rigid modes of floating particles",
                             nullptr, regularization, &regularization, nullptr));
  PetscCall(PetscOptionsReal("-solver_stabilization",
                             "Viscous stabilisation eta of quasi-static steps: a dashpot eta*E/L^2*V*t_end "
                             "from each node to its last accepted position; carries Newton through "
                             "instabilities (0: off; its work is D_damping)",
                             nullptr, stabilization, &stabilization, nullptr));
  PetscOptionsEnd();
  kinematics = kin == 0 ? Kinematics::Small : Kinematics::Finite;
  energy_linesearch = elsFlag;
  PetscCall(check(comm));
  PetscFunctionReturn(0);
}

PetscErrorCode LoadSettings::check(MPI_Comm comm) const
{
  PetscFunctionBeginUser;
  // 0 selects the automatic value of each load-stepping time; nan or inf would never finish.
  const std::pair<const char *, double> times[] = {
    {"-load_t_end", t_end}, {"-load_dt", dt}, {"-load_dt_min", dt_min}, {"-load_dt_max", dt_max}};
  for (const auto &[opt, v] : times) PetscCall(CheckNonNegative(comm, opt, v, " (0: automatic)"));
  PetscCheck(dt_min == 0.0 || dt_max == 0.0 || dt_max >= dt_min, comm, PETSC_ERR_USER_INPUT,
             "-load_dt_max = %s is below -load_dt_min = %s: no load step could be taken",
             FormatReal(dt_max).c_str(), FormatReal(dt_min).c_str());
  PetscCheck(grow >= 1.0 && std::isfinite(grow) && cutback > 0.0 && cutback < 1.0, comm, PETSC_ERR_USER_INPUT,
             "need 1 <= -load_grow < inf and 0 < -load_cutback < 1 (got %s and %s)", FormatReal(grow).c_str(),
             FormatReal(cutback).c_str());
  PetscCheck(easy_its >= 0, comm, PETSC_ERR_USER_INPUT, "-load_easy_its = %d must be non-negative", easy_its);
  PetscCheck(entry_factor >= 0.0 && entry_floor > 0.0, comm, PETSC_ERR_USER_INPUT,
             "need -load_entry_factor >= 0 and -load_entry_floor > 0");
  PetscCheck(max_steps >= 1, comm, PETSC_ERR_USER_INPUT, "-load_max_steps = %d must be at least 1", max_steps);
  PetscCall(CheckNonNegative(comm, "-load_max_wall_time", max_wall_time));
  PetscCall(CheckNonNegative(comm, "-solver_regularization", regularization));
  PetscCall(CheckNonNegative(comm, "-solver_stabilization", stabilization));
  PetscFunctionReturn(0);
}

}  // namespace compax
