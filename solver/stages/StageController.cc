#include "solver/stages/StageController.hh"

#include <algorithm>
#include <cmath>

#include "utils/Format.hh"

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
  PetscCall(PetscOptionsInt("-hybrid_max_cutbacks",
                            "Failed attempts of one load step before the hybrid controller switches to "
                            "the explicit stage", nullptr, hy_.maxCutbacks, &hy_.maxCutbacks, nullptr));
  PetscCall(PetscOptionsReal("-hybrid_kinetic_tol",
                             "Hand back to Newton when E_kin is below this fraction of the stored energy",
                             nullptr, hy_.kineticTol, &hy_.kineticTol, nullptr));
  PetscCall(PetscOptionsReal("-hybrid_residual_tol",
                             "... and the static residual below this fraction of the rigid-body forces",
                             nullptr, hy_.residualTol, &hy_.residualTol, nullptr));
  PetscCall(PetscOptionsInt("-hybrid_advance_steps",
                            "Explicit steps over which a hybrid stage advances the load across the "
                            "failed step (sets its mass scaling)", nullptr, hy_.advanceSteps,
                            &hy_.advanceSteps, nullptr));
  PetscCall(PetscOptionsInt("-hybrid_min_explicit_steps",
                            "Settling steps at fixed load before a hand-back to Newton is tried", nullptr,
                            hy_.minSteps, &hy_.minSteps, nullptr));
  PetscCall(PetscOptionsReal("-hybrid_settle_damping",
                             "Mass-proportional damping of the settling phase, as a fraction of omega_max",
                             nullptr, hy_.settleDamping, &hy_.settleDamping, nullptr));
  PetscCall(PetscOptionsInt("-hybrid_retry_every",
                            "Try Newton every N settling steps even when the motion has not decayed",
                            nullptr, hy_.retryEvery, &hy_.retryEvery, nullptr));
  PetscCall(PetscOptionsInt("-hybrid_max_explicit_steps",
                            "Settling steps of one stage before the run stops", nullptr, hy_.maxSteps,
                            &hy_.maxSteps, nullptr));
  PetscCall(PetscOptionsInt("-hybrid_recurrence_steps",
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
  PetscCall(PetscOptionsBool("-hybrid_stabilized_handback",
                              "An explicit stage whose settled state plain Newton cannot balance hands it to a "
                              "stabilized stage (with stabilized stages; false: it goes on explicitly)",
                              nullptr, hy_.stabilizedHandback, &hy_.stabilizedHandback, nullptr));
  PetscOptionsEnd();
  mode_ = (SolverMode)mode;
  PetscCheck(hy_.stabilization >= 0.0 && std::isfinite(hy_.stabilization), comm, PETSC_ERR_USER_INPUT,
             "-hybrid_stabilization = %s must be non-negative and finite", FormatReals({hy_.stabilization}).c_str());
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
  PetscCheck(hy_.settleDamping >= 0.0 && std::isfinite(hy_.settleDamping), comm, PETSC_ERR_USER_INPUT,
             "-hybrid_settle_damping must be non-negative and finite");
  PetscCheck(hy_.retryEvery >= 1, comm, PETSC_ERR_USER_INPUT, "-hybrid_retry_every = %d must be at least 1",
             hy_.retryEvery);
  PetscCheck(hy_.advanceSteps >= 1, comm, PETSC_ERR_USER_INPUT, "-hybrid_advance_steps = %d must be at least 1",
             hy_.advanceSteps);
  PetscCall(ExplicitSolver<dim>::ReadSettings(comm, exSet_));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StageController<dim>::setup(Model<dim> *model, const LoadSettings &load, double forceScale,
                                           Vec V0)
{
  PetscFunctionBeginUser;
  model_ = model;
  load_ = load;
  PetscCall(qs_.setup(model, load, forceScale));
  // Stabilised stages, unless -solver_stabilization already keeps the dashpots on throughout. In a
  // scene with brittle particles only when -hybrid_stabilization is given: by default the energy a
  // crack releases belongs to the explicit stage (its fragments fly and hit), which the dashpots
  // would absorb instead. A scene whose lost paths are mechanisms rather than cracks (a triaxial
  // cell whose frictionless packing rearranges; its brittle particles' failed links still request
  // explicit stages) asks for them.
  if (mode_ == SolverMode::Hybrid && hy_.stabilization > 0.0 && !model->stabilized() &&
      (!model->fracture().active() || hy_.stabilizationGiven)) {
    model->setStabilization(hy_.stabilization);
    model->setStabilized(false);
    qs_.enableStabilizedStages(hy_.residualTol);
  }
  // Hybrid stages are there to find the next static state: damped unless asked otherwise (local
  // damping 0.3 removes about half the kinetic energy of a free oscillation per cycle).
  PetscCall(ex_.setup(model, exSet_, mode_ == SolverMode::Hybrid ? 0.3 : 0.0, &qs_.stats()));
  if (V0) {
    PetscCall(VecDuplicate(V0, &V0_));
    PetscCall(VecCopy(V0, V0_));
  }
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StageController<dim>::settled(bool &yes)
{
  double rnorm = 0.0;
  PetscFunctionBeginUser;
  const double stored = model_->strainEnergy() + model_->contactEnergy();
  PetscCall(ex_.residualNorm(rnorm));
  yes = ex_.kineticEnergy() <= hy_.kineticTol * stored && rnorm <= hy_.residualTol * model_->bodyForceSum();
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StageController<dim>::explicitStage(const std::string &why, double span,
                                                   const AcceptedFn &accepted, std::string &stop)
{
  SolverStats &st = qs_.stats();
  MPI_Comm comm = PetscObjectComm((PetscObject)model_->committed());
  PetscFunctionBeginUser;
  st.stageSwitches++;
  const bool requested = why.rfind("requested", 0) == 0;
  PetscCall(PetscPrintf(comm, "compax: t = %.6g: %s%s, switching to the explicit stage\n",
                        model_->committedTime(), why.c_str(), requested ? "" : ": the static path is lost"));
  const double tEnd = load_.t_end;
  int total = 0;
  auto record = [&](bool force) -> PetscErrorCode {
    PetscFunctionBeginUser;
    if (force || total % exSet_.outputEvery == 0) PetscCall(accepted(st, stop));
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
    while (model_->committedTime() < tTarget * (1.0 - 1e-12)) {
      PetscCall(ex_.step(tTarget));
      ++total;
      PetscCall(record(false));
      if (!stop.empty()) PetscFunctionReturn(0);
    }
    // Settle at the load reached (dynamic relaxation, damped), then hand back to Newton.
    ex_.holdLoad(true, hy_.settleDamping);
    for (int n = 1;; ++n) {
      PetscCall(ex_.step(tEnd));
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
      PetscCall(record(false));
      if (!stop.empty()) break;
    }
    ex_.holdLoad(false);
    if (stop.empty()) PetscCall(record(true));
    PetscCall(ex_.end());
    if (!stop.empty() || model_->committedTime() >= tEnd * (1.0 - 1e-12)) break;
    bool ok;
    lastSpan_ = span;
    PetscCall(qs_.resume(ok));
    if (ok) {
      handbackAt_ = implicitSteps_;
      PetscCall(PetscPrintf(comm, "compax: t = %.6g: settled after %d explicit steps, back to Newton\n",
                            model_->committedTime(), total));
      break;
    }
    // Newton cannot balance the settled state. With stabilised stages, hand it to one: the next
    // load steps take the dashpots' support, which a packing that is still rearranging needs (its
    // soft mode leaves plain Newton nothing to converge to), at a Newton step's cost. Going on
    // explicitly at the failed step's increment instead crawled: on case1_mesh_fine, 33000 steps
    // (415 s) carried the load 0.011 of its span past t = 0.154 without a hand-back. The load has
    // advanced by at least one span, so a stabilised step that fails again comes back here later.
    if (hy_.stabilizedHandback && qs_.stabilizedStagesEnabled()) {
      handbackAt_ = implicitSteps_;
      qs_.enterStabilizedStage();
      PetscCall(PetscPrintf(comm, "compax: t = %.6g: after %d explicit steps, back to the stabilized stage\n",
                            model_->committedTime(), total));
      PetscFunctionReturn(0);
    }
    // Otherwise go further explicitly.
    PetscCall(PetscInfo(nullptr, "hybrid: Newton did not converge from the explicit state at t = %g\n",
                        model_->committedTime()));
    span *= 2.0;
  }
  st.stage = "implicit";
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StageController<dim>::explicitRun(const AcceptedFn &accepted)
{
  SolverStats &st = qs_.stats();
  std::string stop;
  PetscFunctionBeginUser;
  PetscCall(ex_.begin(V0_));
  st.initialKinetic = ex_.kineticEnergy();
  const double tEnd = load_.t_end;
  while (model_->committedTime() < tEnd * (1.0 - 1e-12)) {
    PetscCall(ex_.step(tEnd));
    const bool last = model_->committedTime() >= tEnd * (1.0 - 1e-12);
    if (st.explicitSteps % exSet_.outputEvery == 0 || last) {
      PetscCall(accepted(st, stop));
      if (!stop.empty()) {
        st.stopReason = StopReason(stop);
        PetscFunctionReturn(0);
      }
    }
  }
  st.stopReason = "completed";
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode StageController<dim>::run(const AcceptedFn &accepted)
{
  PetscFunctionBeginUser;
  if (mode_ == SolverMode::Explicit) {
    PetscCall(explicitRun(accepted));
    PetscFunctionReturn(0);
  }
  if (mode_ == SolverMode::Implicit) {
    PetscCall(qs_.run(accepted));
    PetscFunctionReturn(0);
  }
  qs_.setLostPathHandler(
    [this, &accepted](const std::string &why, double dt, std::string &stop) {
      return explicitStage(why, dt, accepted, stop);
    },
    hy_.maxCutbacks);
  // After each implicit step: a requested switch runs its explicit stage over the next step.
  auto acceptedThenSwitch = [this, &accepted](const SolverStats &st, std::string &stop) -> PetscErrorCode {
    PetscFunctionBeginUser;
    PetscCall(accepted(st, stop));
    if (st.stage == "implicit") implicitSteps_++;
    if (!stop.empty() || pending_.empty() || st.stage != "implicit") PetscFunctionReturn(0);
    const std::string why = "requested: " + pending_;
    pending_.clear();
    PetscCall(explicitStage(why, st.lastDt, accepted, stop));
    PetscFunctionReturn(0);
  };
  PetscCall(qs_.run(acceptedThenSwitch));
  PetscFunctionReturn(0);
}

template class StageController<2>;
template class StageController<3>;

}  // namespace compax
