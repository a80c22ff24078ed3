// Load stepping of the quasi-static stage (-load_*) and the settings of its Newton steps:
// kinematics, regularization, stabilization and line search. Model takes the kinematics,
// regularization and stabilization (ModelSettings), QuasiStaticSolver the rest.
#pragma once

#include <petscsys.h>

#include "materials/Material.hh"

namespace compax {

struct LoadSettings {
  Kinematics kinematics = Kinematics::Finite;
  double t_end = 0.0, dt = 0.0, dt_min = 0.0, dt_max = 0.0;
  double grow = 1.5, cutback = 0.5;
  int easy_its = 4, max_steps = 100000;
  double max_wall_time = 0.0;  // s from start-up; the run stops cleanly as it passes (0: off)
  double regularization = 1e-8;
  // Viscous stabilisation of quasi-static steps, η (0: off): Model's node dashpots.
  double stabilization = 0.0;
  double entry_factor = 3.0, entry_floor = 0.005;  // contact entry control (0: off)
  bool energy_linesearch = false;  // line search on the incremental potential instead of |R|

  // Reads and checks them; the times stay 0 (automatic) until the run knows the rigid bodies'
  // histories.
  PetscErrorCode setFromOptions(MPI_Comm comm);

 private:
  PetscErrorCode check(MPI_Comm comm) const;
};

}  // namespace compax
