// The stage machine: which integrator advances the model, when it switches, and when the run
// stops. The whole control flow of a run is in StageController.cc; the integrators only take
// steps (QuasiStaticSolver::step, ExplicitSolver::step) and report what happened.
//
// Modes (-solver_mode):
// implicit: quasi-static Newton only (a lost static path stops the run with a diagnosis).
// explicit: central differences from t = 0 to the end (solver/stages/ExplicitSolver.hh).
// hybrid (default): the states Implicit, Stabilized and Explicit:
//
//   Implicit --lost path--> Stabilized --lost path--> Explicit (advance, settle) --Newton balances--> Implicit
//      ^                        |                          |
//      +--- dashpots idle ------+                          +--Newton fails--> Stabilized (or Explicit again)
//   Implicit --fracture event--> Explicit
//
// A load step is lost when it fails -hybrid_max_cutbacks times in a row, or would fall below
// -load_dt_min, or fails twice with a Newton correction more than 100 times the step's motion (a
// nearly singular tangent): an instability, a particle rearrangement, a fracture.
//
// Stabilized (-hybrid_stabilization η > 0): Newton with the model's dashpots on
// (Model::setStabilized), which carries it through instabilities that only need the motion of a
// mechanism to be damped (a buckling column, a particle sliding into a void) at the cost of Newton
// steps instead of thousands of explicit ones. It ends, after at least kStabMinSteps steps, at the
// first accepted step whose dashpot forces are below -hybrid_residual_tol of the rigid-body forces.
// A path lost again within kStabMinSteps plain steps of that is the same instability not yet
// passed: the next stage's minimum length is 4 times the last one's. In scenes with brittle
// particles only when -hybrid_stabilization is given: by default a crack's released energy belongs
// to the explicit stage.
//
// Explicit (a path lost with the dashpots on, or with none; or requested by a fracture event):
// the model continues from its last balanced state, at rest. First the rigid bodies move on at
// their prescribed rate across the step Newton could not take (mass-scaled so this takes
// -hybrid_advance_steps steps); then they are held while the damped motion settles, until the
// kinetic energy has decayed below -hybrid_kinetic_tol of the stored energy and the static
// residual is below -hybrid_residual_tol of the rigid-body forces; then Newton takes over from
// that state. A hand-back whose Newton solve fails goes to a stabilized stage
// (-hybrid_stabilized_handback) or on explicitly over twice the interval. A path lost again within
// -hybrid_recurrence_steps implicit steps of a hand-back is the same instability not yet passed (a
// mechanism such as a buckling column is in balance whenever it is held, so it settles at once,
// and Newton fails again one small step later): that stage carries the load -hybrid_span_growth
// times as far as the previous one. Every stage change is logged.
//
// Stop rules, checked after every recorded state: the energy guard (explicit stages), the target
// relative density (-stop_relative_density), the fragment count (-stop_fragments), the wall time (-load_max_wall_time) and the step
// count (-load_max_steps).
#pragma once

#include <petsctime.h>
#include <petscvec.h>

#include <array>
#include <string>
#include <vector>

#include "solver/model/StateMeasures.hh"
#include "solver/stages/EnergyGuard.hh"
#include "solver/stages/ExplicitSolver.hh"
#include "solver/stages/ImplicitDynamics.hh"
#include "solver/stages/QuasiStaticSolver.hh"
#include "solver/stages/StepObserver.hh"

namespace compax {

enum class SolverMode { Implicit, Explicit, Hybrid };
// What the hybrid does where the static path is lost (-hybrid_lost_path).
// Auto: per lost path, dynamic where cohesive links soften in the failed step (a crack runs),
// stabilized (then explicit) elsewhere.
enum class LostPathStage { Dynamic, Stabilized, Explicit, Auto };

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
  double kineticRatioMax = 0.05;  // E_kin / (E_strain + E_contact) above which an advance holds the load
  LostPathStage lostPath = LostPathStage::Stabilized;
  PetscBool stabilizationGiven = PETSC_FALSE; // -hybrid_stabilization set (brittle scenes need it)
  PetscBool stabilizedHandback = PETSC_TRUE;  // a settled state plain Newton cannot balance goes to a stabilised stage
};

// Checkpoints (-checkpoint_every, -checkpoint_wall_time): written at the start of a static load
// step, or between two steps of an explicit run, where the whole state is in the components (a
// hybrid run's explicit or dynamic stage keeps its loop's state on the stack: a run killed inside
// one restarts from the checkpoint before it and takes the stage again, the same way).
struct CheckpointSettings {
  PetscInt every = 0;     // accepted steps between checkpoints (0: off)
  double wallTime = 0.0;  // wall-time seconds between checkpoints (0: off)
};

// What the stop rules need beyond the load settings.
struct StopSettings {
  double targetDensity = 0.0;        // -stop_relative_density (0: off)
  PetscInt targetFragments = 0;      // -stop_fragments (0: off)
  std::vector<std::string> dieWalls;  // -die_walls (the density's die)
  PetscLogDouble start = 0.0;        // when the run started (the wall-time limit counts from it)
};

template <int dim>
class StageController {
 public:
  ~StageController();
  // -solver_mode, -hybrid_*, -explicit_* and -explicit_energy_tolerance.
  PetscErrorCode setFromOptions(MPI_Comm comm);
  // V0: initial velocity per dof (explicit mode; null: at rest). forceScale: E·L, the scale of
  // Newton's absolute tolerance.
  PetscErrorCode setup(Model<dim> *model, const LoadSettings &load, const StopSettings &stop, double forceScale,
                       Vec V0);
  // Runs the load to its end or to a stop rule, telling `observer` every recorded state. On a
  // solver error returns it, after the last recorded state.
  PetscErrorCode run(StepObserver<dim> &observer);
  // An event that releases energy (a fracture): after the current implicit step, the run switches
  // to an explicit stage over the next load step as if Newton had lost the path there (`why` is
  // logged). Ignored outside hybrid mode and during explicit stages.
  void requestExplicitStage(const std::string &why)
  {
    if (mode_ == SolverMode::Hybrid) pending_ = why;
  }
  const SolverStats &stats() const { return stats_; }
  void setCheckpoints(const CheckpointSettings &c) { ck_ = c; }
  // After setup: the state of a checkpoint (StateArchive.hh), from which run() continues.
  PetscErrorCode restore(const StateArchive &a);
  Vec solution() const { return model_->committed(); }
  SolverMode mode() const { return mode_; }
  void setMode(SolverMode m) { mode_ = m; }  // before setup
  const StateMeasures<dim> &measures() const { return measures_; }

 private:
  // The load-step state of the static stages.
  struct LoadStep {
    double t = 0.0, dt = 0.0;
    double dtGood = 0.0;  // the step before the failures began (the interval the path was lost on)
    int fails = 0;        // consecutive failed attempts of the current step
    // The last steps accepted after cut-backs, in a row (a ring; zero: none): a path can be lost
    // over several steps, each converging only after cut-backs and shorter than the one before
    // (see lostSpan).
    std::array<double, 5> recent{};
    int next = 0;
  };
  static constexpr int kStabMinSteps = 10;

  PetscErrorCode runStatic();
  PetscErrorCode runExplicit();
  PetscErrorCode failedStep(const StepResult &r);
  PetscErrorCode acceptedStep();
  void growStep(double &dt);
  void setStage(Stage s);
  void noteStaticUnbalance();
  void enterStabilizedStage();
  PetscErrorCode leaveStabilizedStage();
  PetscErrorCode explicitStage(const std::string &why, double span);
  double lostSpan() const;
  PetscErrorCode dynamicStage(const std::string &why, double dt, bool &carried);
  PetscErrorCode dynamicStep(double &dt, bool &converged);
  PetscErrorCode explicitStep(double tEnd);
  PetscErrorCode settled(bool &yes);
  PetscErrorCode record();
  PetscErrorCode applyStopRules();
  PetscErrorCode checkpoint();
  void requestedStop(const std::string &abandoned);

  Model<dim> *model_ = nullptr;
  StepObserver<dim> *observer_ = nullptr;
  QuasiStaticSolver<dim> qs_;
  ExplicitSolver<dim> ex_;
  ImplicitDynamics<dim> dyn_;
  ExplicitSettings exSet_;
  HybridSettings hy_;
  EnergyGuard guard_;
  StateMeasures<dim> measures_;
  typename StateMeasures<dim>::Values values_;  // of the last recorded state
  SolverMode mode_ = SolverMode::Hybrid;
  LoadSettings load_;
  StopSettings stopSet_;
  SolverStats stats_;
  LoadStep ls_;
  Vec V0_ = nullptr;
  std::string pending_;      // a requested switch (requestExplicitStage), empty: none
  int implicitSteps_ = 0;    // accepted implicit steps so far
  int handbackAt_ = -1;      // implicitSteps_ at the last hand-back to Newton (-1: none yet)
  double lastSpan_ = 0.0;    // load-time span the last explicit stage carried
  bool stabStages_ = false;  // the hybrid's stabilized stages are on
  int stabSteps_ = 0;        // accepted steps of the current stabilised stage
  int stabMin_ = kStabMinSteps;  // its minimum length
  int plainSince_ = -1;      // accepted plain steps since the last stabilised stage ended (-1: none)
  std::string lostPath_;     // where and why Newton last lost the path (the energy guard's message)
  CheckpointSettings ck_;
  int ckSteps_ = 0;          // stats_.steps at the last checkpoint (or restart)
  double ckTime_ = 0.0;      // PetscTime of the last checkpoint (or the start)
  bool restored_ = false;    // run() continues a checkpoint
};

}  // namespace compax
