// Creation of materials by name from the PETSc options database.
//
// A material called <name> is described by options with the prefix -mat_<name>_:
//   -mat_<name>_model      constitutive model, one of knownMaterialModels()
//   -mat_<name>_E          Young's modulus (MPa)              all models
//   -mat_<name>_nu         Poisson's ratio, in (-1, 0.5)      all models
//   -mat_<name>_density    mass density (t/mm^3)              all models
//   -mat_<name>_<key>      each further parameter of the model, as its spec declares it (for
//                          example von_mises: yield_stress, hardening_modulus; rankine:
//                          tensile_strength, fracture_energy); -help lists them all.
// Every parameter a model uses is required: a missing value is an error, never a silent default.
// All parameters of all models are queried for every material, so -help lists each of them and a
// parameter of another model (e.g. a yield stress left in the defaults table after switching the
// model to elastic on the command line) counts as used and is ignored rather than reported as an
// unknown option.
//
// Each model declares its own parameters (key, help, bound, representative value) and factory in a
// ModelSpec (materials/ModelSpec.hh) next to its class; the registry holds only the list of
// registered models, one line each in MaterialRegistry.cc. A parameter key shared by several models
// (E, nu, density) is one option with one help text.
#pragma once

#include <petscsys.h>

#include <memory>
#include <string>
#include <vector>

#include "materials/Material.hh"
#include "materials/ModelSpec.hh"

namespace compax {

// Collective on comm. On success mat holds the new material; on invalid input an error with
// PETSC_ERR_USER_INPUT and a message naming the material and the offending option is raised.
template <int dim>
PetscErrorCode CreateMaterial(MPI_Comm comm, const std::string &name, std::unique_ptr<Material<dim>> &mat);

// Model names accepted by -mat_<name>_model, in registration order.
std::vector<std::string> knownMaterialModels();

// The specs of the registered models, in registration order (the tests iterate over them).
template <int dim>
const std::vector<ModelSpec<dim>> &registeredMaterialModels();

}  // namespace compax
