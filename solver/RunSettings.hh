// The settings of one run, next to its scene: each component's own settings, read and checked by
// that component in the order -help lists them, after the scene, whose particles, materials and
// rigid bodies some of them depend on.
#pragma once

#include <petscsys.h>

#include "contact/ContactSettings.hh"
#include "meshing/MeshSettings.hh"
#include "solver/fracture/FractureSettings.hh"
#include "solver/model/DieSettings.hh"
#include "solver/model/ModelSettings.hh"
#include "solver/output/OutputSettings.hh"
#include "solver/scene/Scene.hh"
#include "solver/stages/LoadSettings.hh"

namespace compax {

struct RunSettings {
  MeshSettings mesh;
  ContactSettings contact;
  LoadSettings load;
  OutputSettings output;
  DieSettings die;
  FractureSettings fracture;

  // After scene.setFromOptions: the mesh sizes default from its smallest radius, friction is per
  // pair of its materials, the output directory is named after it and the die walls are among its
  // rigid bodies.
  PetscErrorCode setFromOptions(MPI_Comm comm, const Scene &scene);

  // What Model::setup uses of them.
  ModelSettings model() const;
};

}  // namespace compax
