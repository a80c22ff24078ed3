// Turns a scene into the model's components: materials, rigid bodies, the discretization (with
// the cohesive links of brittle particles), the cells' point state, contact, the node springs and
// dashpots, the tangent's pattern, and the list of residual terms the scene needs; then checks
// that the initial state is admissible.
#pragma once

#include <petscsys.h>

#include <vector>

#include "solver/model/ModelSettings.hh"
#include "solver/scene/Scene.hh"

namespace compax {

template <int dim>
class Model;

template <int dim>
class ModelBuilder {
 public:
  static PetscErrorCode Build(MPI_Comm comm, const Scene &scene, const ModelSettings &settings, Model<dim> &model);

 private:
  static PetscErrorCode Materials(MPI_Comm comm, const Scene &scene, Model<dim> &m);
  // brittle: per particle, whether its material fractures (its mesh is split into cohesive links).
  static PetscErrorCode Particles(MPI_Comm comm, const Scene &scene, const ModelSettings &settings, Model<dim> &m,
                                  std::vector<char> &brittle);
  static void Contact(const Scene &scene, const ModelSettings &settings, bool brittle, const std::vector<char> &split,
                      Model<dim> &m, double &pairMargin);
  static void Springs(const Scene &scene, const ModelSettings &settings, Model<dim> &m);
  // The symmetry planes: the constrained dofs, and the check of the rigid bodies against them.
  static PetscErrorCode Symmetry(MPI_Comm comm, const Scene &scene, const std::vector<char> &brittle, Model<dim> &m);
  static void Terms(Model<dim> &m);
  static PetscErrorCode InitialState(MPI_Comm comm, const Scene &scene, const ModelSettings &settings, Model<dim> &m);
  static bool SymmetricTangent(const Model<dim> &m);
};

}  // namespace compax
