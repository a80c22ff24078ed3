// What the stages report: the stage a run is in, why it ended, and its counters.
#pragma once

#include <string>

namespace compax {

// The states of the stage machine (solver/stages/StageController.hh).
enum class Stage { Implicit, Stabilized, Explicit, Dynamic };
constexpr int kNumStages = 4;

// history.csv's `stage` column.
inline const char *StageName(Stage s)
{
  switch (s) {
    case Stage::Implicit: return "implicit";
    case Stage::Stabilized: return "stabilized";
    case Stage::Explicit: return "explicit";
    case Stage::Dynamic: return "dynamic";
  }
  return "unknown";
}

// Why a run ended. Completed: at the end of the load or at a target (text: which target, or
// empty); Stopped: at a user's limit (wall time, step count); Failed: a guard ended it (the energy
// balance); Error: a solver error (text: its diagnosis, or empty when the error carried it).
struct StopReason {
  enum class Kind { None, Completed, Stopped, Interrupted, Failed, Error };
  Kind kind = Kind::None;
  std::string text;

  bool set() const { return kind != Kind::None; }
  // The summary's stop_reason: "completed[: why]", "stopped: why", "interrupted: signal and time",
  // "failed: why", or the error.
  std::string str() const
  {
    switch (kind) {
      case Kind::None: return "";
      case Kind::Completed: return text.empty() ? "completed" : "completed: " + text;
      case Kind::Stopped: return "stopped: " + text;
      case Kind::Interrupted: return "interrupted: " + text;
      case Kind::Failed: return "failed: " + text;
      case Kind::Error: return text.empty() ? "error" : text;
    }
    return "";
  }
};

// The outcome of one step of a stage (QuasiStaticSolver::step, ExplicitSolver::step).
struct StepResult {
  bool converged = false;  // accepted and committed (implicit: balanced at t + dt)
  double shrink = 0.0;     // implicit, > 0: not solved, the predictor enters contact too deep: shorten the step by this factor
  bool singular = false;   // implicit: Newton failed with a correction far beyond the step's motion (nearly singular tangent)
  std::string reason;      // the diagnosis of a step that failed
};

// The numbers (plain data: a checkpoint saves them as they are), and the stop reason.
struct SolverCounts {
  int steps = 0, newtonIts = 0, linearIts = 0, cutbacks = 0;
  int entryReductions = 0;  // steps shortened before solving because a contact entered too deep
  int lastNewtonIts = 0, lastLinearIts = 0;
  double lastDt = 0.0;
  double solveTime = 0.0;  // seconds in linear solves (factorisation + triangular solves)
  Stage stage = Stage::Implicit;
  int explicitSteps = 0, stageSwitches = 0, explicitRejections = 0;
  int dynamicSteps = 0;  // accepted steps of implicit dynamic stages
  double kineticEnergy = 0.0;        // ½ vᵀMv of the last recorded state (0 in static stages)
  double initialKinetic = 0.0;       // ½ vᵀMv of the initial velocities (explicit runs)
  double momentum[3] = {0.0, 0.0, 0.0};  // Σ m v of the particles (explicit stages; t·mm/s per mm)
  double dampingDissipation = 0.0;   // energy removed by explicit-stage damping and backward Euler so far (N·mm/mm)
  double addedMassPercent = 0.0;     // mass scaling: added mass over the physical mass, in %
  double explicitTime = 0.0;         // seconds in explicit stages
  // Every change of stage, by transition: stageChanges[from][to] (Stage as index).
  int stageChanges[kNumStages][kNumStages] = {};
  // The forces on the particles beyond those of the static problem at the last step, as a 1-norm
  // over the dofs (N/mm): Newton's residual (implicit), the dashpots' forces (stabilized), inertia
  // and damping (explicit). The measure of whether a state is quasi-static (StateMeasures).
  double unbalancedForce = 0.0;
  double maxKineticRatio = 0.0;      // largest E_kin / (E_strain + E_contact) of the explicit rows
  int linearFallbacks = 0;           // load steps an iterative linear solver failed and the direct one solved
  int checkpoints = 0;               // written by this run
  double checkpointTime = 0.0;       // seconds writing them
};

struct SolverStats : SolverCounts {
  StopReason stop;
};

}  // namespace compax
