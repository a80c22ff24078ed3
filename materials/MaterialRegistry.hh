// Creation of materials by name from the PETSc options database.
//
// A material called <name> is described by options with the prefix -mat_<name>_:
//   -mat_<name>_model              constitutive model, one of knownMaterialModels()
//   -mat_<name>_E                  Young's modulus (MPa)                      all models
//   -mat_<name>_nu                 Poisson's ratio, in (-1, 0.5)              all models
//   -mat_<name>_density            mass density (t/mm^3)                      all models
//   -mat_<name>_yield_stress       initial yield stress (MPa), > 0            von_mises
//   -mat_<name>_hardening_modulus  dσy/dε̄p (MPa), >= 0                       von_mises
//   -mat_<name>_tensile_strength   f_t of the cohesive links (MPa), > 0        rankine
//   -mat_<name>_fracture_energy    G_f per unit crack area (N·mm/mm²), > 0     rankine
// Every parameter a model uses is required: a missing value is an error, never a silent default.
// All parameters of all models are queried for every material, so -help lists each of them and a
// parameter of another model (e.g. a yield stress left in the defaults table after switching the
// model to elastic on the command line) counts as used and is ignored rather than reported as an
// unknown option.
//
// Models are rows of a table in MaterialRegistry.cc (model name, parameters it uses, factory);
// adding one means adding its parameters and one row there.
#pragma once

#include <petscsys.h>

#include <memory>
#include <string>
#include <vector>

#include "materials/Material.hh"

namespace compax {

// Collective on comm. On success mat holds the new material; on invalid input an error with
// PETSC_ERR_USER_INPUT and a message naming the material and the offending option is raised.
template <int dim>
PetscErrorCode CreateMaterial(MPI_Comm comm, const std::string &name, std::unique_ptr<Material<dim>> &mat);

// Model names accepted by -mat_<name>_model, in registration order.
std::vector<std::string> knownMaterialModels();

}  // namespace compax
