// Contact between particles and with rigid bodies (-contact_*): the normal law and its penalty and
// halo, the face quadrature, friction (per pair of particle materials), damping and weighting.
#pragma once

#include <petscsys.h>

#include <string>
#include <vector>

#include "contact/ContactLaw.hh"
#include "contact/Friction.hh"

namespace compax {

struct ContactSettings {
  ContactLawType law = ContactLawType::Halo;
  double penalty = 1.0;  // k / E (E of the softer body in contact)
  double halo = 0.1;     // t / h_surface
  static constexpr double kMaxHalo = 1.0;  // the largest halo accepted (ContactSettings::check)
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
  // Coulomb friction between particles per pair of materials (indices into the material names
  // given to setFromOptions), nmat x nmat, symmetric; all zero: no friction terms are assembled.
  std::vector<double> particleFriction;

  // Reads and checks -contact_*, and -contact_friction_<a>_<b> for every pair of the materials
  // (the scene's, Scene::materials).
  PetscErrorCode setFromOptions(MPI_Comm comm, const std::vector<std::string> &materials);

 private:
  PetscErrorCode readPairFriction(MPI_Comm comm, const std::vector<std::string> &materials, double muAll);
  PetscErrorCode check(MPI_Comm comm) const;
};

}  // namespace compax
