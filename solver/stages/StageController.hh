// Which integrator advances the model, and when it switches (the hybrid controller).
//
// implicit: quasi-static Newton only (a lost static path stops the run with a diagnosis).
// explicit: central differences from t = 0 to the end (solver/stages/ExplicitSolver.hh).
// hybrid (default): quasi-static Newton; when a load step fails -hybrid_max_cutbacks times in a
// row, or would fall below -load_dt_min, or fails twice with a Newton correction more than 100
// times the step's motion (a nearly singular tangent), the static path is lost (an instability, a particle
// rearrangement, a fracture): the model continues explicitly from its last balanced state, at rest.
// First the rigid bodies move on at their prescribed rate across the step Newton could not take
// (mass-scaled so this takes -hybrid_advance_steps steps); then they are held while the damped
// motion settles, until the kinetic energy has decayed below -hybrid_kinetic_tol of the stored
// energy and the static residual is below -hybrid_residual_tol of the rigid-body forces; then
// Newton takes over from that state. A hand-back whose Newton solve fails goes on explicitly over
// twice the interval. A path lost again within -hybrid_recurrence_steps implicit steps of a
// hand-back is the same instability not yet passed (a mechanism such as a buckling column is in
// balance whenever it is held, so it settles at once, and Newton fails again one small step
// later): that stage carries the load -hybrid_span_growth times as far as the previous one. Every
// stage change is logged.
//
// Before any of that, a lost path is first retried as a stabilised stage (-hybrid_stabilization
// η > 0): Newton with the model's dashpots on (Model::setStabilization), which carries it through
// instabilities that only need the motion of a mechanism to be damped (a buckling column, a
// particle sliding into a void) at the cost of Newton steps instead of thousands of explicit ones;
// the stage ends at the first accepted step whose dashpot forces are below -hybrid_residual_tol
// of the rigid-body forces. Only a path lost with the dashpots on goes to the explicit stage. In
// scenes with brittle particles only when -hybrid_stabilization is given: by default a crack's
// released energy belongs to the explicit stage.
#pragma once

#include <petscvec.h>

#include "solver/stages/ExplicitSolver.hh"
#include "solver/stages/QuasiStaticSolver.hh"

namespace compax {

enum class SolverMode { Implicit, Explicit, Hybrid };

struct HybridSettings {
  int maxCutbacks = 3;        // failed attempts of one step before switching
  double kineticTol = 1e-4;   // E_kin / (E_strain + E_contact) to hand back
  double residualTol = 1e-2;  // |R| / Σ|rigid-body force| to hand back
  int advanceSteps = 500;     // explicit steps to carry the load across the failed step
  int minSteps = 50;          // settling steps at fixed load before a hand-back is tried
  double settleDamping = 0.0; // mass damping while settling, relative to omega_max
  int retryEvery = 2000;      // settling steps between Newton attempts when the motion persists
  int maxSteps = 200000;      // settling steps before giving up
  int recurrenceSteps = 5;    // implicit steps after a hand-back within which a lost path recurs
  double spanGrowth = 4.0;    // span of a recurring stage over the previous stage's
  double stabilization = 1e-6; // η of the stabilised stages (0: none, a lost path goes explicit)
  PetscBool stabilizationGiven = PETSC_FALSE; // -hybrid_stabilization set (brittle scenes need it)
  PetscBool stabilizedHandback = PETSC_TRUE;  // a settled state plain Newton cannot balance goes to a stabilised stage
};

template <int dim>
class StageController {
 public:
  ~StageController();
  PetscErrorCode setFromOptions(MPI_Comm comm);
  // V0: initial velocity per dof (explicit mode; null: at rest).
  PetscErrorCode setup(Model<dim> *model, const LoadSettings &load, double forceScale, Vec V0);
  using AcceptedFn = typename QuasiStaticSolver<dim>::AcceptedFn;
  // Records through `accepted` after every implicit step, every -explicit_output_every explicit
  // steps and at the end of each explicit stage.
  PetscErrorCode run(const AcceptedFn &accepted);
  // Hook for events that release energy (fracture, issue 6): after the current implicit step is
  // accepted, the run switches to an explicit stage over the next load step as if Newton had lost
  // the path there (`why` is logged). Ignored outside hybrid mode and during explicit stages.
  void requestExplicitStage(const std::string &why)
  {
    if (mode_ == SolverMode::Hybrid) pending_ = why;
  }
  const SolverStats &stats() const { return qs_.stats(); }
  Vec solution() const { return model_->committed(); }
  SolverMode mode() const { return mode_; }

 private:
  PetscErrorCode explicitRun(const AcceptedFn &accepted);
  PetscErrorCode explicitStage(const std::string &why, double span, const AcceptedFn &accepted, std::string &stop);
  PetscErrorCode settled(bool &yes);

  Model<dim> *model_ = nullptr;
  QuasiStaticSolver<dim> qs_;
  ExplicitSolver<dim> ex_;
  ExplicitSettings exSet_;
  HybridSettings hy_;
  SolverMode mode_ = SolverMode::Hybrid;
  LoadSettings load_;
  Vec V0_ = nullptr;
  std::string pending_;  // a requested switch (requestExplicitStage), empty: none
  int implicitSteps_ = 0;    // accepted implicit steps so far
  int handbackAt_ = -1;      // implicitSteps_ at the last hand-back to Newton (-1: none yet)
  double lastSpan_ = 0.0;    // load-time span the last explicit stage carried
};

}  // namespace compax
