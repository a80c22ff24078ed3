// A scene as plain data, read from the PETSc options database and validated before anything is
// built: its dimension, particles and their materials, and the names of its rigid bodies. How it is
// meshed, loaded and recorded, and how its contacts act, are its components' own settings
// (solver/RunSettings.hh).
#pragma once

#include <petscsys.h>

#include <array>
#include <string>
#include <vector>

namespace compax {

struct TemplateMesh;

struct ParticleDesc {
  std::array<double, 3> center{0.0, 0.0, 0.0};
  double radius = 0.0;
  std::array<double, 3> velocity{0.0, 0.0, 0.0};  // initial velocity (mm/s; explicit stages)
  std::string material;
  // Hook for non-disc particle shapes: when set, the particle is this prebuilt mesh (in particle
  // coordinates, translated by center; its order must equal -mesh_order) instead of a gmsh disc of
  // the given radius. Not read from options; the pointee must outlive the Discretization. radius
  // still sets the particle's length scale (regularisation, overlap checks): give a circumscribing
  // radius.
  const TemplateMesh *mesh = nullptr;
};

struct Scene {
  std::string name;
  int dim = 2;
  std::vector<ParticleDesc> particles;
  std::vector<std::string> materials;  // every material defined in the options database
  std::vector<std::string> rigidBodies;

  // Reads and validates the scene; the material parameters and the rigid bodies' geometry and
  // motion are read by their own components (materials/, contact/RigidBody).
  PetscErrorCode setFromOptions(MPI_Comm comm);

  // The radius of the smallest particle (0 without particles): the scale of the automatic mesh
  // sizes.
  double smallestRadius() const;

 private:
  PetscErrorCode readParticles(MPI_Comm comm);
  PetscErrorCode checkParticles(MPI_Comm comm) const;
  PetscErrorCode checkRigidBodies(MPI_Comm comm) const;
};

// Names <m> for which -mat_<m>_model is set in the options database.
PetscErrorCode DefinedMaterials(std::vector<std::string> &names);

}  // namespace compax
