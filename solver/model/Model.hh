// The discrete mechanical system: particles (discretization + materials + point history), rigid
// bodies and contact. Evaluates the residual R(u; t) = f_int − f_contact + f_reg and its tangent
// at load time t, and owns the committed/trial state so load steps can be accepted or rolled back.
#pragma once

#include <petscmat.h>

#include <memory>
#include <vector>

#include "contact/ParticleContact.hh"
#include "contact/RigidContact.hh"
#include "materials/Material.hh"
#include "solver/fem/CellKernels.hh"
#include "solver/fem/CellScatter.hh"
#include "solver/fracture/CohesiveZone.hh"
#include "solver/fem/Discretization.hh"
#include "solver/model/ModelSettings.hh"
#include "solver/scene/Scene.hh"

namespace compax {

template <int dim>
class Model {
 public:
  using BodyVec = typename RigidBody<dim>::Vec;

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
  PetscErrorCode createMatrix(Mat *K) const;
  // Matrices made from now on carry each particle's rigid-body modes as their near-null space
  // (what algebraic multigrid needs for elasticity; unused by direct solvers).
  void setNearNullSpace(bool on) { nearNullSpace_ = on; }
  PetscErrorCode createVector(Vec *U) const;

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
  // The node springs that remove the rigid-body modes of a static solve (off in explicit stages:
  // mass does that there, and the springs would be an external drag on the particles).
  void setRegularization(bool on) { regularize_ = on; }
  // Lumped (HRZ, positive) nodal mass per unit thickness: ρ times the node's lumped volume (t/mm).
  void lumpedMass(std::vector<double> &m) const;
  Vec committed() const { return Un_; }
  double committedTime() const { return timeN_; }

  // Largest fraction of the Newton update du (U + α du) that keeps every halo admissible.
  PetscErrorCode stepLimit(Vec U, Vec du, double tau, double &alpha);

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
  // Re-detect the face pairs that may touch (within a margin of the current geometry); `changed`
  // when the tangent's sparsity must grow to hold them (the matrix must then be recreated).
  PetscErrorCode updateContactPattern(Vec U, bool &changed);
  // Committed quantities for output.
  const std::vector<BodyVec> &bodyForce() const { return forceN_; }
  // The same per body and particle at the last accepted state (body-major: b × particles + k).
  const std::vector<BodyVec> &particleForce() const { return particleForceN_; }
  // Σ |force| over the rigid bodies (N/mm): the scale of the static residual tolerances.
  double bodyForceSum() const
  {
    double s = 0.0;
    for (const auto &f : forceN_) s += f.norm();
    return s;
  }
  double externalWork() const { return workN_; }
  double strainEnergy() const { return strainN_; }
  double contactEnergy() const { return contactEnergyN_; }
  double plasticDissipation() const;
  // Energy dissipated by friction against the rigid bodies since the start (N·mm/mm).
  double frictionDissipation() const { return rigid_.frictionDissipation(); }
  // Energy dissipated by normal contact damping (rigid and particle contact) since the start:
  // Σ over accepted steps of Σ∫ p_d (x − x_n) dS (N·mm/mm; 0 without -contact_damping).
  double dampingDissipation() const { return dampingN_; }
  // Work of the stabilising dashpots (-solver_stabilization) since the start (N·mm/mm).
  double stabilizationDissipation() const { return stabN_; }
  // Viscous stabilisation: the dashpot coefficient η (0: none; η·E/L²·V·T per node, see setup) and
  // whether the dashpots act (the hybrid controller's stabilised stages switch them).
  void setStabilization(double eta);
  void setStabilized(bool on) { stabilized_ = on && !stabCoef_.empty(); }
  bool stabilized() const { return stabilized_; }
  bool stabilizationAvailable() const { return !stabCoef_.empty(); }
  // |dashpot forces| (2-norm, N/mm) at the last evaluation.
  double stabilizationForce() const { return stabForce_; }
  // Everything contact has dissipated since the start: friction against rigid bodies and between
  // particles, and normal damping (N·mm/mm).
  double contactDissipation() const { return frictionDissipation() + particleFrictionN_ + dampingN_; }
  // Fracture of brittle particles (inactive without them): the links, fragments, and the links
  // that failed in the last accepted step (a fracture event, which hands over to the explicit
  // stage).
  const CohesiveZone<dim> &fracture() const { return cohesive_; }
  double fractureDissipation() const { return cohesive_.active() ? cohesive_.dissipation() : 0.0; }
  int lastFailedLinks() const { return lastFailed_; }
  const RigidContact<dim> &contact() const { return rigid_; }
  const ParticleContact<dim> &particleContact() const { return particles_; }
  const std::vector<RigidBody<dim>> &bodies() const { return bodies_; }
  const Discretization<dim> &disc() const { return disc_; }
  const PointStorage &points() const { return points_; }
  const Material<dim> &cellMaterial(int c) const { return *cellMaterial_[c]; }
  int materialIndex(int particle) const { return particleMaterial_[particle]; }
  Kinematics kinematics() const { return kin_; }
  bool symmetricTangent() const;
  // The cell tangent of the next evaluation into K goes straight into its value array
  // (-assembly_cached_positions, after one assembly of K's current pattern).
  PetscErrorCode cachedPositionsValid(Mat K, bool &yes) const { return scatter_.valid(K, yes); }
  // Current coordinates x = X + u for an arbitrary displacement vector.
  PetscErrorCode currentCoordinates(Vec U, std::vector<double> &x) const;

  // Time split (seconds) of the evaluations so far: cells, contact (its detection part also in
  // contactSearchTime).
  double assemblyTime = 0.0, contactTime = 0.0, contactSearchTime = 0.0;

 private:
  PetscErrorCode evaluate(Vec U, double *R, Mat K);

  Discretization<dim> disc_;
  std::vector<std::unique_ptr<Material<dim>>> materials_;
  std::vector<int> particleMaterial_;
  std::vector<const Material<dim> *> cellMaterial_;
  std::vector<RigidBody<dim>> bodies_;
  RigidContact<dim> rigid_;
  typename RigidContact<dim>::Result contact_;
  ParticleContact<dim> particles_;
  typename ParticleContact<dim>::Result pcontact_;
  CohesiveZone<dim> cohesive_;
  typename CohesiveZone<dim>::Result cres_;
  int lastFailed_ = 0;
  std::vector<std::pair<int, int>> pairs_;  // face pairs held in the tangent's sparsity
  std::vector<double> xn_;                  // committed coordinates (friction slip)
  double pairMargin_ = 0.0;
  static constexpr double kPatternSlack = 2.0;
  PointStorage points_;
  CellTotals cellTotals_;
  CellScatter scatter_;            // cell tangent entries' places in the matrix (-assembly_cached_positions)
  PetscBool cachedPositions_ = PETSC_TRUE;
  std::vector<double> regSpring_;  // per node: regularising spring stiffness
  std::vector<double> x_;          // scratch: current coordinates
  double regEnergy_ = 0.0;         // energy of the regularizing springs at the last evaluation
  std::vector<double> stabWeight_, stabCoef_;  // per node: E/L²·V, and the dashpot c (empty: off)
  double stabTime_ = 0.0;          // T of the dashpots (the load duration)
  bool stabilized_ = false;
  double stabForce_ = 0.0;
  double stabEnergy_ = 0.0;        // ½ Σ (c/Δt) Δu² at the last evaluation: half the dashpots' work
  double stabN_ = 0.0;             // dashpot work over the accepted steps
  Kinematics kin_ = Kinematics::Finite;
  Vec Un_ = nullptr;
  double time_ = 0.0, timeN_ = 0.0;
  std::vector<BodyVec> forceN_, particleForceN_;
  double workN_ = 0.0, strainN_ = 0.0, contactEnergyN_ = 0.0, dampingN_ = 0.0, particleFrictionN_ = 0.0;
  bool regularize_ = true;
  bool nearNullSpace_ = false;
  PetscErrorCode attachRigidBodyModes(Mat K) const;
};

}  // namespace compax
