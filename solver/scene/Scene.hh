// A scene as plain data, read from the PETSc options database and validated before anything is
// built: particles and their materials, mesh settings, rigid bodies, contact, solver and output.
#pragma once

#include <petscsys.h>

#include <array>
#include <string>
#include <vector>

#include "contact/ContactLaw.hh"
#include "contact/Friction.hh"
#include "materials/Material.hh"

namespace compax {

struct TemplateMesh;

struct ParticleDesc {
  std::array<double, 3> center{0.0, 0.0, 0.0};
  double radius = 0.0;
  std::array<double, 3> velocity{0.0, 0.0, 0.0};  // initial velocity (mm/s; explicit stages)
  std::string material;
  // Hook for non-disc particle shapes: when set, the particle is this prebuilt mesh (in particle
  // coordinates, translated by center; its order must equal mesh.order) instead of a gmsh disc of
  // the given radius. Not read from options; the pointee must outlive the Discretization. radius
  // still sets the particle's length scale (regularisation, overlap checks): give a circumscribing
  // radius.
  const TemplateMesh *mesh = nullptr;
};

struct MeshSettings {
  double h_surface = 0.0;   // mm, element size on particle surfaces
  double h_interior = 0.0;  // mm, element size inside
  double grading_distance = 0.0;
  int order = 2;
  bool symmetric = true;
  bool diagonal_symmetry = false;  // also mirror about x = y (needs symmetric; DiscMeshParams)
  // 3D: element size at the spheres' poles (0, 0, ±R) within pole_radius of them (0: none;
  // SphereMeshParams).
  double h_pole = 0.0, pole_radius = 0.0;
  // The element size where contact happens, which the halo thickness is a fraction of.
  double contactSize() const { return h_pole > 0.0 ? h_pole : h_surface; }
};

struct ContactSettings {
  ContactLawType law = ContactLawType::Halo;
  double penalty = 1.0;  // k / E (E of the softer body in contact)
  double halo = 0.1;     // t / h_surface
  int quadrature = 0;    // Gauss points per face (0: order + 1)
  // Tangential (stick) penalty of Coulomb friction relative to the normal stiffness k/t (see
  // contact/Friction.hh for why 1).
  double friction_penalty = kDefaultFrictionPenalty;
  // Normal damping c (MPa·s/mm): traction c·v_n added to the law while in contact, v_n the rate of
  // penetration over the load step (contact/ContactLaw.hh AddDamping); 0: no damping terms.
  double damping = 0.0;
  bool self = false;     // faces of one particle may touch each other
  // Particle–particle weighting of the two half-passes (contact/ParticleContact.hh): false
  // "balanced" (each pass loads both surfaces with half weight), true "unbiased".
  bool unbiased = false;
  // Tangential regularisation of particle-particle contact relative to k/t (ParticleContact).
  double tangent_regularization = 1e-6;
  // Coulomb friction between particles per pair of materials (indices into Scene::materials),
  // nmat x nmat, symmetric; all zero: no friction terms are assembled.
  std::vector<double> particleFriction;
};

struct LoadSettings {
  Kinematics kinematics = Kinematics::Finite;
  double t_end = 0.0, dt = 0.0, dt_min = 0.0, dt_max = 0.0;
  double grow = 1.5, cutback = 0.5;
  int easy_its = 4, max_steps = 100000;
  double max_wall_time = 0.0;  // s; a run stops cleanly after the first step past it (0: off)
  double regularization = 1e-8;
  // Viscous stabilisation of quasi-static steps, η (0: off): Model's node dashpots.
  double stabilization = 0.0;
  double entry_factor = 3.0, entry_floor = 0.005;  // contact entry control (0: off)
  bool energy_linesearch = false;  // line search on the incremental potential instead of |R|
};

struct OutputSettings {
  std::string dir;
  int fields_every = 1;
  bool particle_forces = false;  // history.csv: each rigid body's force and contact area per particle
};

// A die: the rigid bodies whose particle-side half-planes bound it (solver/model/DieMeasures.hh).
struct DieSettings {
  std::vector<std::string> walls;     // -die_walls (empty: no die, no die columns)
  double stop_relative_density = 0.0;  // end the run when the relative density reaches it (0: off)
};

// Brittle particles (model rankine): the cohesive links between their elements.
struct FractureSettings {
  // α of the links' elastic stiffness K0 = α E/h (h the link's length): the links add about 1/α
  // of the elements' compliance, and the explicit stable step shrinks by about √α.
  double stiffness = 50.0;
};

struct Scene {
  std::string name;
  int dim = 2;
  std::vector<ParticleDesc> particles;
  std::vector<std::string> materials;  // every material defined in the options database
  std::vector<std::string> rigidBodies;
  MeshSettings mesh;
  ContactSettings contact;
  LoadSettings load;
  OutputSettings output;
  DieSettings die;
  FractureSettings fracture;

  // Reads and validates everything except the material parameters and rigid-body details, which
  // their own components read.
  PetscErrorCode setFromOptions(MPI_Comm comm);

 private:
  PetscErrorCode readParticles(MPI_Comm comm);
  PetscErrorCode checkParticles(MPI_Comm comm) const;
};

// Names <m> for which -mat_<m>_model is set in the options database.
PetscErrorCode DefinedMaterials(std::vector<std::string> &names);

}  // namespace compax
