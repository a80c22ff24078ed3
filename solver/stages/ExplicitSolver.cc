#include "solver/stages/ExplicitSolver.hh"

#include <petsctime.h>

#include <algorithm>
#include <cmath>

#include "utils/Format.hh"
#include "utils/Options.hh"

namespace compax {

namespace {
// A changed contact state triggers a new estimate at most every this many steps. Measured (case-1
// mixture, explicit, 2072 steps): at every change 557 estimates and 7.4 s, at most every 3 steps
// 356 and 5.5 s, never 207 and 4.1 s; but never let the bouncing disc diverge at 0.9 of the
// estimate (the probe sees contacts within a halo, and an impact crosses that in a few steps),
// while every 3 steps it keeps the energy within 0.41%.
constexpr int kSignatureEvery = 3;
}  // namespace

template <int dim>
ExplicitSolver<dim>::~ExplicitSolver()
{
  for (Vec *v : {&U_, &V_, &A_, &R_, &Usave_, &Fd_})
    if (*v) VecDestroy(v);
}

template <int dim>
PetscErrorCode ExplicitSolver<dim>::ReadSettings(MPI_Comm comm, ExplicitSettings &s)
{
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "explicit_", "Explicit dynamic stage (central differences)", "solver");
  PetscCall(PetscOptionsReal("-dt_safety", "Time step as a fraction of the stable 2/omega_max", nullptr,
                             s.safety, &s.safety, nullptr));
  PetscCall(PetscOptionsReal("-dt", "Fixed explicit time increment (s; 0: the stable estimate)", nullptr,
                             s.dt, &s.dt, nullptr));
  PetscCall(PetscOptionsReal("-mass_scaling_dt",
                             "Scale all masses so the stable increment is at least this (s; 0: off)",
                             nullptr, s.massScalingDt, &s.massScalingDt, nullptr));
  PetscBool local = s.massScalingLocal ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-mass_scaling_local",
                             "Mass scaling per node, from its own stiffness (row sum of the tangent), "
                             "instead of one factor for all masses",
                             nullptr, local, &local, nullptr));
  s.massScalingLocal = local;
  const char *estimates[] = {"power", "gershgorin"};
  PetscInt estimate = s.gershgorin ? 1 : 0;
  PetscCall(PetscOptionsEList("-dt_estimate",
                              "omega_max from a power iteration (sharp, approached from below) or from the "
                              "Gershgorin row sums of M^-1 K (an upper bound: never above the stable limit)",
                              nullptr, estimates, 2, estimates[estimate], &estimate, nullptr));
  s.gershgorin = estimate == 1;
  PetscCall(PetscOptionsReal("-damping_mass", "Mass-proportional damping alpha: force -alpha M v (1/s)",
                             nullptr, s.dampingMass, &s.dampingMass, nullptr));
  PetscCall(PetscOptionsReal("-damping_local",
                             "Local non-viscous damping beta in [0,1): force -beta |f| sign(v) per dof "
                             "(default 0 with -solver_mode explicit, 0.3 in hybrid explicit stages)",
                             nullptr, s.dampingLocal, &s.dampingLocal, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-dt_every", "Re-estimate the stable increment at least every N steps",
                            nullptr, s.estimateEvery, &s.estimateEvery, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-output_every", "Record every N explicit steps (and each stage's last)",
                            nullptr, s.outputEvery, &s.outputEvery, nullptr));
  PetscOptionsEnd();
  PetscCheck(s.safety > 0.0 && s.safety <= 2.0, comm, PETSC_ERR_USER_INPUT,
             "-explicit_dt_safety = %s must be in (0, 2]", FormatReals({s.safety}).c_str());
  PetscCheck(s.dt >= 0.0 && std::isfinite(s.dt), comm, PETSC_ERR_USER_INPUT,
             "-explicit_dt = %s must be non-negative", FormatReals({s.dt}).c_str());
  PetscCheck(s.massScalingDt >= 0.0 && std::isfinite(s.massScalingDt), comm, PETSC_ERR_USER_INPUT,
             "-explicit_mass_scaling_dt = %s must be non-negative", FormatReals({s.massScalingDt}).c_str());
  PetscCheck(s.dampingMass >= 0.0 && std::isfinite(s.dampingMass), comm, PETSC_ERR_USER_INPUT,
             "-explicit_damping_mass = %s must be non-negative", FormatReals({s.dampingMass}).c_str());
  PetscCheck(s.dampingLocal < 1.0, comm, PETSC_ERR_USER_INPUT,
             "-explicit_damping_local = %s must be below 1", FormatReals({s.dampingLocal}).c_str());
  PetscCheck(s.estimateEvery >= 1 && s.outputEvery >= 1, comm, PETSC_ERR_USER_INPUT,
             "-explicit_dt_every and -explicit_output_every must be at least 1");
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode ExplicitSolver<dim>::setup(Model<dim> *model, const ExplicitSettings &s,
                                          double dampingLocalDefault, SolverStats *stats)
{
  PetscFunctionBeginUser;
  model_ = model;
  set_ = s;
  if (set_.dampingLocal < 0.0) set_.dampingLocal = dampingLocalDefault;
  stats_ = stats;
  for (Vec *v : {&U_, &V_, &A_, &R_, &Usave_, &Fd_}) PetscCall(model_->createVector(v));
  std::vector<double> mn;
  model_->lumpedMass(mn);
  m0_.resize(mn.size() * dim);
  for (size_t n = 0; n < mn.size(); ++n)
    for (int i = 0; i < dim; ++i) m0_[n * dim + i] = mn[n];
  m_ = m0_;
  // Energy floor of the divergence test: 1e-12 of E·L², L the extent of the particles.
  tiny_ = 1e-12 * model_->energyScale();
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode ExplicitSolver<dim>::accelerations(Vec R)
{
  const PetscScalar *r, *v;
  PetscScalar *a, *fd;
  PetscFunctionBeginUser;
  PetscCall(VecGetArrayRead(R, &r));
  PetscCall(VecGetArrayRead(V_, &v));
  PetscCall(VecGetArray(A_, &a));
  PetscCall(VecGetArray(Fd_, &fd));
  const double beta = set_.dampingLocal;
  for (size_t i = 0; i < m_.size(); ++i) {
    const double f = -r[i];
    fd[i] = beta > 0.0 && v[i] != 0.0 ? -beta * std::abs(f) * (v[i] > 0.0 ? 1.0 : -1.0) : 0.0;
    a[i] = (f + fd[i]) / m_[i];
  }
  PetscCall(VecRestoreArray(Fd_, &fd));
  PetscCall(VecRestoreArray(A_, &a));
  PetscCall(VecRestoreArrayRead(V_, &v));
  PetscCall(VecRestoreArrayRead(R, &r));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode ExplicitSolver<dim>::estimateDt()
{
  double omega;
  PetscFunctionBeginUser;
  model_->setTrialTime(model_->committedTime());
  PetscCall(stable_.estimate(*model_, U_, m_, omega, set_.gershgorin || bounded_));
  // Shrink at once, grow only after -explicit_dt_every steps without shrinking: a point that left
  // contact in this step may be back in the next (measured on a bouncing disc: estimates taken
  // between contacts allowed 1.7x the stable step of the next one, and the contact diverged).
  const double dt = set_.safety * 2.0 / omega;
  if (dt < dtStable_ || dtStable_ == 0.0 || sinceShrink_ >= set_.estimateEvery) {
    if (dt < dtStable_) sinceShrink_ = 0;
    dtStable_ = dt;
  }
  sinceEstimate_ = 0;
  lastSignature_ = model_->activeSignature();
  lastRatio_ = model_->maxPenetrationRatio();
  PetscCall(PetscInfo(nullptr, "explicit: omega_max %g (%d power iterations), stable dt %g\n", omega,
                      stable_.lastIterations(), dtStable_));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode ExplicitSolver<dim>::begin(Vec V0, double massScalingDt)
{
  PetscFunctionBeginUser;
  model_->springs().setRegularization(false);
  PetscCall(VecCopy(model_->committed(), U_));
  if (V0) PetscCall(VecCopy(V0, V_));
  else PetscCall(VecZeroEntries(V_));
  dtPrev_ = 0.0;
  dtStable_ = 0.0;
  // A hybrid stage (massScalingDt > 0) scales the mass so that the stable increment is its own
  // increment: a power iteration approaches omega_max from below, and any shortfall is then an
  // instability (measured: the fine Brazilian disc's stage diverged at t = 0.8039 after 46000
  // steps at an estimate of 1.0022e-7 s; with the Gershgorin bound, which is never below omega_max,
  // it completes, 54453 steps in 198 s).
  bounded_ = massScalingDt > 0.0;
  PetscCall(estimateDt());
  // Mass scaling is decided at the start of a stage and held through it: changing the mass of a
  // moving system would change its kinetic energy without any work being done.
  const double target = massScalingDt > 0.0 ? massScalingDt : set_.massScalingDt;
  if (target > 0.0 && dtStable_ < target && set_.massScalingLocal) {
    // Per node: the mass that makes the node's Gershgorin bound Σ_j |K_ij| / m_i meet the target,
    // so stiff regions (a brittle particle's cohesive links) get the added mass and soft ones keep
    // theirs. The bound is an upper bound of ω_max² (for the probe's tangent), so the increment
    // then estimated is at least the target up to the unsymmetric contact terms.
    std::vector<double> rows;
    PetscCall(stable_.rowAbsSums(rows));
    const double c = std::pow(target / (2.0 * set_.safety), 2);
    for (size_t n = 0; n < m_.size() / dim; ++n) {
      double need = 0.0;
      for (int i = 0; i < dim; ++i) need = std::max(need, c * rows[n * dim + i]);
      for (int i = 0; i < dim; ++i) m_[n * dim + i] = std::max(m_[n * dim + i], need);
    }
    dtStable_ = 0.0;
    PetscCall(estimateDt());
    dtStable_ = std::min(dtStable_, target);
  } else if (target > 0.0 && dtStable_ < target) {
    const double f = std::pow(target / dtStable_, 2);
    scale_ *= f;
    for (size_t i = 0; i < m_.size(); ++i) m_[i] = m0_[i] * scale_;
    dtStable_ = target;
  }
  double msum = 0.0, m0sum = 0.0;
  for (size_t i = 0; i < m_.size(); ++i) msum += m_[i], m0sum += m0_[i];
  stats_->addedMassPercent = 100.0 * (msum / m0sum - 1.0);
  model_->setTrialTime(model_->committedTime());
  PetscCall(model_->residual(U_, R_));
  PetscCall(accelerations(R_));
  const PetscScalar *v;
  PetscCall(VecGetArrayRead(V_, &v));
  kinetic_ = 0.0;
  for (size_t i = 0; i < m_.size(); ++i) kinetic_ += 0.5 * m_[i] * v[i] * v[i];
  PetscCall(VecRestoreArrayRead(V_, &v));
  budget_ = kinetic_ + model_->energy().strainEnergy() + model_->energy().contactEnergy() - model_->energy().externalWork();
  stats_->kineticEnergy = kinetic_;
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode ExplicitSolver<dim>::end()
{
  PetscFunctionBeginUser;
  model_->springs().setRegularization(true);
  stats_->kineticEnergy = 0.0;
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode ExplicitSolver<dim>::step(double tEnd, StepResult &result)
{
  PetscLogDouble t0, t1;
  char why[320];
  PetscFunctionBeginUser;
  result = StepResult();
  PetscCall(PetscTime(&t0));
  const double t = model_->committedTime();
  // Re-estimate regularly, and at once when the contact state changed or a halo closed further:
  // contact springs are the stiffest part of the system and appear within one step (a stale
  // estimate there diverged within a few steps on a bouncing disc). Between estimates the step
  // follows the stiffest halo, whose stiffness k·t/(t−x)² grows as 1/(1 − x/t)².
  const double r = model_->maxPenetrationRatio();
  const bool stiffer = (1.0 - lastRatio_) > 1.05 * (1.0 - r);
  ++sinceShrink_;
  if (++sinceEstimate_ >= set_.estimateEvery || stiffer ||
      (model_->activeSignature() != lastSignature_ && sinceEstimate_ >= kSignatureEvery)) {
    // R_ and A_ (at U_) stay valid: the estimate only replaces the model's evaluation results,
    // and the step's own evaluation below comes after it.
    PetscCall(estimateDt());
  }
  double dt = set_.dt > 0.0 ? set_.dt : dtStable_;
  if (!hold_) dt = std::min(dt, tEnd - t);
  PetscCheck(dt > 0.0, PETSC_COMM_SELF, PETSC_ERR_PLIB, "explicit step of zero length at t = %g", t);
  PetscCall(VecCopy(V_, Usave_));  // V_{n-1/2}
  const double alpha = set_.dampingMass + (hold_ ? holdDamping_ * 2.0 * set_.safety / dtStable_ : 0.0);
  double h = 0.0;
  PetscScalar *u, *v;
  const PetscScalar *a, *vo, *un;
  for (int attempt = 0;; ++attempt) {
    if (attempt >= 30) {
      PetscCall(PetscSNPrintf(why, sizeof(why),
                              "explicit step at t = %g: every increment down to %g pushes a point past its halo "
                              "barrier (velocities too high for the contact law)", t, dt));
      result.reason = why;
      PetscFunctionReturn(0);
    }
    h = dtPrev_ > 0.0 ? 0.5 * (dtPrev_ + dt) : 0.5 * dt;
    PetscCall(VecGetArrayRead(A_, &a));
    PetscCall(VecGetArrayRead(Usave_, &vo));
    PetscCall(VecGetArrayRead(model_->committed(), &un));
    PetscCall(VecGetArray(V_, &v));
    PetscCall(VecGetArray(U_, &u));
    // Mass damping, centred in time (the force at the mean of the two half-step velocities).
    const double c = 0.5 * alpha * h;
    for (size_t i = 0; i < m_.size(); ++i) {
      v[i] = ((1.0 - c) * vo[i] + h * a[i]) / (1.0 + c);
      u[i] = un[i] + dt * v[i];
    }
    PetscCall(VecRestoreArray(U_, &u));
    PetscCall(VecRestoreArray(V_, &v));
    PetscCall(VecRestoreArrayRead(model_->committed(), &un));
    PetscCall(VecRestoreArrayRead(Usave_, &vo));
    PetscCall(VecRestoreArrayRead(A_, &a));
    model_->setTrialTime(hold_ ? t : t + dt);
    PetscCall(model_->residual(U_, R_));
    if (model_->admissible()) break;
    stats_->explicitRejections++;
    dt *= 0.5;
  }
  // Damping work over the interval h around t_n: mass damping at the mean of the two half-step
  // velocities, and the local damping force of a_n against the same velocity.
  {
    const PetscScalar *fd;
    double D = 0.0;
    PetscCall(VecGetArrayRead(V_, &a));
    PetscCall(VecGetArrayRead(Usave_, &vo));
    PetscCall(VecGetArrayRead(Fd_, &fd));
    for (size_t i = 0; i < m_.size(); ++i) {
      const double vm = 0.5 * (a[i] + vo[i]);
      D += (alpha * m_[i] * vm - fd[i]) * vm * h;
    }
    PetscCall(VecRestoreArrayRead(Fd_, &fd));
    PetscCall(VecRestoreArrayRead(Usave_, &vo));
    PetscCall(VecRestoreArrayRead(V_, &a));
    stats_->dampingDissipation += D;
  }
  PetscCall(accelerations(R_));
  PetscCall(model_->commit(U_, false));
  dtPrev_ = dt;
  // Kinetic energy at t_{n+1}: v_{n+1} = v_{n+1/2} + ½Δt a_{n+1}.
  {
    PetscCall(VecGetArrayRead(V_, &vo));
    PetscCall(VecGetArrayRead(A_, &a));
    kinetic_ = 0.0;
    double P[dim] = {}, inertia = 0.0;
    for (size_t i = 0; i < m_.size(); ++i) {
      const double vf = vo[i] + 0.5 * dt * a[i];
      kinetic_ += 0.5 * m_[i] * vf * vf;
      P[i % dim] += m_[i] * vf;
      inertia += m_[i] * std::abs(a[i]);
    }
    // What holds the static problem out of balance: the inertia forces M a (the unbalanced
    // static force and the damping forces together).
    stats_->unbalancedForce = inertia;
    for (int d = 0; d < dim; ++d) stats_->momentum[d] = P[d];
    PetscCall(VecRestoreArrayRead(A_, &a));
    PetscCall(VecRestoreArrayRead(V_, &vo));
  }
  // Divergence: a stable run cannot hold more kinetic energy than it started with plus the work
  // done on it since; an unstable one grows exponentially past that within a few steps.
  const double avail = budget_ + model_->energy().externalWork();
  if (!(std::isfinite(kinetic_) && kinetic_ <= 2.0 * std::max(avail, 0.0) + tiny_)) {
    PetscCall(PetscSNPrintf(why, sizeof(why),
                            "explicit stage diverged at t = %g: kinetic energy %g N.mm/mm exceeds twice the energy "
                            "put in (%g): the increment %g s is above the stable limit (-explicit_dt, "
                            "-explicit_dt_safety)", t + dt, kinetic_, std::max(avail, 0.0), dt));
    result.reason = why;
    PetscFunctionReturn(0);
  }
  stats_->steps++;
  stats_->explicitSteps++;
  stats_->lastDt = dt;
  stats_->lastNewtonIts = 0;
  stats_->lastLinearIts = 0;
  stats_->kineticEnergy = kinetic_;
  PetscCall(PetscTime(&t1));
  stats_->explicitTime += t1 - t0;
  result.converged = true;
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode ExplicitSolver<dim>::save(StateArchive &a) const
{
  PetscFunctionBeginUser;
  a.put("explicit.mass", m_);
  // The integrator's vectors as the last step left them: the half-step velocity, and the
  // acceleration and local damping force at the committed state (an explicit run's checkpoint
  // comes between two steps; a hybrid run's at a static step, where they are idle).
  PetscCall(a.putVec("explicit.velocity", V_));
  PetscCall(a.putVec("explicit.acceleration", A_));
  PetscCall(a.putVec("explicit.damping_force", Fd_));
  a.put("explicit.scalars", std::vector<double>{scale_, dtPrev_, dtStable_, kinetic_, budget_, lastRatio_,
                                                holdDamping_});
  a.put("explicit.counters", std::vector<long long>{sinceEstimate_, sinceShrink_, bounded_, hold_,
                                                    (long long)lastSignature_});
  PetscCall(stable_.save(a));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode ExplicitSolver<dim>::load(const StateArchive &a)
{
  std::vector<double> s;
  std::vector<long long> c;
  PetscFunctionBeginUser;
  PetscCall(a.get("explicit.mass", m_, m_.size()));
  PetscCall(a.getVec("explicit.velocity", V_));
  PetscCall(a.getVec("explicit.acceleration", A_));
  PetscCall(a.getVec("explicit.damping_force", Fd_));
  PetscCall(VecCopy(model_->committed(), U_));
  PetscCall(a.get("explicit.scalars", s, 7));
  scale_ = s[0], dtPrev_ = s[1], dtStable_ = s[2], kinetic_ = s[3], budget_ = s[4], lastRatio_ = s[5];
  holdDamping_ = s[6];
  PetscCall(a.get("explicit.counters", c, 5));
  sinceEstimate_ = (int)c[0], sinceShrink_ = (int)c[1], bounded_ = c[2], hold_ = c[3];
  lastSignature_ = (std::uint64_t)c[4];
  PetscCall(stable_.load(*model_, a));
  PetscFunctionReturn(0);
}

template class ExplicitSolver<2>;
template class ExplicitSolver<3>;

}  // namespace compax
