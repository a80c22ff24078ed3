// What Model::setup takes from the settings of a run. Each part is read and checked by its owner
// (meshing/MeshSettings, contact/ContactSettings, solver/fracture/FractureSettings); the rest are
// values of the load stepping (solver/stages/LoadSettings), where their options and defaults are.
#pragma once

#include "contact/ContactSettings.hh"
#include "materials/Material.hh"
#include "meshing/MeshSettings.hh"
#include "solver/fracture/FractureSettings.hh"

namespace compax {

struct ModelSettings {
  MeshSettings mesh;
  ContactSettings contact;
  FractureSettings fracture;
  Kinematics kinematics = Kinematics::Finite;
  double regularization = 0.0;  // α of the springs to the last accepted state (-solver_regularization)
  double stabilization = 0.0;   // η of the node dashpots (-solver_stabilization)
  double t_end = 0.0;           // -load_t_end as given (0: the rigid bodies' last history time)
};

}  // namespace compax
