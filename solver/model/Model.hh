// The discrete mechanical system: particles (discretization, materials, point history), rigid
// bodies and contact. Evaluates the residual R(u; t) as the sum of its terms (cells, cohesive
// links, rigid contact, particle contact, node springs: solver/model/ResidualTerm.hh) and its
// tangent at load time t, and owns the committed/trial state so load steps can be accepted or
// rolled back. Built from a scene by ModelBuilder; its energy accounts are an EnergyLedger, its
// matrices' pattern a Sparsity.
#pragma once

#include <petscmat.h>

#include <memory>
#include <vector>

#include "utils/StateArchive.hh"
#include "contact/ParticleContact.hh"
#include "contact/RigidContact.hh"
#include "materials/Material.hh"
#include "solver/fem/Discretization.hh"
#include "solver/fracture/CohesiveZone.hh"
#include "solver/model/CellTerm.hh"
#include "solver/model/EnergyLedger.hh"
#include "solver/model/InertiaTerm.hh"
#include "solver/model/NodeSprings.hh"
#include "solver/model/Sparsity.hh"
#include "solver/model/SymmetryImage.hh"
#include "solver/model/SymmetryTerm.hh"
#include "solver/model/ModelSettings.hh"
#include "solver/scene/Scene.hh"

namespace compax {

template <int dim>
class ModelBuilder;

// Seconds spent in the evaluations so far: cells and links, contact (its search also in
// contactSearch).
struct ModelTimings {
  double assembly = 0.0, contact = 0.0, contactSearch = 0.0;
};

template <int dim>
class Model : private SurfaceListener {
 public:
  using BodyVec = typename RigidBody<dim>::Vec;

  // Builds the model of a scene (ModelBuilder).
  PetscErrorCode setup(MPI_Comm comm, const Scene &scene, const ModelSettings &settings);
  ~Model();

  // Residual and tangent at the trial time. A state past a halo barrier is flagged (not
  // admissible): the caller must reject it.
  PetscErrorCode residual(Vec U, Vec R);
  // Incremental potential of the step at U: Σ(ψ + Δ dissipation) + contact energy + regularizing
  // springs. R is its gradient, so it is the merit function of an energy line search.
  PetscErrorCode objective(Vec U, double &f);
  PetscErrorCode jacobian(Vec U, Mat K);
  // The tangent with the stiffness of contacts about to form (points open by less than the halo):
  // what an explicit step must be stable for. Leaves the evaluation results of a probe: evaluate
  // the residual again before using them.
  PetscErrorCode probeStiffness(Vec U, Mat K);
  // Largest fraction of the Newton update du (U + α du) that keeps every halo admissible.
  PetscErrorCode stepLimit(Vec U, Vec du, double tau, double &alpha);
  PetscErrorCode createVector(Vec *U) const { return disc_.createVector(U); }
  PetscErrorCode createMatrix(Mat *K) const { return sparsity_.createMatrix(K); }
  // Re-detect the face pairs that may touch (within a margin of the current geometry); `changed`
  // when the tangent's sparsity must grow to hold them (the matrix must then be recreated).
  PetscErrorCode updateContactPattern(Vec U, bool &changed);
  Sparsity<dim> &sparsity() { return sparsity_; }
  // Current coordinates x = X + u for an arbitrary displacement vector.
  PetscErrorCode currentCoordinates(Vec U, std::vector<double> &x) const;

  // Sets the load time of the next solve (and starts its contact chatter guard).
  void setTrialTime(double t)
  {
    time_ = t;
    if (particles_.active()) particles_.beginSolve();
  }
  double trialTime() const { return time_; }
  // Accept the trial state (after a converged step at the trial time): history, U_n, work.
  // reevaluate = false when the last evaluation was the residual at U itself (explicit steps: it
  // saves one evaluation per step).
  PetscErrorCode commit(Vec U, bool reevaluate = true);
  Vec committed() const { return Un_; }
  // The committed state of every part (a checkpoint at an accepted static step; StateArchive.hh).
  PetscErrorCode save(StateArchive &a) const;
  PetscErrorCode load(const StateArchive &a);
  double committedTime() const { return timeN_; }

  // Results of the last residual evaluation.
  const typename RigidContact<dim>::Result &contactResult() const { return contact_; }
  const typename ParticleContact<dim>::Result &particleContactResult() const { return pcontact_; }
  bool admissible() const { return contact_.admissible && pcontact_.admissible; }
  std::uint64_t activeSignature() const { return contact_.signature * 31u + pcontact_.signature; }
  // Largest penetration ratio over rigid and particle contacts.
  double maxPenetrationRatio() const
  {
    return std::max(contact_.maxPenetrationRatio, pcontact_.maxPenetrationRatio);
  }

  // The committed state: forces the bodies exert on the particles, in total and per body and
  // particle (body-major: b × particles + k).
  const std::vector<BodyVec> &bodyForce() const { return forceN_; }
  const std::vector<BodyVec> &particleForce() const { return particleForceN_; }
  // The committed forces of the symmetry planes on the particles (SymmetryTerm; none without
  // planes): supports like the rigid bodies, which they balance.
  const std::vector<BodyVec> &planeForce() const { return planeForceN_; }
  // Σ |force| over the rigid bodies and symmetry planes (N/mm): the scale of the static residual
  // tolerances.
  double bodyForceSum() const
  {
    double s = 0.0;
    for (const auto &f : forceN_) s += f.norm();
    for (const auto &f : planeForceN_) s += f.norm();
    return s;
  }
  // How the full model is reported from a reduced one (identity without symmetry planes).
  const SymmetryImage<dim> &image() const { return image_; }
  // Energies of the committed state (N·mm/mm).
  const EnergyLedger &energy() const { return ledger_; }
  double plasticDissipation() const { return cells_.plasticDissipation(); }
  double fractureDissipation() const { return cohesive_.active() ? cohesive_.dissipation() : 0.0; }
  // Everything contact has dissipated since the start: friction against rigid bodies and between
  // particles, and normal damping.
  double contactDissipation() const
  {
    return rigid_.frictionDissipation() + ledger_.particleFriction() + ledger_.dampingDissipation();
  }
  // Links that failed in the last accepted step (a fracture event, which hands over to the
  // explicit stage).
  int lastFailedLinks() const { return lastFailed_; }

  // The parts.
  const Discretization<dim> &disc() const { return disc_; }
  const std::vector<RigidBody<dim>> &bodies() const { return bodies_; }
  const CellTerm<dim> &cells() const { return cells_; }
  // The inertia of implicit dynamic steps (off in other stages).
  InertiaTerm &inertia() { return inertia_; }
  // The node springs (regularisation) and dashpots (stabilisation).
  NodeSprings<dim> &springs() { return springs_; }
  const NodeSprings<dim> &springs() const { return springs_; }
  const RigidContact<dim> &contact() const { return rigid_; }
  const ParticleContact<dim> &particleContact() const { return particles_; }
  // Fracture of brittle particles (inactive without them): the links and fragments.
  const CohesiveZone<dim> &fracture() const { return cohesive_; }
  int materialIndex(int particle) const { return particleMaterial_[particle]; }
  Kinematics kinematics() const { return cells_.kinematics(); }
  bool symmetricTangent() const { return symmetric_; }
  // Lumped (HRZ, positive) nodal mass per unit thickness: ρ times the node's lumped volume (t/mm).
  void lumpedMass(std::vector<double> &m) const;
  const ModelTimings &timings() const { return timings_; }
  // E·L² with E the stiffest material's modulus and L the extent of all particles (N·mm/mm): the
  // scale of energy round-off.
  double energyScale() const;

 private:
  friend class ModelBuilder<dim>;
  PetscErrorCode evaluate(Vec U, double *R, Mat K);
  // SurfaceListener: fracture's changes of the surface mesh.
  // At the committed state (the coordinates of the last evaluation, x_): rigid contact's offsets
  // for the face's points (RigidContact::faceJoined).
  void setFaceActive(int face, bool on) override
  {
    disc_.setFaceActive(face, on);
    rigid_.faceJoined(x_.data(), time_, face, on);
  }
  void setFaceBodies(std::vector<int> body) override { disc_.setFaceBodies(std::move(body)); }
  bool releaseAdmissible() override;

  Discretization<dim> disc_;
  std::vector<std::unique_ptr<Material<dim>>> materials_;
  std::vector<int> particleMaterial_;
  std::vector<RigidBody<dim>> bodies_;
  RigidContact<dim> rigid_;
  ParticleContact<dim> particles_;
  CohesiveZone<dim> cohesive_;
  CellTerm<dim> cells_;
  NodeSprings<dim> springs_;
  InertiaTerm inertia_;
  SymmetryTerm symmetry_;
  SymmetryImage<dim> image_;
  std::vector<int> planeAxis_;  // of each symmetry plane
  // The terms evaluate() runs, in order (the ones the scene has); the adaptors among them.
  std::vector<ResidualTerm *> terms_;
  std::vector<std::unique_ptr<ResidualTerm>> ownedTerms_;
  // Results of the last evaluation of the terms that are not always present.
  typename RigidContact<dim>::Result contact_;
  typename ParticleContact<dim>::Result pcontact_;
  typename CohesiveZone<dim>::Result cres_;
  Sparsity<dim> sparsity_;
  EnergyLedger ledger_;
  ModelTimings timings_;
  std::vector<double> x_;   // scratch: current coordinates
  std::vector<double> xn_;  // committed coordinates (friction slip)
  bool symmetric_ = true;
  int lastFailed_ = 0;
  Vec Un_ = nullptr;
  double time_ = 0.0, timeN_ = 0.0;
  std::vector<BodyVec> forceN_, particleForceN_, planeForceN_;
  std::vector<double> rwork_;  // scratch: the residual of a commit with symmetry planes
};

}  // namespace compax
