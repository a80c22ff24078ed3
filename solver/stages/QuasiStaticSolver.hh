// Quasi-static Newton (PETSc SNES) over adaptive load steps of the rigid-body motion.
//
// Each step moves the rigid bodies to t + Δt, predicts the displacement by extrapolating the last
// increment, and solves R(u; t + Δt) = 0. Convergence means "residual small AND contact active set
// unchanged since the previous iterate" (a converged residual with a still-changing active set is a
// coincidence, not equilibrium). A line-search pre-check shortens any Newton step that would push a
// point past its halo barrier. Failed steps are rolled back and cut; easy steps grow.
#pragma once

#include <petscsnes.h>

#include <functional>
#include <string>

#include "solver/model/Model.hh"
#include "solver/stages/LoadSettings.hh"

namespace compax {

struct SolverStats {
  int steps = 0, newtonIts = 0, linearIts = 0, cutbacks = 0;
  int entryReductions = 0;  // steps shortened before solving because a contact entered too deep
  int lastNewtonIts = 0, lastLinearIts = 0;
  double lastDt = 0.0;
  double solveTime = 0.0;  // seconds in linear solves (factorisation + triangular solves)
  std::string stopReason;
  // Stages (solver/stages/StageController.hh): the current one, and what the explicit stages did.
  std::string stage = "implicit";
  int explicitSteps = 0, stageSwitches = 0, explicitRejections = 0;
  double kineticEnergy = 0.0;        // ½ vᵀMv of the last recorded state (0 in implicit stages)
  double initialKinetic = 0.0;       // ½ vᵀMv of the initial velocities (explicit runs)
  double momentum[3] = {0.0, 0.0, 0.0};  // Σ m v of the particles (explicit stages; t·mm/s per mm)
  double dampingDissipation = 0.0;   // energy removed by explicit-stage damping so far (N·mm/mm)
  double addedMassPercent = 0.0;     // mass scaling: added mass over the physical mass, in %
  double explicitTime = 0.0;         // seconds in explicit stages
};

// The stop reason of a run that an accepted step ended: "completed: <why>" for a target reached, or
// the reason itself when it says the run was stopped short of it (a user's wall-time or step limit:
// "stopped: ...") or failed (a guard: "failed: ...").
inline std::string StopReason(const std::string &stop)
{
  return stop.rfind("stopped: ", 0) == 0 || stop.rfind("failed: ", 0) == 0 ? stop : "completed: " + stop;
}

template <int dim>
class QuasiStaticSolver {
 public:
  ~QuasiStaticSolver();
  PetscErrorCode setup(Model<dim> *model, const LoadSettings &load, double forceScale);
  // Called after every accepted step; setting `stop` to a non-empty reason ends the run there (a
  // target reached, e.g. a relative density: a normal completion).
  using AcceptedFn = std::function<PetscErrorCode(const SolverStats &, std::string &stop)>;
  // Runs to t_end or until `accepted` asks to stop. Returns an error (after the last accepted step
  // was recorded) if the load step falls below its minimum.
  PetscErrorCode run(const AcceptedFn &accepted);
  // Where the static path is lost: instead of stopping when a step fails `maxCutbacks` times in a
  // row (or would fall below -load_dt_min), run() calls this handler (the hybrid controller's
  // explicit stage), which must leave the model committed at a later, settled state; a non-empty
  // `stop` ends the run there as a completion. dt: the load step that was tried before the
  // failures began (the interval the static path was lost on).
  using LostFn = std::function<PetscErrorCode(const std::string &why, double dt, std::string &stop)>;
  void setLostPathHandler(LostFn fn, int maxCutbacks)
  {
    lost_ = std::move(fn);
    lostCutbacks_ = maxCutbacks;
  }
  // Stabilised stages (hybrid): a lost path first switches the model's dashpots on
  // (Model::setStabilized) and retries the step as a `stabilized` stage; after at least
  // kStabMinSteps accepted steps, one whose dashpot forces are at most `returnTol` of the
  // rigid-body forces (the state balances without them) ends it. A path lost again within
  // kStabMinSteps plain steps of that is the same instability not yet passed: the next stage's
  // minimum length is 4 times the last one's. Only a path lost while stabilised goes to the
  // lost-path handler.
  void enableStabilizedStages(double returnTol)
  {
    stabStages_ = true;
    stabReturnTol_ = returnTol;
  }
  // Newton at the committed time from the committed state (a hand-back from an explicit stage):
  // commits the balanced state when it converges.
  PetscErrorCode resume(bool &ok);
  bool stabilizedStagesEnabled() const { return stabStages_; }
  // Starts a stabilised stage: the next load steps are taken with the dashpots on (a lost path, or
  // an explicit stage handing back a state Newton cannot balance without them).
  void enterStabilizedStage();
  const SolverStats &stats() const { return stats_; }
  SolverStats &stats() { return stats_; }
  SNES snes() const { return snes_; }
  Vec solution() const { return U_; }

 private:
  static PetscErrorCode FormFunction(SNES, Vec, Vec, void *);
  static PetscErrorCode FormJacobian(SNES, Vec, Mat, Mat, void *);
  static PetscErrorCode FormObjective(SNES, Vec, PetscReal *, void *);
  static PetscErrorCode PreCheck(SNESLineSearch, Vec, Vec, PetscBool *, void *);
  static PetscErrorCode Converged(SNES, PetscInt, PetscReal, PetscReal, PetscReal,
                                  SNESConvergedReason *, void *);
  PetscErrorCode equilibrate();
  PetscErrorCode solveAtCommittedTime(int itFactor, bool &ok, double &norm, SNESConvergedReason &reason);
  PetscErrorCode trySolve(double t, double dt, double dtPrev, bool &ok, double &shrink, std::string &why);

  Model<dim> *model_ = nullptr;
  LoadSettings load_;
  SNES snes_ = nullptr;
  Mat K_ = nullptr;
  Vec U_ = nullptr, dUprev_ = nullptr;
  SolverStats stats_;
  std::uint64_t lastSignature_ = 0;
  double fnorm0_ = 0.0;
  double committedRatio_ = 0.0;  // max penetration ratio of the last accepted state
  LostFn lost_;
  bool singular_ = false;  // the last failed solve's correction dwarfed the step's motion
  bool iterative_ = false;  // Krylov + algebraic multigrid instead of a direct factorization
  int lostCutbacks_ = 0;
  bool stabStages_ = false;
  double stabReturnTol_ = 0.0;
  static constexpr int kStabMinSteps = 10;
  int stabSteps_ = 0;          // accepted steps of the current stabilised stage
  int stabMin_ = kStabMinSteps;  // its minimum length
  int plainSince_ = -1;        // accepted plain steps since the last stabilised stage ended (-1: none)
};

}  // namespace compax
