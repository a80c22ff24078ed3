#include "contact/ContactSettings.hh"

#include <cmath>

#include "utils/Format.hh"
#include "utils/Options.hh"

namespace compax {

PetscErrorCode ContactSettings::setFromOptions(MPI_Comm comm, const std::vector<std::string> &materials)
{
  const char *laws[] = {"halo", "linear"};
  const char *weightings[] = {"balanced", "unbiased"};
  PetscInt lawIndex = law == ContactLawType::Halo ? 0 : 1, weighting = unbiased ? 1 : 0;
  PetscBool selfFlag = self ? PETSC_TRUE : PETSC_FALSE;
  PetscReal muAll = 0.0;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "contact_", "Contact", "contact");
  PetscCall(PetscOptionsEList("-law", "Normal contact law: halo p = k x/(t-x), or linear p = (k/t) x",
                              nullptr, laws, 2, laws[lawIndex], &lawIndex, nullptr));
  PetscCall(PetscOptionsReal("-penalty", "Contact modulus k relative to Young's modulus E", nullptr,
                             penalty, &penalty, nullptr));
  PetscCall(PetscOptionsReal("-halo", "Halo thickness t relative to the surface element size",
                             nullptr, halo, &halo, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-quadrature", "Gauss points per surface face (0: order + 1, exact for the contact mass-like products)", nullptr,
                            quadrature, &quadrature, nullptr));
  PetscCall(PetscOptionsBool("-self", "Faces of one particle may touch each other (fragments)", nullptr,
                             selfFlag, &selfFlag, nullptr));
  PetscCall(PetscOptionsEList("-weighting",
                              "Particle-particle half-passes: balanced (each loads both surfaces, "
                              "action = reaction) or unbiased (each loads its slave, patch-test exact)",
                              nullptr, weightings, 2, weightings[weighting], &weighting, nullptr));
  unbiased = weighting == 1;
  PetscCall(PetscOptionsReal("-tangent_regularization",
                             "Spring on the tangential slip of each particle-particle contact point "
                             "over a load step, relative to k/t (holds frictionless rotations)",
                             nullptr, tangent_regularization, &tangent_regularization, nullptr));
  PetscCall(PetscOptionsReal("-friction", "Coulomb friction coefficient between particles (all pairs)",
                             nullptr, muAll, &muAll, nullptr));
  PetscCall(PetscOptionsReal("-friction_penalty",
                             "Tangential (stick) penalty of Coulomb friction relative to the normal "
                             "penalty stiffness k/t",
                             nullptr, friction_penalty, &friction_penalty, nullptr));
  PetscCall(PetscOptionsReal("-damping",
                             "Normal damping c: traction c*v added while in contact, v the penetration "
                             "rate over the load step (MPa s/mm; 0: off)",
                             nullptr, damping, &damping, nullptr));
  PetscOptionsEnd();
  PetscCall(CheckNonNegative(comm, "-contact_tangent_regularization", tangent_regularization));
  PetscCall(CheckPositive(comm, "-contact_friction_penalty", friction_penalty));
  PetscCall(CheckNonNegative(comm, "-contact_damping", damping));
  law = lawIndex == 0 ? ContactLawType::Halo : ContactLawType::Linear;
  self = selfFlag;
  PetscCheck(muAll >= 0.0 && std::isfinite(muAll), comm, PETSC_ERR_USER_INPUT,
             "-contact_friction = %g must be non-negative", (double)muAll);
  PetscCall(readPairFriction(comm, materials, muAll));
  PetscCall(check(comm));
  PetscFunctionReturn(0);
}

// Friction per material pair overrides the common value: -contact_friction_<a>_<b>.
PetscErrorCode ContactSettings::readPairFriction(MPI_Comm comm, const std::vector<std::string> &materials,
                                                 double muAll)
{
  const size_t nm = materials.size();
  PetscFunctionBeginUser;
  particleFriction.assign(nm * nm, muAll);
  PetscOptionsBegin(comm, "contact_friction_", "Friction between particle materials", "contact");
  for (size_t a = 0; a < nm; ++a)
    for (size_t b = a; b < nm; ++b) {
      // A pair is one pair in either order: -contact_friction_<a>_<b> or _<b>_<a>, not both.
      const std::string ab = "-" + materials[a] + "_" + materials[b], ba = "-" + materials[b] + "_" + materials[a];
      PetscReal mu = muAll, other = muAll;
      PetscBool set = PETSC_FALSE, setOther = PETSC_FALSE;
      PetscCall(PetscOptionsReal(ab.c_str(), "Coulomb friction coefficient between the two materials (either order)",
                                 nullptr, mu, &mu, &set));
      if (b != a) PetscCall(PetscOptionsReal(ba.c_str(), "Coulomb friction coefficient between the two materials "
                                             "(either order)", nullptr, other, &other, &setOther));
      PetscCheck(!(set && setOther), comm, PETSC_ERR_USER_INPUT,
                 "-contact_friction_%s and -contact_friction_%s name the same pair: give one", ab.c_str() + 1,
                 ba.c_str() + 1);
      if (setOther) mu = other;
      PetscCheck(mu >= 0.0 && std::isfinite(mu), comm, PETSC_ERR_USER_INPUT,
                 "-contact_friction_%s = %s must be non-negative", (setOther ? ba : ab).c_str() + 1,
                 FormatReal(mu).c_str());
      particleFriction[a * nm + b] = particleFriction[b * nm + a] = mu;
    }
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

PetscErrorCode ContactSettings::check(MPI_Comm comm) const
{
  PetscFunctionBeginUser;
  PetscCall(CheckPositive(comm, "-contact_penalty", penalty));
  PetscCall(CheckPositive(comm, "-contact_halo", halo));
  // The halo law pushes across the whole gap t·h_surface. Up to one surface element that is a
  // layer of the surface the mesh resolves (a soft one, t = 1, is what the Brazilian scenes' bearing
  // strips are); beyond it, particles push on each other from further away than their surfaces are
  // resolved and the contact is a cushion, not a contact: the forces came out 54% low at t = 5 and
  // 99.6% at 1000, each run "completed".
  PetscCheck(halo <= kMaxHalo, comm, PETSC_ERR_USER_INPUT,
             "-contact_halo = %s must be at most %s (one surface element, -mesh_h_surface): a thicker halo pushes "
             "across gaps wider than the mesh resolves the surfaces", FormatReal(halo).c_str(),
             FormatReal(kMaxHalo).c_str());
  // Gauss-Legendre rules exist for 1..6 points (solver/fem/ReferenceElement.cc).
  PetscCheck(quadrature >= 0 && quadrature <= 6, comm, PETSC_ERR_USER_INPUT,
             "-contact_quadrature = %d must be 0 (automatic) or 1..6", quadrature);
  PetscFunctionReturn(0);
}

}  // namespace compax
