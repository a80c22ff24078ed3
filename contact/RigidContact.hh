// Contact between particle surfaces and rigid bodies, integrated at Gauss points of the particle
// boundary faces against the bodies' analytic signed distance.
//
// The normal contact energy Π = Σ ∫Γ0 φ(x) dS (x the penetration, φ' = p the contact law) is
// differentiated exactly, so residual and tangent are consistent and the tangent is symmetric for
// frictionless contact. Pressures act per unit reference area (a penalty regularisation: resultant
// forces, which are what the run reports, are in exact equilibrium either way).
//
// Coulomb friction (bodies with -rigid_<name>_friction μ > 0) acts at the same Gauss points: the
// tangential traction comes from the regularised return map of contact/Friction.hh with the limit
// μ·p, p the normal pressure of the point. History per (face Gauss point, frictional body): the
// point's in-plane coordinates relative to the body and its tangential traction, both at the last
// accepted state. The slip increment of a trial state is the change of those coordinates (the
// body's motion subtracted), so every evaluation starts from the committed history and a rejected
// step is rolled back simply by not committing it. The tangent is the exact derivative, including
// ∂t/∂p·∂p/∂gap, and therefore unsymmetric.
//
// Normal damping (-contact_damping c > 0, contact/ContactLaw.hh AddDamping): the normal traction
// of a point in contact is max(0, p(x) + c (x − x_n)/Δt), x_n its penetration at the last accepted
// state (0 if it was not in contact then), Δt = t − t_n. The committed penetrations are stored per
// (body, face, Gauss point) by commit(), so, like the friction history, a rejected step is rolled
// back by not committing it. Coulomb's limit is μ times that total normal traction. The tangent
// gains c/Δt in the normal direction (exact, symmetric). At Δt <= 0 (the initial equilibration at
// the start time) there is no rate and the term is off.
#pragma once

#include <petscmat.h>

#include <cstdint>
#include <vector>

#include "utils/StateArchive.hh"
#include "contact/ContactLaw.hh"
#include "contact/Friction.hh"
#include "contact/RigidBody.hh"
#include "contact/SurfaceMesh.hh"

namespace compax {

template <int dim>
class RigidContact {
 public:
  using Vec = typename RigidBody<dim>::Vec;
  using TVec = typename RigidBody<dim>::TVec;

  struct Result {
    bool admissible = true;         // false: some point reached the halo barrier (x >= t)
    std::vector<Vec> bodyForce;     // force each body exerts on the particles
    std::vector<Vec> particleForce;  // the same per body and particle (body-major: b × particles + k)
    double maxPenetrationRatio = 0.0;
    std::vector<double> bodyPenetration;  // largest penetration per body (mm)
    double energy = 0.0;            // stored contact energy Σ∫φ
    int active = 0;                 // number of active Gauss points
    std::uint64_t signature = 0;    // hash of the active set (and of the stick/slip state)
    // Friction (zero without frictional bodies or before the first commit):
    int sticking = 0, slipping = 0;    // active points against frictional bodies, by state
    std::vector<int> bodySticking, bodySlipping;  // the same per body (0 for frictionless ones)
    double frictionDissipation = 0.0;  // dissipated in the increment from the committed state
    double frictionEnergy = 0.0;       // elastic energy of the tangential penalty, Σ∫|t|²/(2ε_T)
    // Damping (zero with c = 0): work of the damping traction over the increment from the committed
    // state, Σ∫ p_d (x − x_n) dS (c v_n² Δt where not clamped; >= 0 always); the part of the
    // incremental potential it adds beyond Σ∫φ (objective only); points where the clamp acts.
    double dampingDissipation = 0.0, dampingPotential = 0.0;
    int dampingClamped = 0;
  };

  // laws[k]: contact law of particle k against rigid bodies (k from that particle's E).
  // frictionPenalty: tangential penalty ε_T of friction relative to the normal stiffness k/t of
  // each particle's law (-contact_friction_penalty). damping: normal damping c (MPa·s/mm, >= 0;
  // 0: no damping storage or terms).
  // Stiffness probe: while on, evaluate adds to K (not to R or the result) the law's slope at
  // points open by less than the halo (solver/stages/StableTimeStep.hh: contacts about to form).
  void setProbe(bool on) { probe_ = on; }
  void setup(const SurfaceMesh *surface, const std::vector<RigidBody<dim>> *bodies,
             std::vector<ContactLaw> laws, double frictionPenalty = kDefaultFrictionPenalty,
             double damping = 0.0);

  // x: current node coordinates (dim per node). Adds to R (length dim*nodes) and K when given.
  // Friction is evaluated from the committed history; nothing is stored.
  PetscErrorCode evaluate(const double *x, double t, double *R, Mat K, Result &res) const;

  // Accepts the state x at time t: the friction history becomes that of x, and the dissipation of
  // the increment is added to the total. The first call also starts the history: before it there
  // is no accepted state to measure slip from, and friction is inactive. Call it with the initial
  // state (after setup) and after every accepted step. Without frictional bodies it does nothing.
  // With damping it also records the penetrations of x at t (commitDamping).
  PetscErrorCode commit(const double *x, double t);
  // The committed friction, damping and offset state (a checkpoint; StateArchive.hh).
  void save(StateArchive &a) const;
  PetscErrorCode load(const StateArchive &a);
  // Records the penetration of every face Gauss point against every body at x, t, and t, as the
  // committed state the damping rate is measured from. commit() calls it; call it alone for the
  // initial state (so friction history is not started). Without damping it does nothing.
  PetscErrorCode commitDamping(const double *x, double t);
  bool damped() const { return damping_ > 0.0; }
  // A face that joins (on) or leaves the contact surface at the committed state x, t (a crack
  // face released by fracture, or withdrawn again). A point of a joining face that is already in
  // a body's halo feels only the penetration beyond that one: the offset shrinks to the point's
  // penetration at each commit and ends once the point is out. Why: such a point did not press
  // in; with its whole penetration felt at once, the force of a point near the barrier does work
  // no tool did (measured on case 2 at f_t = 0.2 MPa: crack faces released beside a die wall put
  // 2.8 N mm/mm into the particles within seven explicit steps, 7% of the external work).
  // Particle contact treats released faces the same way (contact/ParticleContact.hh).
  void faceJoined(const double *x, double t, int f, bool on);
  // Frictional dissipation accumulated over the committed increments (N·mm per mm in 2D), and that
  // of the last committed increment.
  double frictionDissipation() const { return dissipation_; }
  double lastFrictionDissipation() const { return lastDissipation_; }
  bool frictional() const { return numFrictional_ > 0; }

  // Trial friction state of every active Gauss point against a frictional body at x, t (for
  // post-processing and tests: slip state and how close each point is to switching). Relative to
  // the committed history: right after commit(x, t) every point reads as sticking with its
  // committed traction (zero slip increment); Result says how the committed increment ended.
  struct FrictionSample {
    int face = 0, qp = 0, body = 0;
    double pressure = 0.0, dpdx = 0.0;  // normal traction at the point (law + damping) and its slope
    double limit = 0.0;                 // μ·p
    double trialNorm = 0.0;             // |t_tr|: sticking iff ≤ limit
    TVec traction = TVec::Zero();       // in the body's in-plane axes
    bool slipping = false;
  };
  void frictionStates(const double *x, double t, std::vector<FrictionSample> &out) const;

  // Largest fraction α in (0, 1] of the step du such that no Gauss point closes more than a
  // fraction `tau` of its remaining halo (halo law only: the barrier must never be crossed).
  double stepLimit(const double *x, const double *du, double t, double tau) const;

  // Post-processing at the nodes: contact width on each body (2D: length of the surface in
  // penetration, from the gap interpolated along each face; 3D: its area) and nodal contact
  // pressure.
  // perParticle (optional): the same per body and particle (body-major, as Result::particleForce).
  void widths(const double *x, double t, std::vector<double> &width, std::vector<double> *perParticle = nullptr) const;
  // Particles of the surface (those with faces): the range of SurfaceMesh::faceParticle.
  int numParticles() const { return numParticles_; }
  // p[n] = largest contact pressure at node n over all bodies; peak[b] = largest over body b.
  void nodalPressure(const double *x, double t, std::vector<double> &p, std::vector<double> *peak = nullptr) const;

 private:
  int numParticles_ = 0;
  // Broad phase: can face f touch body b at all? (nodes within one face size of the face)
  bool nearBody(const double *x, int f, int b, double t) const;

  // History of one (face Gauss point, frictional body) pair at the last accepted state.
  struct FrictionSlot {
    TVec xi = TVec::Zero();  // in-plane coordinates of the point relative to the body
    TVec t = TVec::Zero();   // tangential traction (zero if the point was not in contact)
  };
  const FrictionSlot &slot(int m, int f, int q) const
  {
    return slots_[((size_t)m * surf_->numFaces() + f) * surf_->nqp + q];
  }
  // Return map of Gauss point q of face f at xq against frictional body b (index m among the
  // frictional bodies), in contact with pressure p: the one computation evaluate, commit and
  // frictionStates share.
  FrictionPoint<dim - 1> frictionTrial(int m, int f, int q, int b, const Vec &xq, double t, double p) const;
  double tangentialPenalty(int f) const
  {
    const ContactLaw &law = laws_[surf_->faceParticle[f]];
    return frictionPenalty_ * law.k / law.t;
  }

  const SurfaceMesh *surf_ = nullptr;
  const std::vector<RigidBody<dim>> *bodies_ = nullptr;
  std::vector<ContactLaw> laws_;
  // Friction: only bodies with μ > 0 get an index and history; with none, nothing is allocated
  // and no friction code runs.
  double frictionPenalty_ = kDefaultFrictionPenalty;
  std::vector<int> frictionIndex_;  // per body: index among the frictional bodies, or −1
  int numFrictional_ = 0;
  std::vector<FrictionSlot> slots_;  // frictional body major, then face, then Gauss point
  bool historyStarted_ = false;      // false until the first commit
  double dissipation_ = 0.0, lastDissipation_ = 0.0;
  // Damping: c, and the committed penetrations (body major, then face, then Gauss point; empty
  // with c = 0) at time tN_.
  double damping_ = 0.0, tN_ = 0.0;
  std::vector<double> penN_;
  double committedPenetration(int b, int f, int q) const
  {
    return penN_[((size_t)b * surf_->numFaces() + f) * surf_->nqp + q];
  }
  // Offsets of released faces' points (faceJoined; body major, then face, then Gauss point;
  // empty until a face joins).
  std::vector<double> offset_;
  // The gap of Gauss point q of face f at xq against body b, as the contact law sees it: the
  // body's gap plus the point's offset. False if the point is not over the body.
  bool lawGap(int b, int f, int q, const Vec &xq, double t, double &g) const
  {
    if (!(*bodies_)[b].gap(xq, t, g)) return false;
    if (!offset_.empty()) g += offset_[((size_t)b * surf_->numFaces() + f) * surf_->nqp + q];
    return true;
  }
  // Coordinates of Gauss point q of face f at node coordinates x.
  Vec gaussPoint(const double *x, int f, int q) const
  {
    const int nfn = surf_->nfn;
    const int *fn = &surf_->faceNodes[(size_t)f * nfn];
    const double *N = &surf_->N[(size_t)q * nfn];
    Vec xq = Vec::Zero();
    for (int a = 0; a < nfn; ++a) xq += N[a] * Eigen::Map<const Vec>(&x[(size_t)fn[a] * dim]);
    return xq;
  }
  // Shrinks the offsets to the points' penetrations at the committed state x, t.
  void commitOffsets(const double *x, double t);
  // a = c/Δt at time t, or 0 (no damping terms) without damping or rate.
  double dampingRate(double t) const { return damping_ > 0.0 && t > tN_ ? damping_ / (t - tN_) : 0.0; }
  bool probe_ = false;
};

}  // namespace compax
