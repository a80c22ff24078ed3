#include "solver/stages/QuasiStaticSolver.hh"

#include <petsctime.h>

#include "utils/StopSignals.hh"
#include "utils/Options.hh"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace compax {

template <int dim>
QuasiStaticSolver<dim>::~QuasiStaticSolver()
{
  if (snes_) SNESDestroy(&snes_);
  if (K_) MatDestroy(&K_);
  if (U_) VecDestroy(&U_);
  if (dUprev_) VecDestroy(&dUprev_);
  if (diag_) VecDestroy(&diag_);
  if (Upred_) VecDestroy(&Upred_);
  if (kspIterative_) KSPDestroy(&kspIterative_);
  if (kspDirect_) KSPDestroy(&kspDirect_);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::FormFunction(SNES snes, Vec U, Vec R, void *ctx)
{
  auto *self = static_cast<QuasiStaticSolver<dim> *>(ctx);
  PetscFunctionBeginUser;
  PetscCall(self->model_->residual(U, R));
  if (!self->model_->admissible()) PetscCall(SNESSetFunctionDomainError(snes));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::FormJacobian(SNES snes, Vec U, Mat J, Mat P, void *ctx)
{
  auto *self = static_cast<QuasiStaticSolver<dim> *>(ctx);
  PetscFunctionBeginUser;
  PetscCall(self->model_->jacobian(U, P));
  // The largest stiffness of the tangent: the round-off floor's scale (Converged).
  if (!self->diag_) PetscCall(MatCreateVecs(P, &self->diag_, nullptr));
  PetscCall(MatGetDiagonal(P, self->diag_));
  PetscCall(VecNorm(self->diag_, NORM_INFINITY, &self->kmax_));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::FormObjective(SNES snes, Vec U, PetscReal *f, void *ctx)
{
  auto *self = static_cast<QuasiStaticSolver<dim> *>(ctx);
  double v;
  PetscFunctionBeginUser;
  PetscCall(self->model_->objective(U, v));
  *f = v;
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::PreCheck(SNESLineSearch ls, Vec X, Vec Y, PetscBool *changed,
                                                void *ctx)
{
  auto *self = static_cast<QuasiStaticSolver<dim> *>(ctx);
  double alpha = 1.0;
  PetscFunctionBeginUser;
  // PETSc steps X − λY: the displacement update is −Y. Close at most 90% of any remaining halo.
  PetscCall(VecScale(Y, -1.0));
  PetscCall(self->model_->stepLimit(X, Y, 0.9, alpha));
  PetscCall(VecScale(Y, -1.0));
  *changed = PETSC_FALSE;
  if (alpha < 1.0) {
    PetscCall(VecScale(Y, alpha));
    *changed = PETSC_TRUE;
  }
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::Converged(SNES snes, PetscInt it, PetscReal xnorm,
                                                 PetscReal snorm, PetscReal fnorm,
                                                 SNESConvergedReason *reason, void *ctx)
{
  auto *self = static_cast<QuasiStaticSolver<dim> *>(ctx);
  PetscReal atol, rtol, stol;
  PetscInt maxit, maxf;
  PetscFunctionBeginUser;
  PetscCall(SNESGetTolerances(snes, &atol, &rtol, &stol, &maxit, &maxf));
  *reason = SNES_CONVERGED_ITERATING;
  // A stop request (a signal, the wall-time limit) abandons the solve at once: one Newton iteration
  // of a large model can take many seconds, a step with its cut-backs minutes. The controller
  // sees the request and stops at the last accepted state instead of cutting the step (the reason
  // is only what SNES reports; no message shows it).
  if (StopRequested()) {
    *reason = SNES_DIVERGED_MAX_IT;
    PetscFunctionReturn(0);
  }
  const std::uint64_t sig = self->model_->activeSignature();
  if (self->model_->image().active()) PetscCall(self->residualNorm(nullptr, fnorm));
  if (it == 0) self->fnorm0_ = fnorm;
  Vec u;
  PetscCall(SNESGetSolution(snes, &u));
  PetscCall(self->roundOffFloor(u));
  if (PetscIsInfOrNanReal(fnorm)) {
    *reason = SNES_DIVERGED_FNORM_NAN;
  } else if (fnorm <= std::max(atol, self->floor_) || (it > 0 && self->stagnant(snes, fnorm, atol))) {
    if (fnorm > atol)
      PetscCall(PetscInfo(snes, "converged to the round-off floor %g (|R| %g, -snes_atol %g, last correction %g)\n",
                          self->floor_, (double)fnorm, (double)atol, (double)snorm));
    // Balanced to the absolute tolerance: converged whatever the active set did in the last
    // iteration. Asking for an unchanged set here too made Newton reject balanced iterates whose
    // last correction had moved a contact point in or out, and the next correction, undoing it,
    // could not get back below atol: steps failed with |R| at 1.03-1.07 atol whatever atol was
    // (measured on the case-1 mixture with atol 1e-6 and 1e-5).
    *reason = SNES_CONVERGED_FNORM_ABS;
  } else if (fnorm <= rtol * self->fnorm0_) {
    // A relative decrease can be reached while contacts are still entering or leaving: accept it
    // only with the active set unchanged since the previous iterate (at it == 0 there is none).
    if (it == 0 || sig == self->lastSignature_) *reason = SNES_CONVERGED_FNORM_RELATIVE;
  }
  self->lastSignature_ = sig;
  PetscFunctionReturn(0);
}

// |R|: the 2-norm, or a reduced model's the full model's (SymmetryImage::fullNorm), so that a
// quarter model converges where the full one does. R: SNES's function vector when null.
template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::residualNorm(Vec R, PetscReal &norm) const
{
  const PetscScalar *r;
  PetscFunctionBeginUser;
  if (!R) PetscCall(SNESGetFunction(snes_, &R, nullptr, nullptr));
  if (!model_->image().active()) {
    PetscCall(VecNorm(R, NORM_2, &norm));
    PetscFunctionReturn(0);
  }
  PetscCall(VecGetArrayRead(R, &r));
  norm = model_->image().fullNorm(r);
  PetscCall(VecRestoreArrayRead(R, &r));
  PetscFunctionReturn(0);
}

// The residual below which Newton cannot go in floating point. A residual component sums the forces
// of the few cells and contact points at a node; the contact forces come from gaps, differences of
// coordinates of size L (the extent of the particles plus the displacements), which carry an error
// of ε·L, and a force error of k·ε·L at a stiffness k. With k_max the largest diagonal entry of the
// tangent, each component is then uncertain by up to C·k_max·ε·L (C = 10 bounds the contact points
// and cells sharing a node; -solver_roundoff_floor), and the n independent components by √n times
// that in the 2-norm:
// floor = C·ε·√n·k_max·L. It grows with the model where today's absolute tolerance (1e-11·E·L)
// does not: the 256-particle lattice stalled at |R| = 1.17e-6 against a tolerance of 9.8e-7 with
// a last correction of 3e-13 mm, converged as far as floating point allows; its floor is ~1e-5.
template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::roundOffFloor(Vec u)
{
  PetscReal umax;
  PetscFunctionBeginUser;
  PetscCall(VecNorm(u, NORM_INFINITY, &umax));
  umax_ = umax;
  const SymmetryImage<dim> &im = model_->image();
  const double n = im.active() ? im.fullDofs() : (double)model_->disc().numDofs();
  const double eps = std::numeric_limits<double>::epsilon();
  floor_ = floorFactor_ * eps * std::sqrt(n) * kmax_ * (xmax_ + umax);
  PetscFunctionReturn(0);
}

// Newton has stagnated at the floor: its last correction moved no coordinate by more than a hundred
// units in the last place (‖du‖∞ ≤ 100·ε·L), with the residual within ten times the floor estimate.
// Measured on the 256-particle lattice: |R| stalled at 8.5e-6 N/mm against a floor estimate of
// 7.8e-6 with corrections of 2e-14 mm (ε·L = 1.8e-15 mm): the estimate's C bounds the stencil, not
// the conditioning of the penalty contact, which the stagnation shows.
template <int dim>
bool QuasiStaticSolver<dim>::stagnant(SNES snes, double fnorm, double atol) const
{
  Vec du;
  PetscReal dmax;
  if (floorFactor_ <= 0.0 || fnorm > 10.0 * std::max(atol, floor_)) return false;
  if (SNESGetSolutionUpdate(snes, &du) || VecNorm(du, NORM_INFINITY, &dmax)) return false;
  return dmax <= 100.0 * std::numeric_limits<double>::epsilon() * (xmax_ + umax_);
}

// A line search that cannot decrease |R| at the floor has found the floor: the 256-particle lattice
// failed a step with DIVERGED_LINE_SEARCH at |R| 8.0e-6 N/mm against a floor estimate of 7.8e-6.
// Accepted within ten times the estimate, as a stagnant Newton iteration is.
template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::acceptAtFloor(bool &ok)
{
  PetscReal fnorm, atol, rtol, stol;
  PetscInt maxit, maxf;
  PetscFunctionBeginUser;
  PetscCall(SNESGetFunctionNorm(snes_, &fnorm));
  if (model_->image().active()) PetscCall(residualNorm(nullptr, fnorm));
  PetscCall(SNESGetTolerances(snes_, &atol, &rtol, &stol, &maxit, &maxf));
  ok = floorFactor_ > 0.0 && fnorm <= 10.0 * std::max(atol, floor_);
  if (ok) PetscCall(PetscInfo(snes_, "line search at the round-off floor %g (|R| %g): converged\n", floor_, (double)fnorm));
  PetscFunctionReturn(0);
}

// MUMPS defaults of the formulation, where the options do not set them: AMD ordering (ICNTL(7) = 0)
// and no scaling (ICNTL(8) = 0). Measured on case1_mesh_fine (29k dofs, 40 steps, one run each):
// symbolic factorization 15 ms against 75 ms with the automatic choice (METIS), numeric 34 ms
// against 43 ms, the same steps and iterations; at 82k dofs (case1_mesh_very_fine) symbolic 46 against
// 234 ms, numeric 134 against 161 ms. The pattern changes as contacts form, so the symbolic phase
// recurs (970 times in the 901 steps of the fine run), and the penalty tangent of a direct
// factorization with partial pivoting has needed no scaling in any scene of the suite.
static PetscErrorCode SetMumpsDefaults(PC pc)
{
  MatSolverType type;
  const char *prefix;
  PetscBool factor;
  PetscFunctionBeginUser;
  PetscCall(PetscObjectTypeCompareAny((PetscObject)pc, &factor, PCLU, PCCHOLESKY, ""));
  if (!factor) PetscFunctionReturn(0);
  PetscCall(PCFactorGetMatSolverType(pc, &type));
  if (!type || std::string(type) != MATSOLVERMUMPS) PetscFunctionReturn(0);
  PetscCall(PCGetOptionsPrefix(pc, &prefix));
  for (const char *icntl : {"7", "8"}) {
    const std::string name = std::string("-") + (prefix ? prefix : "") + "mat_mumps_icntl_" + icntl;
    PetscBool set;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, name.c_str(), &set));
    if (set) continue;
    PetscCall(PetscOptionsSetValue(nullptr, name.c_str(), "0"));
    // Marked used at once: a run without a factorization (explicit only) must not report the
    // formulation's own defaults as options the user gave and nothing read.
    PetscCall(PetscOptionsHasName(nullptr, nullptr, name.c_str(), &set));
  }
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::setup(Model<dim> *model, const LoadSettings &load,
                                             double forceScale, SolverStats *stats)
{
  KSP ksp;
  PC pc;
  SNESLineSearch ls;
  PetscFunctionBeginUser;
  model_ = model;
  load_ = load;
  stats_ = stats;
  // The linear solver of the Newton steps. Direct factorizations fill in badly in 3D (measured on a
  // P2 sphere of 176k dofs: 29 s per Cholesky factorization, against 4.5 s per CG + GAMG solve
  // without any near-null space); in 2D they are fast at every size the suite runs.
  const char *linear[] = {"auto", "direct", "iterative"};
  PetscInt mode = 0, minDofs = 30000;
  MPI_Comm ocomm = PetscObjectComm((PetscObject)model_->disc().dm());
  PetscOptionsBegin(ocomm, "", "Linear solver", "solver");
  PetscCall(PetscOptionsEList("-solver_linear",
                              "Linear solver of the Newton steps: auto (iterative for 3D scenes of at least "
                              "-solver_iterative_min_dofs dofs with a symmetric tangent, else direct), direct "
                              "(MUMPS Cholesky or LU) or "
                              "iterative (CG, or GMRES for unsymmetric tangents, with algebraic multigrid and "
                              "each particle's rigid-body modes as near-null space)",
                              nullptr, linear, 3, linear[mode], &mode, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-solver_iterative_min_dofs",
                            "-solver_linear auto: smallest 3D scene (dofs) solved iteratively", nullptr, minDofs,
                            &minDofs, nullptr));
  PetscCall(PetscOptionsReal("-solver_roundoff_floor",
                             "Newton converges where |R| is at most this factor C times the round-off floor "
                             "eps sqrt(n) k_max L (n dofs, k_max the tangent's largest diagonal entry, L the "
                             "coordinate extent), whatever -snes_atol (0: no floor)",
                             nullptr, floorFactor_, &floorFactor_, nullptr));
  PetscOptionsEnd();
  PetscCheck(minDofs >= 0, ocomm, PETSC_ERR_USER_INPUT, "-solver_iterative_min_dofs = %d must be non-negative",
             (int)minDofs);
  PetscCall(CheckNonNegative(ocomm, "-solver_roundoff_floor", floorFactor_));
  // auto: only symmetric tangents go to CG + GAMG. The unsymmetric ones (particle-particle contact,
  // friction) need GMRES, and on them it lost: on the two spheres of case 4 at 33846 dofs, 2.4 s per
  // Newton iteration (1.65 s of it GAMG set-up) against 1.0 s per MUMPS LU, and at 5838 dofs its
  // inexact solves broke Newton's convergence so often that 68 of 87 steps needed stabilisation
  // (bench/case4_spheres.py).
  xmax_ = 0.0;
  for (double x : model_->disc().X()) xmax_ = std::max(xmax_, std::abs(x));
  iterative_ = mode == 2 || (mode == 0 && dim == 3 && model_->disc().numDofs() >= minDofs && model_->symmetricTangent());
  model_->sparsity().setNearNullSpace(iterative_);
  PetscCall(model_->createMatrix(&K_));
  PetscCall(model_->createVector(&U_));
  PetscCall(model_->createVector(&dUprev_));
  if (iterative_) PetscCall(model_->createVector(&Upred_));
  Vec R;
  PetscCall(model_->createVector(&R));
  MPI_Comm comm = PetscObjectComm((PetscObject)U_);
  PetscCall(SNESCreate(comm, &snes_));
  PetscCall(SNESSetFunction(snes_, R, FormFunction, this));
  PetscCall(VecDestroy(&R));
  PetscCall(SNESSetJacobian(snes_, K_, K_, FormJacobian, this));
  if (load_.energy_linesearch) PetscCall(SNESSetObjective(snes_, FormObjective, this));
  PetscCall(SNESSetType(snes_, SNESNEWTONLS));
  // Defaults owned by the formulation (any -snes_/-ksp_/-pc_ option overrides them):
  // absolute force tolerance ~1e-11 of the force scale E·L, relative 1e-9, direct solver, and at
  // most 8 iterations: a step not converged by then is stuck at a kink of the non-smooth residual
  // (a contact or plastic point switching right next to the iterate, where the line search can only
  // take vanishing steps), and cutting the step back is far cheaper than iterating on (measured on
  // plastic_disc_hard: a 23-iteration stall, gone with the cut-back). Steps that converge need 3-6
  // iterations; the rare 9th and 10th (plastic_disc_soft at h 0.01: one step of 515) cost more
  // than the cut-back that replaces them.
  PetscCall(SNESSetTolerances(snes_, 1e-11 * forceScale, 1e-9, 0.0, 8, 100000));
  PetscCall(SNESGetKSP(snes_, &ksp));
  PetscCall(KSPGetPC(ksp, &pc));
  if (iterative_) {
    // A relative linear tolerance of 1e-10 keeps Newton's convergence that of exact steps down to
    // its own relative tolerance 1e-9.
    PetscCall(KSPSetType(ksp, model_->symmetricTangent() ? KSPCG : KSPGMRES));
    PetscCall(KSPSetTolerances(ksp, 1e-10, PETSC_DEFAULT, PETSC_DEFAULT, 2000));
    PetscCall(PCSetType(pc, PCGAMG));
  } else {
    PetscCall(KSPSetType(ksp, KSPPREONLY));
    // MUMPS: measured on the Hertz disc (bench/solvers.py), its factorizations are 1.1-1.7x faster
    // than CHOLMOD's and 1.5-2x faster than UMFPACK's at 30k-63k dofs on this machine.
    PetscCall(PCSetType(pc, model_->symmetricTangent() ? PCCHOLESKY : PCLU));
    PetscCall(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  }
  PetscCall(SNESGetLineSearch(snes_, &ls));
  PetscCall(SNESLineSearchSetType(ls, SNESLINESEARCHBT));
  PetscCall(SNESLineSearchSetPreCheck(ls, PreCheck, this));
  PetscCall(SNESSetConvergenceTest(snes_, Converged, this, nullptr));
  PetscCall(SNESSetFromOptions(snes_));
  PetscCall(SetMumpsDefaults(pc));
  PetscFunctionReturn(0);
}

// One Newton solve from U_, with its counts and the linear solver's share of the time.
template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::newtonSolve(SNESConvergedReason &reason, PetscInt &its)
{
  PetscLogDouble t0, t1;
  PetscInt lits;
  PetscFunctionBeginUser;
  const double eval0 = model_->timings().assembly + model_->timings().contact;
  PetscCall(PetscTime(&t0));
  PetscCall(SNESSolve(snes_, nullptr, U_));
  PetscCall(PetscTime(&t1));
  // What SNESSolve spent outside our residual/tangent evaluations is the linear solver's.
  stats_->solveTime += (t1 - t0) - (model_->timings().assembly + model_->timings().contact - eval0);
  PetscCall(SNESGetConvergedReason(snes_, &reason));
  PetscCall(SNESGetIterationNumber(snes_, &its));
  PetscCall(SNESGetLinearSolveIterations(snes_, &lits));
  stats_->lastNewtonIts = (int)its;
  stats_->lastLinearIts = (int)lits;
  stats_->newtonIts += (int)its;
  stats_->linearIts += (int)lits;
  PetscFunctionReturn(0);
}

// The direct solver in place of SNES's Krylov solver, or back. SNESSetKSP takes a reference to the
// one it gets and drops the one it had, so the Krylov solver is kept alive by our own reference.
// The direct solver reads the options of the prefix fallback_ (-fallback_pc_factor_mat_solver_type).
template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::useDirectSolver(bool direct)
{
  PetscFunctionBeginUser;
  if (!direct) {
    PetscCall(SNESSetKSP(snes_, kspIterative_));
    PetscFunctionReturn(0);
  }
  if (!kspIterative_) {
    PetscCall(SNESGetKSP(snes_, &kspIterative_));
    PetscCall(PetscObjectReference((PetscObject)kspIterative_));
  }
  if (!kspDirect_) {
    PC pc;
    PetscCall(KSPCreate(PetscObjectComm((PetscObject)snes_), &kspDirect_));
    PetscCall(KSPSetOptionsPrefix(kspDirect_, "fallback_"));
    PetscCall(KSPSetType(kspDirect_, KSPPREONLY));
    PetscCall(KSPGetPC(kspDirect_, &pc));
    PetscCall(PCSetType(pc, model_->symmetricTangent() ? PCCHOLESKY : PCLU));
    PetscCall(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
    PetscCall(KSPSetFromOptions(kspDirect_));
    PetscCall(SetMumpsDefaults(pc));
  }
  PetscCall(SNESSetKSP(snes_, kspDirect_));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::trySolve(double t, double dt, bool &ok, double &shrink, std::string &why)
{
  const double dtPrev = dtPrev_;
  SNESConvergedReason reason;
  PetscInt its;
  PetscFunctionBeginUser;
  ok = false;
  shrink = 0.0;
  singular_ = false;
  // Contacts that may form in this step must have room in the tangent's sparsity.
  bool changed;
  PetscCall(model_->updateContactPattern(model_->committed(), changed));
  if (changed) {
    PetscCall(MatDestroy(&K_));
    PetscCall(model_->createMatrix(&K_));
    PetscCall(SNESSetJacobian(snes_, K_, K_, FormJacobian, this));
  }
  model_->setTrialTime(t + dt);
  // Predictor: extrapolate the last accepted increment (the bodies move at a steady rate, so the
  // particles in contact move with them). Fall back to the last state if that is not admissible.
  PetscCall(VecCopy(model_->committed(), U_));
  if (dtPrev > 0.0) PetscCall(VecAXPY(U_, dt / dtPrev, dUprev_));
  Vec R;
  PetscCall(SNESGetFunction(snes_, &R, nullptr, nullptr));
  PetscCall(model_->residual(U_, R));
  if (!model_->admissible() && dtPrev > 0.0) {
    PetscCall(VecCopy(model_->committed(), U_));
    PetscCall(model_->residual(U_, R));
  }
  if (!model_->admissible()) {
    // The bodies' own motion in the step, with the particles held where they are, pushes a point
    // through its halo: the step is too long for the gap it closes, which is no sign of a lost
    // path. Shorten it (as the entry control below does) until the motion fits; only at the
    // shortest step allowed is it a failure. Found on a poured bed, whose top particle the punch
    // reaches after an empty stroke at steps of 0.04 mm against a halo of 0.005 mm: four cut-backs
    // by half were counted as a lost path and sent the run into the explicit stage.
    why = "the rigid-body motion of the step pushes a point past its halo";
    if (dt > load_.dt_min) shrink = 0.25;
    PetscFunctionReturn(0);
  }
  // Contact entry control: a point entering contact in the predictor penetrates by about the
  // bodies' travel in the step, far beyond its equilibrium penetration, and Newton then spends
  // many iterations undoing the spurious contact force (and, in plastic particles, the plastic
  // flow it provokes). If the predicted penetration ratio jumps well above the committed one,
  // shorten the step in proportion before solving.
  {
    const double rc = committedRatio_, rp = model_->maxPenetrationRatio();
    const double limit = std::max(load_.entry_factor * rc, load_.entry_floor);
    if (load_.entry_factor > 0.0 && rp > limit && dt > load_.dt_min) {
      shrink = std::max(0.1, 0.9 * (limit - rc) / (rp - rc));
      PetscFunctionReturn(0);
    }
  }
  // R already holds the residual of the predictor (computed above for its admissibility and the
  // entry control): SNES starts from it instead of evaluating it a second time.
  if (iterative_) PetscCall(VecCopy(U_, Upred_));
  PetscCall(SNESSetInitialFunction(snes_, R));
  PetscCall(newtonSolve(reason, its));
  if (reason == SNES_DIVERGED_LINEAR_SOLVE && iterative_) {
    // A Krylov solve that fails says nothing about the static path (measured on a soft sphere at
    // 45k dofs: GAMG broke down after 0 iterations twice, and each time the run left for
    // stabilized stages). The same step again from its predictor, with a factorization.
    KSP ksp;
    KSPConvergedReason kreason;
    PetscCall(SNESGetKSP(snes_, &ksp));
    PetscCall(KSPGetConvergedReason(ksp, &kreason));
    PetscCall(PetscPrintf(PetscObjectComm((PetscObject)snes_),
                          "compax: t = %.6g: the iterative linear solver failed (%s): this load step is solved "
                          "with the direct solver\n", t + dt, KSPConvergedReasons[kreason]));
    stats_->linearFallbacks++;
    PetscCall(useDirectSolver(true));
    PetscCall(VecCopy(Upred_, U_));
    const PetscErrorCode ierr = newtonSolve(reason, its);
    PetscCall(useDirectSolver(false));
    PetscCall(ierr);
  }
  ok = reason > 0;
  if (reason == SNES_DIVERGED_LINE_SEARCH) PetscCall(acceptAtFloor(ok));
  if (!ok) {
    // The diagnosis: how far Newton got, and how its last correction compares with the motion the
    // step prescribes. A correction far beyond it, which the line search cannot use, means the
    // tangent is nearly singular: the quasi-static path is lost (measured on case1/case2 hard-soft
    // mixtures: corrections of 3e-4..2e-2 mm against 1e-6 mm of prescribed motion).
    PetscReal fnorm, dnorm, mnorm = 0.0, atol, rtol, stol;
    PetscInt maxit, maxf;
    Vec dU;
    PetscCall(SNESGetFunctionNorm(snes_, &fnorm));
    PetscCall(SNESGetSolutionUpdate(snes_, &dU));
    PetscCall(VecNorm(dU, NORM_INFINITY, &dnorm));
    if (dtPrev > 0.0) PetscCall(VecNorm(dUprev_, NORM_INFINITY, &mnorm));
    mnorm *= dtPrev > 0.0 ? dt / dtPrev : 0.0;
    PetscCall(SNESGetTolerances(snes_, &atol, &rtol, &stol, &maxit, &maxf));
    std::ostringstream s;
    s.precision(3);
    s << SNESConvergedReasons[reason] << ": |R| " << fnorm << " N/mm after " << its
      << " iterations (tolerance " << std::max({atol, floor_, rtol * fnorm0_}) << "), last Newton correction "
      << dnorm << " mm";
    singular_ = mnorm > 0.0 && dnorm > 100.0 * mnorm;
    if (singular_)
      s << ", " << dnorm / mnorm << " times the step's motion: the tangent is nearly singular and "
        << "the quasi-static path is lost (an instability or particle rearrangement)";
    why = s.str();
  }
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::solveAtCommittedTime(int itFactor, bool &ok, double &norm,
                                                            SNESConvergedReason &reason)
{
  Vec R;
  PetscReal atol, rtol, stol, fn;
  PetscInt maxit, maxf, its;
  PetscFunctionBeginUser;
  model_->setTrialTime(model_->committedTime());
  PetscCall(VecCopy(model_->committed(), U_));
  PetscCall(SNESGetFunction(snes_, &R, nullptr, nullptr));
  PetscCall(model_->residual(U_, R));
  PetscCall(residualNorm(R, fn));
  norm = fn;
  ok = true;
  reason = SNES_CONVERGED_FNORM_ABS;
  PetscCall(SNESGetTolerances(snes_, &atol, &rtol, &stol, &maxit, &maxf));
  PetscCall(roundOffFloor(U_));
  if (norm <= std::max(atol, floor_)) {
    residualSum_ = std::sqrt((double)model_->disc().numDofs()) * norm;
    PetscFunctionReturn(0);
  }
  PetscCall(SNESSetTolerances(snes_, atol, rtol, stol, itFactor * maxit, maxf));
  PetscCall(SNESSetInitialFunction(snes_, R));
  PetscCall(SNESSolve(snes_, nullptr, U_));
  PetscCall(SNESSetTolerances(snes_, atol, rtol, stol, maxit, maxf));
  PetscCall(SNESGetConvergedReason(snes_, &reason));
  PetscCall(SNESGetIterationNumber(snes_, &its));
  stats_->lastNewtonIts = (int)its;
  stats_->newtonIts += (int)its;
  ok = reason > 0;
  if (ok) {
    PetscCall(model_->commit(U_));
    committedRatio_ = model_->maxPenetrationRatio();
    PetscCall(noteResidual());
  }
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::equilibrate()
{
  bool ok;
  double norm;
  SNESConvergedReason reason;
  PetscFunctionBeginUser;
  // Shortening a load step cannot make an initial imbalance easier: it gets ten times the budget.
  PetscCall(solveAtCommittedTime(10, ok, norm, reason));
  // Abandoned for a stop request (the controller stops before the first step).
  if (!ok && StopRequested()) PetscFunctionReturn(0);
  PetscCheck(ok, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED,
             "the initial state is out of balance (residual %g N/mm, e.g. a particle starting inside a "
             "halo) and Newton could not equilibrate it (%s)",
             norm, SNESConvergedReasons[reason]);
  PetscCall(PetscInfo(snes_, "initial state equilibrated from residual %g\n", norm));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::resume(bool &ok)
{
  double norm;
  SNESConvergedReason reason;
  PetscFunctionBeginUser;
  PetscCall(solveAtCommittedTime(2, ok, norm, reason));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::noteResidual()
{
  PetscReal fnorm;
  PetscFunctionBeginUser;
  PetscCall(SNESGetFunctionNorm(snes_, &fnorm));
  residualSum_ = std::sqrt((double)model_->disc().numDofs()) * fnorm;
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::begin()
{
  PetscFunctionBeginUser;
  dtPrev_ = 0.0;
  PetscCall(VecZeroEntries(dUprev_));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::restartPredictor()
{
  PetscFunctionBeginUser;
  dtPrev_ = 0.0;
  PetscCall(VecZeroEntries(dUprev_));
  committedRatio_ = model_->maxPenetrationRatio();
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::step(double t, double dt, StepResult &result)
{
  PetscFunctionBeginUser;
  result = StepResult();
  bool ok;
  PetscCall(trySolve(t, dt, ok, result.shrink, result.reason));
  result.singular = singular_;
  if (!ok) PetscFunctionReturn(0);
  PetscCall(VecWAXPY(dUprev_, -1.0, model_->committed(), U_));
  PetscCall(model_->commit(U_));
  committedRatio_ = model_->maxPenetrationRatio();
  dtPrev_ = dt;
  PetscCall(noteResidual());
  result.converged = true;
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::save(StateArchive &a) const
{
  PetscFunctionBeginUser;
  PetscCall(a.putVec("newton.du_prev", dUprev_));
  a.put("newton.scalars", std::vector<double>{dtPrev_, committedRatio_, residualSum_, (double)kmax_});
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::load(const StateArchive &a)
{
  std::vector<double> s;
  PetscFunctionBeginUser;
  PetscCall(a.getVec("newton.du_prev", dUprev_));
  PetscCall(a.get("newton.scalars", s, 4));
  dtPrev_ = s[0], committedRatio_ = s[1], residualSum_ = s[2], kmax_ = s[3];
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode QuasiStaticSolver<dim>::rebuildMatrix()
{
  PetscFunctionBeginUser;
  PetscCall(MatDestroy(&K_));
  PetscCall(model_->createMatrix(&K_));
  PetscCall(SNESSetJacobian(snes_, K_, K_, FormJacobian, this));
  PetscFunctionReturn(0);
}

template class QuasiStaticSolver<2>;
template class QuasiStaticSolver<3>;

}  // namespace compax
