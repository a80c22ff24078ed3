#include "solver/stages/StageController.hh"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "utils/Format.hh"
#include "utils/Options.hh"
#include "utils/StopSignals.hh"

namespace compax {

template <int dim>
StageController<dim>::~StageController()
{
  if (V0_) VecDestroy(&V0_);
}

template <int dim>
PetscErrorCode StageController<dim>::setFromOptions(MPI_Comm comm)
{
  const char *modes[] = {"implicit", "explicit", "hybrid"};
  PetscInt mode = (PetscInt)mode_;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "", "Solution stages: implicit, explicit, hybrid switching", "solver");
  PetscCall(PetscOptionsEList("-solver_mode",
                              "implicit (quasi-static Newton only), explicit (central differences only) "
                              "or hybrid (Newton, explicit where the static path is lost)",
                              nullptr, modes, 3, modes[mode], &mode, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-hybrid_max_cutbacks",
                            "Failed attempts of one load step before the hybrid controller switches to "
                            "the explicit stage", nullptr, hy_.maxCutbacks, &hy_.maxCutbacks, nullptr));
  PetscCall(PetscOptionsReal("-hybrid_kinetic_tol",
                             "Hand back to Newton when E_kin is below this fraction of the stored energy",
                             nullptr, hy_.kineticTol, &hy_.kineticTol, nullptr));
  PetscCall(PetscOptionsReal("-hybrid_residual_tol",
                             "... and the static residual below this fraction of the rigid-body forces",
                             nullptr, hy_.residualTol, &hy_.residualTol, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-hybrid_advance_steps",
                            "Explicit steps over which a hybrid stage advances the load across the "
                            "failed step (sets its mass scaling)", nullptr, hy_.advanceSteps,
                            &hy_.advanceSteps, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-hybrid_min_explicit_steps",
                            "Settling steps at fixed load before a hand-back to Newton is tried", nullptr,
                            hy_.minSteps, &hy_.minSteps, nullptr));
  PetscCall(PetscOptionsReal("-hybrid_settle_damping",
                             "Mass-proportional damping of the settling phase, as a fraction of omega_max",
                             nullptr, hy_.settleDamping, &hy_.settleDamping, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-hybrid_retry_every",
                            "Try Newton every N settling steps even when the motion has not decayed",
                            nullptr, hy_.retryEvery, &hy_.retryEvery, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-hybrid_max_explicit_steps",
                            "Settling steps of one stage before the run stops", nullptr, hy_.maxSteps,
                            &hy_.maxSteps, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-hybrid_recurrence_steps",
                            "A path lost again within this many implicit steps of a hand-back continues "
                            "the previous explicit stage's instability", nullptr, hy_.recurrenceSteps,
                            &hy_.recurrenceSteps, nullptr));
  PetscCall(PetscOptionsReal("-hybrid_span_growth",
                             "Load span of a recurring explicit stage relative to the previous stage's",
                             nullptr, hy_.spanGrowth, &hy_.spanGrowth, nullptr));
  PetscCall(PetscOptionsReal("-hybrid_stabilization",
                             "Dashpot coefficient eta of the stabilized stages that a lost path tries "
                             "before an explicit stage (as -solver_stabilization; 0: straight to explicit; "
                             "in scenes with brittle particles only when given)",
                             nullptr, hy_.stabilization, &hy_.stabilization, &hy_.stabilizationGiven));
  const char *remedies[] = {"dynamic", "stabilized", "explicit", "auto"};
  PetscInt remedy = (PetscInt)hy_.lostPath;
  PetscCall(PetscOptionsEList("-hybrid_lost_path",
                              "Stage that takes over where the static path is lost: dynamic (backward Euler with "
                              "inertia), stabilized (Newton with dashpots, then explicit), explicit, or auto "
                              "(dynamic where cohesive links soften in the failed step, else stabilized)",
                              nullptr, remedies, 4, remedies[remedy], &remedy, nullptr));
  hy_.lostPath = (LostPathStage)remedy;
  PetscCall(PetscOptionsReal("-hybrid_kinetic_ratio_max",
                             "An explicit stage's advance holds the load while its kinetic energy exceeds this "
                             "fraction of the stored energy (Abaqus' bound for quasi-static explicit analyses: a few "
                             "per cent; 0: off)",
                             nullptr, hy_.kineticRatioMax, &hy_.kineticRatioMax, nullptr));
  PetscCall(PetscOptionsBool("-hybrid_stabilized_handback",
                              "An explicit stage whose settled state plain Newton cannot balance hands it to a "
                              "stabilized stage (with stabilized stages; false: it goes on explicitly)",
                              nullptr, hy_.stabilizedHandback, &hy_.stabilizedHandback, nullptr));
  PetscOptionsEnd();
  mode_ = (SolverMode)mode;
  PetscCall(CheckNonNegative(comm, "-hybrid_stabilization", hy_.stabilization));
  PetscCall(CheckNonNegative(comm, "-hybrid_kinetic_ratio_max", hy_.kineticRatioMax));
  PetscCheck(hy_.recurrenceSteps >= 0, comm, PETSC_ERR_USER_INPUT,
             "-hybrid_recurrence_steps = %d must be non-negative", hy_.recurrenceSteps);
  PetscCheck(hy_.spanGrowth >= 1.0 && std::isfinite(hy_.spanGrowth), comm, PETSC_ERR_USER_INPUT,
             "-hybrid_span_growth = %s must be at least 1 and finite", FormatReals({hy_.spanGrowth}).c_str());
  PetscCheck(hy_.maxCutbacks >= 0, comm, PETSC_ERR_USER_INPUT, "-hybrid_max_cutbacks = %d must be non-negative",
             hy_.maxCutbacks);
  PetscCheck(hy_.kineticTol > 0.0 && hy_.residualTol > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-hybrid_kinetic_tol and -hybrid_residual_tol must be positive");
  PetscCheck(hy_.minSteps >= 1 && hy_.maxSteps >= hy_.minSteps, comm, PETSC_ERR_USER_INPUT,
             "need 1 <= -hybrid_min_explicit_steps <= -hybrid_max_explicit_steps");
  PetscCall(CheckNonNegative(comm, "-hybrid_settle_damping", hy_.settleDamping));
  PetscCheck(hy_.retryEvery >= 1, comm, PETSC_ERR_USER_INPUT, "-hybrid_retry_every = %d must be at least 1",
             hy_.retryEvery);
  PetscCheck(hy_.advanceSteps >= 1, comm, PETSC_ERR_USER_INPUT, "-hybrid_advance_steps = %d must be at least 1",
             hy_.advanceSteps);
  PetscCall(ExplicitSolver<dim>::ReadSettings(comm, exSet_));
  PetscCall(guard_.setFromOptions(comm));
  PetscOptionsBegin(comm, "checkpoint_", "Checkpoints for -restart", "solver");
  PetscCall(OptionsInt(PetscOptionsObject, "-every", "Write <output dir>/checkpoint.h5 every N accepted steps, at the start of the "
                            "next static step (explicit runs: every N explicit steps) (0: off)", nullptr, ck_.every, &ck_.every, nullptr));
  PetscCall(PetscOptionsReal("-wall_time", "... or after this many seconds of wall time since the last one (0: off)",
                             nullptr, ck_.wallTime, &ck_.wallTime, nullptr));
  PetscOptionsEnd();
  PetscCheck(ck_.every >= 0, comm, PETSC_ERR_USER_INPUT, "-checkpoint_every = %d must be non-negative",
             (int)ck_.every);
  PetscCall(CheckNonNegative(comm, "-checkpoint_wall_time", ck_.wallTime));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StageController<dim>::setup(Model<dim> *model, const LoadSettings &load, const StopSettings &stop,
                                           double forceScale, Vec V0)
{
  PetscReal v0 = 0.0;
  PetscFunctionBeginUser;
  // Only an explicit run starts from the initial velocities (runExplicit); implicit and hybrid
  // runs start at rest, quasi-statically.
  if (V0) PetscCall(VecNorm(V0, NORM_INFINITY, &v0));
  PetscCheck(mode_ == SolverMode::Explicit || v0 == 0.0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT,
             "-particles_velocity has no effect unless -solver_mode explicit (implicit and hybrid runs start at "
             "rest)");
  model_ = model;
  load_ = load;
  stopSet_ = stop;
  SetWallTimeLimit(stop.start, load.max_wall_time);
  PetscCall(qs_.setup(model, load, forceScale, &stats_));
  // Stabilised stages, unless -solver_stabilization already keeps the dashpots on throughout. In a
  // scene with brittle particles only when -hybrid_stabilization is given: by default the energy a
  // crack releases belongs to the explicit stage (its fragments fly and hit), which the dashpots
  // would absorb instead. A scene whose lost paths are mechanisms rather than cracks (a triaxial
  // cell whose frictionless packing rearranges; its brittle particles' failed links still request
  // explicit stages) asks for them.
  // With -hybrid_lost_path auto a crack goes to the dynamic stage, so the dashpots meet mechanisms
  // only, in any scene.
  const bool stabilizedPaths = (hy_.lostPath == LostPathStage::Stabilized &&
                                (!model->fracture().active() || hy_.stabilizationGiven)) ||
                               hy_.lostPath == LostPathStage::Auto;
  if (mode_ == SolverMode::Hybrid && hy_.stabilization > 0.0 && !model->springs().stabilized() && stabilizedPaths) {
    model->springs().setStabilization(hy_.stabilization);
    model->springs().setStabilized(false);
    stabStages_ = true;
  }
  // Hybrid stages are there to find the next static state: damped unless asked otherwise (local
  // damping 0.3 removes about half the kinetic energy of a free oscillation per cycle).
  PetscCall(ex_.setup(model, exSet_, mode_ == SolverMode::Hybrid ? 0.3 : 0.0, &stats_));
  PetscCall(dyn_.setup(model));
  if (V0) {
    PetscCall(VecDuplicate(V0, &V0_));
    PetscCall(VecCopy(V0, V0_));
  }
  PetscCall(measures_.setup(PetscObjectComm((PetscObject)model->committed()), stop.dieWalls, *model,
                            model->energyScale()));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StageController<dim>::run(StepObserver<dim> &observer)
{
  PetscFunctionBeginUser;
  observer_ = &observer;
  if (mode_ == SolverMode::Explicit) PetscCall(runExplicit());
  else PetscCall(runStatic());
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
// The static stages: load steps of Newton, plain (Implicit) or with the dashpots (Stabilized).

template <int dim>
PetscErrorCode StageController<dim>::runStatic()
{
  const double tEnd = load_.t_end;
  PetscFunctionBeginUser;
  PetscCall(PetscTime(&ckTime_));
  if (!restored_) {
    ls_ = LoadStep();
    ls_.t = model_->committedTime();
    ls_.dt = ls_.dtGood = load_.dt;
    PetscCall(qs_.begin());
    PetscCall(qs_.equilibrate());
    if (StopRequested()) {
      requestedStop(", before the first load step");
      PetscFunctionReturn(0);
    }
  }
  while (ls_.t < tEnd * (1.0 - 1e-12)) {
    PetscCall(checkpoint());
    PetscCheck(stats_.steps - stats_.explicitSteps < load_.max_steps, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED,
               "stopped after -load_max_steps = %d accepted steps at t = %g", load_.max_steps, ls_.t);
    ls_.dt = std::min(ls_.dt, tEnd - ls_.t);
    StepResult r;
    PetscCall(qs_.step(ls_.t, ls_.dt, r));
    if (!r.converged && StopRequested()) {
      requestedStop(", the load step to t = " + FormatReals({ls_.t + ls_.dt}) + " abandoned");
      PetscFunctionReturn(0);
    }
    if (r.shrink > 0.0) {
      stats_.entryReductions++;
      ls_.dt = std::max(ls_.dt * r.shrink, load_.dt_min);
      continue;
    }
    if (r.converged) PetscCall(acceptedStep());
    else PetscCall(failedStep(r));
    if (stats_.stop.set()) PetscFunctionReturn(0);
  }
  stats_.stop = {StopReason::Kind::Completed, ""};
  PetscFunctionReturn(0);
}

// The load span an explicit stage carries where the path is lost: the step before the failures
// began, or the longest of the last steps accepted after cut-backs, in a row, where that is longer
// (a step accepted without a cut-back ends such a row). Past a softening peak
// (the Brazilian disc as its links fail) Newton can still converge, after cut-backs, at steps each
// shorter than the last (measured: 9.8e-4, 5.5e-4, 1.8e-4, 5.2e-5, 1.5e-5, 8.2e-6 of the load),
// and the step it finally cannot take is then 100 times shorter than the interval the path was
// lost over; the stage's mass scaling, set by that span, made its increment 100 times shorter
// too (1.4e5 explicit steps for the last 1% of the load, against 2800).
template <int dim>
double StageController<dim>::lostSpan() const
{
  double span = ls_.dtGood;
  for (double dt : ls_.recent) span = std::max(span, dt);
  return span;
}

// A step Newton could not take: cut it, or (hybrid) change stage where the path is lost.
template <int dim>
PetscErrorCode StageController<dim>::failedStep(const StepResult &r)
{
  MPI_Comm comm = PetscObjectComm((PetscObject)model_->committed());
  PetscFunctionBeginUser;
  stats_.cutbacks++;
  if (ls_.fails++ == 0) ls_.dtGood = ls_.dt;
  const double next = ls_.dt * load_.cutback;
  // A nearly singular tangent on a second attempt: the path is lost, cutting on cannot help.
  const bool lost = mode_ == SolverMode::Hybrid &&
                    (ls_.fails > hy_.maxCutbacks || next < load_.dt_min || (r.singular && ls_.fails >= 2));
  // -hybrid_lost_path auto: a failed step whose links soften is a crack running, carried at the
  // physical mass (the Brazilian discs split so, where the stabilized and explicit stages do not).
  const bool crack = lost && hy_.lostPath == LostPathStage::Auto && model_->fracture().active() &&
                     model_->fracture().damageGrows();
  if (lost && stabStages_ && !model_->springs().stabilized() && !crack) {
    // First remedy: the same step again with the dashpots on (the cheap one: a stabilised step
    // costs what a Newton step costs, an explicit stage thousands of steps).
    PetscCall(PetscPrintf(comm,
                          "compax: t = %.6g: load step failed %d times (%s): the static path is lost, "
                          "switching to the stabilized stage\n", ls_.t, ls_.fails, r.reason.c_str()));
    enterStabilizedStage();
    ls_.dt = ls_.dtGood;
    ls_.fails = 0;
    PetscFunctionReturn(0);
  }
  if (lost) {
    std::ostringstream s;
    s << "load step at t = " << ls_.t << " failed " << ls_.fails << " times (" << r.reason << ")";
    lostPath_ = "t = " + FormatReals({ls_.t}) + ", " + r.reason.substr(0, r.reason.find(':'));
    if (model_->springs().stabilized()) s << " with the dashpots on";
    model_->springs().setStabilized(false);
    ls_.fails = 0;
    if (crack) s << ", cohesive links softening";
    if (hy_.lostPath == LostPathStage::Dynamic || crack) {
      bool carried;
      PetscCall(dynamicStage(s.str(), ls_.dtGood, carried));
      if (stats_.stop.set() || carried) PetscFunctionReturn(0);
      s << ", and the dynamic stage could not carry it";
    }
    PetscCall(explicitStage(s.str(), lostSpan()));
    if (stats_.stop.set()) PetscFunctionReturn(0);
    ls_.t = model_->committedTime();
    PetscCall(qs_.restartPredictor());
    ls_.dt = ls_.dtGood;
    ls_.fails = 0;
    PetscFunctionReturn(0);
  }
  if (next < load_.dt_min) {
    std::ostringstream s;
    s << "load step at t = " << ls_.t << " failed (" << r.reason << ") and the step " << next
      << " would fall below -load_dt_min = " << load_.dt_min;
    stats_.stop = {StopReason::Kind::Error, s.str()};
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED, "%s", s.str().c_str());
  }
  ls_.dt = next;
  PetscFunctionReturn(0);
}

// A step Newton took (committed): record it, apply the stop rules, then the stage transitions
// that follow an accepted step: a requested explicit stage, the end of a stabilized stage.
template <int dim>
PetscErrorCode StageController<dim>::acceptedStep()
{
  PetscFunctionBeginUser;
  if (ls_.fails > 0) {
    ls_.recent[ls_.next] = ls_.dt;
    ls_.next = (ls_.next + 1) % (int)ls_.recent.size();
  } else ls_.recent.fill(0.0);
  ls_.fails = 0;
  ls_.t += ls_.dt;
  stats_.steps++;
  stats_.lastDt = ls_.dt;
  noteStaticUnbalance();
  PetscCall(record());
  if (stats_.stop.set()) PetscFunctionReturn(0);
  if (stats_.stage == Stage::Implicit) implicitSteps_++;
  if (!pending_.empty() && stats_.stage == Stage::Implicit) {
    const std::string why = "requested: " + pending_;
    pending_.clear();
    PetscCall(explicitStage(why, stats_.lastDt));
    if (stats_.stop.set()) PetscFunctionReturn(0);
  }
  if (plainSince_ >= 0 && !model_->springs().stabilized()) plainSince_++;
  if (stabStages_ && model_->springs().stabilized() && ++stabSteps_ >= stabMin_) PetscCall(leaveStabilizedStage());
  if (model_->committedTime() != ls_.t) {
    // An explicit stage ran: go on from where it left the model.
    ls_.t = model_->committedTime();
    PetscCall(qs_.restartPredictor());
    PetscFunctionReturn(0);
  }
  growStep(ls_.dt);
  PetscFunctionReturn(0);
}

// Grow fast after trivial steps, moderately after easy ones; shrink after hard ones, so the
// iteration count stays near the easy target instead of drifting up to failures.
template <int dim>
void StageController<dim>::growStep(double &dt)
{
  const int its = stats_.lastNewtonIts;
  if (its <= load_.easy_its / 2) dt = std::min(dt * load_.grow * load_.grow, load_.dt_max);
  else if (its <= load_.easy_its) dt = std::min(dt * load_.grow, load_.dt_max);
  else if (its > load_.easy_its + 1) dt = std::max(dt / load_.grow, load_.dt_min);
}

// A static state is out of balance by what Newton left, and by the forces of the node springs and
// dashpots (the regularising springs carry the load of a particle the punch pushes before it
// touches anything else: its rigid-body forces then do not balance, measured at density 0.79 of
// case1_mesh_very_coarse).
template <int dim>
void StageController<dim>::noteStaticUnbalance()
{
  stats_.unbalancedForce = qs_.residualSumBound() + model_->springs().forceSum();
}

template <int dim>
void StageController<dim>::setStage(Stage s)
{
  if (s != stats_.stage) stats_.stageChanges[(int)stats_.stage][(int)s]++;
  stats_.stage = s;
}

// The next load steps are taken with the dashpots on (a lost path, or an explicit stage handing
// back a state Newton cannot balance without them).
template <int dim>
void StageController<dim>::enterStabilizedStage()
{
  stats_.stageSwitches++;
  setStage(Stage::Stabilized);
  model_->springs().setStabilized(true);
  stabMin_ = plainSince_ >= 0 && plainSince_ < kStabMinSteps ? 4 * stabMin_ : kStabMinSteps;
  stabSteps_ = 0;
}

// A stabilized stage ends at the first step (past its minimum length) that balances without the
// dashpots' help.
template <int dim>
PetscErrorCode StageController<dim>::leaveStabilizedStage()
{
  PetscFunctionBeginUser;
  const double fsum = model_->bodyForceSum();
  if (model_->springs().stabilizationForce() > hy_.residualTol * fsum) PetscFunctionReturn(0);
  plainSince_ = 0;
  model_->springs().setStabilized(false);
  setStage(Stage::Implicit);
  stats_.stageSwitches++;
  PetscCall(PetscPrintf(PetscObjectComm((PetscObject)model_->committed()),
                        "compax: t = %.6g: dashpot forces %.3g of the rigid-body forces, back to Newton\n", ls_.t,
                        model_->springs().stabilizationForce() / std::max(fsum, 1e-300)));
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
// The dynamic stage: backward-Euler steps with inertia (solver/stages/ImplicitDynamics.hh).

// One dynamic step from the committed state, of size dt or shorter (the contact entry control);
// not converged: dt is cut.
template <int dim>
PetscErrorCode StageController<dim>::dynamicStep(double &dt, bool &converged)
{
  PetscFunctionBeginUser;
  converged = false;
  for (;;) {
    dt = std::min(dt, load_.t_end - ls_.t);
    StepResult r;
    PetscCall(dyn_.prepare(dt));
    PetscCall(qs_.step(ls_.t, dt, r));
    if (r.shrink > 0.0) {
      stats_.entryReductions++;
      dt *= r.shrink;
      continue;
    }
    converged = r.converged;
    if (!converged) stats_.cutbacks++;
    PetscFunctionReturn(0);
  }
}

// Where the static path is lost, the particles move: inertia makes every step's Newton problem
// well posed (M/Δt² outweighs a negative stiffness once Δt is small enough), so the stage cuts its
// step until Newton converges, follows the snap-through at the steps its accuracy needs, and grows
// them again as backward Euler damps the motion out. It ends when the state is quasi-static again
// (inertia forces below -hybrid_residual_tol of the rigid-body forces and E_kin below
// -hybrid_kinetic_tol of the stored energy, twice in a row, at steps as long as the one that was
// lost). carried: false when even a step of
// 1e-3 -load_dt_min does not converge (the explicit stage takes over).
template <int dim>
PetscErrorCode StageController<dim>::dynamicStage(const std::string &why, double dt, bool &carried)
{
  MPI_Comm comm = PetscObjectComm((PetscObject)model_->committed());
  const double tEnd = load_.t_end, dtMin = 1e-3 * load_.dt_min, dtEntry = dt;
  int calm = 0, steps = 0;
  PetscFunctionBeginUser;
  carried = false;
  stats_.stageSwitches++;
  PetscCall(PetscPrintf(comm, "compax: t = %.6g: %s: the static path is lost, switching to the dynamic stage\n",
                        ls_.t, why.c_str()));
  setStage(Stage::Dynamic);
  PetscCall(dyn_.begin(qs_.lastIncrement(), qs_.lastStep()));
  while (ls_.t < tEnd * (1.0 - 1e-12)) {
    bool ok;
    PetscCall(dynamicStep(dt, ok));
    if (!ok && StopRequested()) {
      dyn_.end();
      setStage(Stage::Implicit);
      requestedStop(", the dynamic step to t = " + FormatReals({ls_.t + dt}) + " abandoned");
      PetscFunctionReturn(0);
    }
    if (!ok) {
      dt *= 0.25;
      if (dt >= dtMin) continue;
      dyn_.end();
      setStage(Stage::Implicit);
      PetscFunctionReturn(0);
    }
    PetscCall(dyn_.accepted(dt));
    ls_.t += dt;
    stats_.steps++;
    stats_.dynamicSteps++;
    stats_.lastDt = dt;
    stats_.kineticEnergy = dyn_.kineticEnergy();
    stats_.dampingDissipation += dyn_.stepDissipation();
    noteStaticUnbalance();
    stats_.unbalancedForce += dyn_.inertiaForce();
    PetscCall(record());
    if (stats_.stop.set()) break;
    ++steps;
    double loads = 0.0;
    for (const auto &f : model_->bodyForce()) loads += f.template lpNorm<1>();
    const double stored = model_->energy().strainEnergy() + model_->energy().contactEnergy();
    const bool quiet = dyn_.inertiaForce() <= hy_.residualTol * loads && dyn_.kineticEnergy() <= hy_.kineticTol * stored;
    // Quiet at a step as long as the one the static path was lost on: inertia no longer changes
    // that step's problem, so the static stage can take it again.
    calm = quiet && dt >= dtEntry * (1.0 - 1e-12) ? calm + 1 : 0;
    if (calm >= 2) break;
    // As the static stage grows its steps, but without its floor: a snap-through may need steps
    // far below -load_dt_min.
    const int its = stats_.lastNewtonIts;
    if (its <= load_.easy_its / 2) dt *= load_.grow * load_.grow;
    else if (its <= load_.easy_its) dt *= load_.grow;
    else if (its > load_.easy_its + 1) dt /= load_.grow;
    dt = std::min(dt, load_.dt_max);
  }
  dyn_.end();
  stats_.kineticEnergy = 0.0;
  carried = true;
  ls_.dt = dt;
  setStage(Stage::Implicit);
  if (!stats_.stop.set())
    PetscCall(PetscPrintf(comm, "compax: t = %.6g: quasi-static again after %d dynamic steps, back to Newton\n", ls_.t,
                          steps));
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
// The explicit stages.

template <int dim>
PetscErrorCode StageController<dim>::explicitStep(double tEnd)
{
  StepResult r;
  PetscFunctionBeginUser;
  PetscCall(ex_.step(tEnd, r));
  PetscCheck(r.converged, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED, "%s", r.reason.c_str());
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StageController<dim>::settled(bool &yes)
{
  PetscFunctionBeginUser;
  const double stored = model_->energy().strainEnergy() + model_->energy().contactEnergy();
  // The inertia forces against the loads, both as sums of magnitudes: a 2-norm of the unbalanced
  // force spread over many nodes passed while the rigid-body forces were out of balance by 2%
  // (the Brazilian disc, whose rigid motion on its bearing strips is far slower than the stage).
  double loads = 0.0;
  for (const auto &f : model_->bodyForce()) loads += f.template lpNorm<1>();
  yes = ex_.kineticEnergy() <= hy_.kineticTol * stored && stats_.unbalancedForce <= hy_.residualTol * loads;
  PetscFunctionReturn(0);
}

// One hybrid explicit stage: advance the load across `span`, settle, hand back to Newton (or to a
// stabilized stage, or advance further).
template <int dim>
PetscErrorCode StageController<dim>::explicitStage(const std::string &why, double span)
{
  MPI_Comm comm = PetscObjectComm((PetscObject)model_->committed());
  PetscFunctionBeginUser;
  stats_.stageSwitches++;
  const bool requested = why.rfind("requested", 0) == 0;
  PetscCall(PetscPrintf(comm, "compax: t = %.6g: %s%s, switching to the explicit stage\n",
                        model_->committedTime(), why.c_str(), requested ? "" : ": the static path is lost"));
  const double tEnd = load_.t_end;
  int total = 0;
  auto recordEvery = [&](bool force) -> PetscErrorCode {
    PetscFunctionBeginUser;
    // A stop request is met at the sub-step it arrives in: the state is recorded and the stop rules stop the run.
    if (force || total % exSet_.outputEvery == 0 || StopRequested()) PetscCall(record());
    PetscFunctionReturn(0);
  };
  // The increment of the stage: the first span (the step Newton could not take) in about
  // -hybrid_advance_steps steps. The mass is scaled for it (a stage in physical time would need
  // ~1e9 steps per second of load), which keeps the motion quasi-static as long as the bodies
  // cross a small part of an element per step. Held for the whole stage: a longer span takes more
  // steps, not a larger mass (measured on the case-1 mixture: scaling for each doubled span let the
  // kinetic energy grow with the span squared, to 1e4 times the strain energy).
  const double dtStage = span / hy_.advanceSteps;
  // The same instability again (see the header): carry the load further than last time, at the
  // same resolution (the increment stays that of the step Newton failed; a longer span costs steps).
  if (handbackAt_ >= 0 && implicitSteps_ - handbackAt_ <= hy_.recurrenceSteps)
    span = std::max(span, hy_.spanGrowth * lastSpan_);
  for (;;) {
    const double t0 = model_->committedTime(), tTarget = std::min(t0 + span, tEnd);
    PetscCall(ex_.begin(nullptr, dtStage));
    setStage(Stage::Explicit);
    int held = 0;
    bool holding = true;
    while (model_->committedTime() < tTarget * (1.0 - 1e-12)) {
      // Mass scaling keeps a stage quasi-static only while the kinetic energy stays a few per cent
      // of the stored energy (Abaqus' guidance): above that the load waits for it to decay. A
      // motion that does not decay with the load held (a loose bed rearranging stores next to
      // nothing: the jittered 5 x 5 bed at density 0.71 held E_kin at 6 times the bound for 200000
      // steps) gains nothing from waiting: after -hybrid_retry_every held steps in a row the
      // stage's load goes on, its rows marked not quasi-static as they are.
      const double stored = model_->energy().strainEnergy() + model_->energy().contactEnergy();
      const bool fast = hy_.kineticRatioMax > 0.0 && ex_.kineticEnergy() > hy_.kineticRatioMax * stored;
      held = fast && holding ? held + 1 : 0;
      if (held > hy_.retryEvery) {
        holding = false;
        held = 0;
        PetscCall(PetscInfo(nullptr, "hybrid: E_kin %g stayed above %g of the stored energy for %d held steps at t = %g: "
                            "the load goes on\n", ex_.kineticEnergy(), hy_.kineticRatioMax, hy_.retryEvery,
                            model_->committedTime()));
      }
      ex_.holdLoad(held > 0);
      PetscCall(explicitStep(tTarget));
      ++total;
      PetscCall(recordEvery(false));
      if (stats_.stop.set()) PetscFunctionReturn(0);
    }
    // Settle at the load reached (dynamic relaxation, damped), then hand back to Newton.
    ex_.holdLoad(true, hy_.settleDamping);
    for (int n = 1;; ++n) {
      PetscCall(explicitStep(tEnd));
      ++total;
      PetscCheck(n <= hy_.maxSteps, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED,
                 "explicit stage at t = %g did not settle within -hybrid_max_explicit_steps = %d steps "
                 "(kinetic energy %g)", model_->committedTime(), hy_.maxSteps, ex_.kineticEnergy());
      bool yes = false;
      if (n >= hy_.minSteps) PetscCall(settled(yes));
      // A motion that does not decay (measured on the case-1 mixture at density 0.83: the kinetic
      // energy held at ~0.2 N·mm/mm over 20000 settling steps while the energy balance drifted,
      // fed by the non-conservative forces of the smoothed contact normals) gets a Newton attempt
      // every -hybrid_retry_every steps: a balanced state may be near even so.
      if (yes || n % hy_.retryEvery == 0) break;
      PetscCall(recordEvery(false));
      if (stats_.stop.set()) break;
    }
    ex_.holdLoad(false);
    if (!stats_.stop.set()) PetscCall(recordEvery(true));
    PetscCall(ex_.end());
    if (stats_.stop.set() || model_->committedTime() >= tEnd * (1.0 - 1e-12)) break;
    bool ok;
    lastSpan_ = span;
    PetscCall(qs_.resume(ok));
    if (!ok && StopRequested()) {
      requestedStop(", the hand-back to Newton abandoned");
      PetscFunctionReturn(0);
    }
    if (ok) {
      handbackAt_ = implicitSteps_;
      PetscCall(PetscPrintf(comm, "compax: t = %.6g: settled after %d explicit steps, back to Newton\n",
                            model_->committedTime(), total));
      // The balanced state Newton handed back is a row of its own: history.csv shows every change
      // of stage, also when the next load step loses the path again at once.
      setStage(Stage::Implicit);
      noteStaticUnbalance();
      PetscCall(record());
      break;
    }
    // Newton cannot balance the settled state. With stabilised stages, hand it to one: the next
    // load steps take the dashpots' support, which a packing that is still rearranging needs (its
    // soft mode leaves plain Newton nothing to converge to), at a Newton step's cost. Going on
    // explicitly at the failed step's increment instead crawled: on case1_mesh_fine, 33000 steps
    // (415 s) carried the load 0.011 of its span past t = 0.154 without a hand-back. The load has
    // advanced by at least one span, so a stabilised step that fails again comes back here later.
    if (hy_.stabilizedHandback && stabStages_) {
      handbackAt_ = implicitSteps_;
      enterStabilizedStage();
      PetscCall(PetscPrintf(comm, "compax: t = %.6g: after %d explicit steps, back to the stabilized stage\n",
                            model_->committedTime(), total));
      PetscFunctionReturn(0);
    }
    // Otherwise go further explicitly.
    PetscCall(PetscInfo(nullptr, "hybrid: Newton did not converge from the explicit state at t = %g\n",
                        model_->committedTime()));
    span *= 2.0;
  }
  setStage(Stage::Implicit);
  PetscFunctionReturn(0);
}

// -solver_mode explicit: one explicit stage from the initial velocities to the end of the load.
template <int dim>
PetscErrorCode StageController<dim>::runExplicit()
{
  const double tEnd = load_.t_end;
  PetscFunctionBeginUser;
  PetscCall(PetscTime(&ckTime_));
  if (!restored_) {
    PetscCall(ex_.begin(V0_));
    stats_.stage = Stage::Explicit;  // the run's only stage, not a change
    stats_.initialKinetic = ex_.kineticEnergy();
  }
  while (model_->committedTime() < tEnd * (1.0 - 1e-12)) {
    // Between two steps (-checkpoint_every counts explicit steps here): the integrator's whole
    // state is its members then (ExplicitSolver::save).
    PetscCall(checkpoint());
    PetscCall(explicitStep(tEnd));
    const bool last = model_->committedTime() >= tEnd * (1.0 - 1e-12);
    if (stats_.explicitSteps % exSet_.outputEvery == 0 || last || StopRequested()) {
      PetscCall(record());
      if (stats_.stop.set()) PetscFunctionReturn(0);
    }
  }
  stats_.stop = {StopReason::Kind::Completed, ""};
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
// Recording and the stop rules.

template <int dim>
PetscErrorCode StageController<dim>::record()
{
  PetscFunctionBeginUser;
  const StageEnergies energies{stats_.kineticEnergy, stats_.initialKinetic, stats_.dampingDissipation,
                               stats_.unbalancedForce};
  PetscCall(measures_.compute(*model_, energies, values_));
  if (stats_.stage == Stage::Explicit) stats_.maxKineticRatio = std::max(stats_.maxKineticRatio, values_.kineticRatio);
  PetscCall(observer_->record(stats_, values_, model_->committedTime() >= load_.t_end * (1 - 1e-12)));
  PetscCall(applyStopRules());
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StageController<dim>::applyStopRules()
{
  StopReason &stop = stats_.stop;
  const double t = model_->committedTime();
  PetscFunctionBeginUser;
  guard_.check(values_.energy.error, stats_.stage == Stage::Explicit, t, stop);
  // The explicit stage the guard stopped was entered where Newton failed; a solver that cannot
  // converge (-snes_max_it 0, -pc_type jacobi) fails everywhere and sends every step there, so the
  // message says where and why Newton failed, and which options decide it.
  if (stop.kind == StopReason::Kind::Failed && !lostPath_.empty())
    stop.text += "; the explicit stage took over where Newton failed (" + lostPath_ +
                 "): the solver options (-snes_max_it, -ksp_type, -pc_type) decide where it does";
  if (stop.set()) PetscFunctionReturn(0);
  // A fracture event releases energy the static path cannot follow: hand over to the explicit
  // stage (ignored in other modes and during explicit stages).
  if (model_->lastFailedLinks() > 0 && stats_.stage == Stage::Implicit)
    requestExplicitStage(std::to_string(model_->lastFailedLinks()) + " cohesive links failed at t = " +
                         FormatReals({t}));
  const double target = stopSet_.targetDensity;
  if (target > 0.0 && values_.die.relativeDensity >= target) {
    char why[128];
    std::snprintf(why, sizeof(why), "relative density %.6g reached -stop_relative_density %s",
                  values_.die.relativeDensity, FormatReals({target}).c_str());
    stop = {StopReason::Kind::Completed, why};
  }
  const PetscInt pieces = model_->fracture().numFragments();
  if (!stop.set() && stopSet_.targetFragments > 0 && model_->fracture().active() && pieces >= stopSet_.targetFragments)
    stop = {StopReason::Kind::Completed, "brittle particles in " + std::to_string(pieces) +
                                             " pieces reached -stop_fragments " + std::to_string(stopSet_.targetFragments)};
  if (!stop.set()) requestedStop("");
  if (!stop.set() && stats_.stage == Stage::Implicit && stats_.steps - stats_.explicitSteps >= load_.max_steps)
    stop = {StopReason::Kind::Stopped,
            "-load_max_steps " + std::to_string(load_.max_steps) + " accepted steps at t = " + FormatReals({t})};
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
// Checkpoints and restarts.

// At the start of a static load step (or of an explicit run's step), when -checkpoint_every accepted
// steps or -checkpoint_wall_time seconds have passed since the last one: the state of every
// component, then fresh matrices (see QuasiStaticSolver::rebuildMatrix: the restarted run makes the
// same ones).
template <int dim>
PetscErrorCode StageController<dim>::checkpoint()
{
  PetscLogDouble now, t1;
  PetscFunctionBeginUser;
  if (stats_.steps == ckSteps_ || (ck_.every <= 0 && ck_.wallTime <= 0.0)) PetscFunctionReturn(0);
  PetscCall(PetscTime(&now));
  const bool due = (ck_.every > 0 && stats_.steps - ckSteps_ >= ck_.every) ||
                   (ck_.wallTime > 0.0 && now - ckTime_ >= ck_.wallTime);
  if (!due) PetscFunctionReturn(0);
  StateArchive a;
  PetscCall(model_->save(a));
  PetscCall(qs_.save(a));
  PetscCall(ex_.save(a));
  a.put("controller.load_step", ls_);
  a.put("controller.pending", pending_);
  a.put("controller.ints", std::vector<int>{implicitSteps_, handbackAt_, stabSteps_, stabMin_, plainSince_});
  a.put("controller.last_span", lastSpan_);
  a.put("controller.values", values_);
  a.put("controller.stats", static_cast<const SolverCounts &>(stats_));
  a.put("controller.guard_armed", guard_.armed());
  a.put("controller.max_work", measures_.maxWork());
  PetscCall(observer_->checkpoint(a));
  PetscCall(qs_.rebuildMatrix());
  PetscCall(ex_.dropMatrix());
  ckSteps_ = stats_.steps;
  PetscCall(PetscTime(&t1));
  ckTime_ = t1;
  stats_.checkpoints++;
  stats_.checkpointTime += t1 - now;
  PetscCall(PetscInfo(nullptr, "checkpoint at step %d, t = %g: %zu bytes in %g s\n", stats_.steps, ls_.t, a.bytes(),
                      t1 - now));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StageController<dim>::restore(const StateArchive &a)
{
  std::vector<int> ints;
  bool armed;
  double maxWork;
  PetscFunctionBeginUser;
  PetscCall(model_->load(a));
  PetscCall(qs_.load(a));
  PetscCall(ex_.load(a));
  PetscCall(a.get("controller.load_step", ls_));
  PetscCall(a.get("controller.pending", pending_));
  PetscCall(a.get("controller.ints", ints, 5));
  implicitSteps_ = ints[0], handbackAt_ = ints[1], stabSteps_ = ints[2], stabMin_ = ints[3], plainSince_ = ints[4];
  PetscCall(a.get("controller.last_span", lastSpan_));
  PetscCall(a.get("controller.values", values_));
  SolverCounts &counts = stats_;
  PetscCall(a.get("controller.stats", counts));
  PetscCall(a.get("controller.guard_armed", armed));
  guard_.setArmed(armed);
  PetscCall(a.get("controller.max_work", maxWork));
  measures_.setMaxWork(maxWork);
  // The matrices the writing run made right after its checkpoint.
  PetscCall(qs_.rebuildMatrix());
  PetscCall(ex_.dropMatrix());
  ckSteps_ = stats_.steps;
  restored_ = true;
  PetscFunctionReturn(0);
}

// A stop signal (utils/StopSignals.hh: status "interrupted") or the wall-time limit (a user limit:
// "stopped"), after the last recorded state; `abandoned` says what was left unfinished. Everything
// recorded is written.
template <int dim>
void StageController<dim>::requestedStop(const std::string &abandoned)
{
  const std::string at = " at t = " + FormatReals({model_->committedTime()}) + abandoned;
  if (StopSignal()) stats_.stop = {StopReason::Kind::Interrupted, std::string(SignalName(StopSignal())) + at};
  else if (WallTimeLimitPassed() > 0.0) stats_.stop = {StopReason::Kind::Stopped, WallTimeLimitText() + at};
}

template class StageController<2>;
template class StageController<3>;

}  // namespace compax
