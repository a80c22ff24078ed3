// One additive part of the residual R(u; t) and its tangent: the cells, the cohesive links, rigid
// contact, particle contact, the node springs and dashpots. The model evaluates its terms in order
// (solver/model/Model.cc evaluate), and a scene holds only the terms it has (no cohesive links
// without brittle particles, no particle contact with one particle).
#pragma once

#include <petscmat.h>

namespace compax {

// The state a term is evaluated at.
struct TermInput {
  const double *x = nullptr;   // current coordinates X + u (dim per node)
  const double *u = nullptr;   // displacement
  const double *un = nullptr;  // committed displacement
  const double *xn = nullptr;  // committed coordinates (friction's slip; set where particles can meet)
  double t = 0.0, tn = 0.0;    // trial and committed load time
};

class ResidualTerm {
 public:
  // The part of the time split (summary.json) a term's evaluations count towards.
  enum class Account { Assembly, Contact, None };
  virtual ~ResidualTerm() = default;
  virtual Account account() const = 0;
  // Adds the term's forces to R and its tangent to K (ADD_VALUES, before the final assembly),
  // each when given.
  virtual PetscErrorCode evaluate(const TermInput &in, double *R, Mat K) = 0;
  // After K's final assembly.
  virtual PetscErrorCode assembled(Mat K) { return 0; }
  // The stiffness probe of explicit stages (Model::probeStiffness): while on, the term's tangent
  // includes stiffness about to engage (contacts about to form, links about to close).
  virtual void setProbe(bool on) {}
};

}  // namespace compax
