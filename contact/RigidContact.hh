// Contact between particle surfaces and rigid bodies, integrated at Gauss points of the particle
// boundary faces against the bodies' analytic signed distance.
//
// The normal contact energy Π = Σ ∫Γ0 φ(x) dS (x the penetration, φ' = p the contact law) is
// differentiated exactly, so residual and tangent are consistent and the tangent is symmetric for
// frictionless contact. Pressures act per unit reference area (a penalty regularisation: resultant
// forces, which are what the run reports, are in exact equilibrium either way).
#pragma once

#include <petscmat.h>

#include <cstdint>
#include <vector>

#include "contact/ContactLaw.hh"
#include "contact/RigidBody.hh"
#include "contact/SurfaceMesh.hh"

namespace compax {

template <int dim>
class RigidContact {
 public:
  using Vec = typename RigidBody<dim>::Vec;

  struct Result {
    bool admissible = true;         // false: some point reached the halo barrier (x >= t)
    std::vector<Vec> bodyForce;     // force each body exerts on the particles
    double maxPenetrationRatio = 0.0;
    std::vector<double> bodyPenetration;  // largest penetration per body (mm)
    double energy = 0.0;            // stored contact energy Σ∫φ
    int active = 0;                 // number of active Gauss points
    std::uint64_t signature = 0;    // hash of the active set
  };

  // laws[k]: contact law of particle k against rigid bodies (k from that particle's E).
  void setup(const SurfaceMesh *surface, const std::vector<RigidBody<dim>> *bodies,
             std::vector<ContactLaw> laws);

  // x: current node coordinates (dim per node). Adds to R (length dim*nodes) and K when given.
  PetscErrorCode evaluate(const double *x, double t, double *R, Mat K, Result &res) const;

  // Largest fraction α in (0, 1] of the step du such that no Gauss point closes more than a
  // fraction `tau` of its remaining halo (halo law only: the barrier must never be crossed).
  double stepLimit(const double *x, const double *du, double t, double tau) const;

  // Post-processing at the nodes: contact width on each body (length of the surface in
  // penetration, from the gap interpolated along each face) and nodal contact pressure.
  void widths(const double *x, double t, std::vector<double> &width) const;
  // p[n] = largest contact pressure at node n over all bodies; peak[b] = largest over body b.
  void nodalPressure(const double *x, double t, std::vector<double> &p, std::vector<double> *peak = nullptr) const;

 private:
  // Broad phase: can face f touch body b at all? (nodes within one face size of the face)
  bool nearBody(const double *x, int f, int b, double t) const;

  const SurfaceMesh *surf_ = nullptr;
  const std::vector<RigidBody<dim>> *bodies_ = nullptr;
  std::vector<ContactLaw> laws_;
};

}  // namespace compax
