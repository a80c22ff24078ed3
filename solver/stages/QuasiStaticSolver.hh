// Quasi-static Newton (PETSc SNES) over adaptive load steps of the rigid-body motion.
//
// Each step moves the rigid bodies to t + Δt, predicts the displacement by extrapolating the last
// increment, and solves R(u; t + Δt) = 0. Convergence means "residual small AND contact active set
// unchanged since the previous iterate" (a converged residual with a still-changing active set is a
// coincidence, not equilibrium). A line-search pre-check shortens any Newton step that would push a
// point past its halo barrier. A step either converges and is committed, or leaves the committed
// state as it was with a diagnosis: what to do then (cut the step, change stage) is the stage
// controller's decision (solver/stages/StageController.hh).
#pragma once

#include <petscsnes.h>

#include <string>

#include "utils/StateArchive.hh"
#include "solver/model/Model.hh"
#include "solver/stages/LoadSettings.hh"
#include "solver/stages/SolverStats.hh"

namespace compax {

template <int dim>
class QuasiStaticSolver {
 public:
  ~QuasiStaticSolver();
  // stats: where Newton's and the linear solver's counts and times accumulate.
  PetscErrorCode setup(Model<dim> *model, const LoadSettings &load, double forceScale, SolverStats *stats);
  // Before the first load step: no previous increment to extrapolate.
  PetscErrorCode begin();
  // A scene may start out of balance (a particle placed inside a halo, pressed by it). That is not
  // a load increment: it is resolved once, at the start time, with a larger iteration budget.
  PetscErrorCode equilibrate();
  // One load step from the committed state at t to t + dt (the bodies' motion over it); commits
  // the balanced state when Newton converges. Never changes stage: the controller decides what a
  // failure means.
  PetscErrorCode step(double t, double dt, StepResult &result);
  // Newton at the committed time from the committed state (a hand-back from an explicit stage):
  // commits the balanced state when it converges.
  PetscErrorCode resume(bool &ok);
  // After another stage moved the model: the next predictor starts from its state, without an
  // increment to extrapolate.
  PetscErrorCode restartPredictor();
  // The predictor, entry control and round-off floor's memory of the last steps (a checkpoint).
  PetscErrorCode save(StateArchive &a) const;
  PetscErrorCode load(const StateArchive &a);
  // A fresh Newton matrix from the model's pattern: its structure then depends on the pattern
  // alone, not on every entry inserted since it was created (explicit zeros of contacts gone),
  // and its factorization starts with a fresh analysis. Done at every checkpoint, by the run that
  // writes it and by the run that restarts from it, so both continue bit for bit.
  PetscErrorCode rebuildMatrix();
  // A bound of the 1-norm of the residual Newton left at the last committed state: √n ‖R‖₂.
  double residualSumBound() const { return residualSum_; }
  // The last accepted increment and its step (0: none): the velocity a dynamic stage starts with.
  Vec lastIncrement() const { return dUprev_; }
  double lastStep() const { return dtPrev_; }
  SNES snes() const { return snes_; }
  Vec solution() const { return U_; }

 private:
  static PetscErrorCode FormFunction(SNES, Vec, Vec, void *);
  static PetscErrorCode FormJacobian(SNES, Vec, Mat, Mat, void *);
  static PetscErrorCode FormObjective(SNES, Vec, PetscReal *, void *);
  static PetscErrorCode PreCheck(SNESLineSearch, Vec, Vec, PetscBool *, void *);
  static PetscErrorCode Converged(SNES, PetscInt, PetscReal, PetscReal, PetscReal,
                                  SNESConvergedReason *, void *);
  PetscErrorCode solveAtCommittedTime(int itFactor, bool &ok, double &norm, SNESConvergedReason &reason);
  PetscErrorCode trySolve(double t, double dt, bool &ok, double &shrink, std::string &why);
  PetscErrorCode noteResidual();
  // |R| as Newton's tolerances read it (R null: SNES's function vector).
  PetscErrorCode residualNorm(Vec R, PetscReal &norm) const;
  PetscErrorCode roundOffFloor(Vec u);
  bool stagnant(SNES snes, double fnorm, double atol) const;
  PetscErrorCode acceptAtFloor(bool &ok);
  PetscErrorCode newtonSolve(SNESConvergedReason &reason, PetscInt &its);
  PetscErrorCode useDirectSolver(bool direct);

  Model<dim> *model_ = nullptr;
  LoadSettings load_;
  SNES snes_ = nullptr;
  Mat K_ = nullptr;
  Vec U_ = nullptr, dUprev_ = nullptr;
  Vec Upred_ = nullptr;          // the step's predictor, kept for a retry with the direct solver
  KSP kspIterative_ = nullptr;   // SNES's own Krylov solver (a reference held while the direct one stands in)
  KSP kspDirect_ = nullptr;      // the direct solver a failed iterative solve falls back to (made at the first)
  SolverStats *stats_ = nullptr;
  std::uint64_t lastSignature_ = 0;
  double fnorm0_ = 0.0;
  double committedRatio_ = 0.0;  // max penetration ratio of the last accepted state
  double dtPrev_ = 0.0;          // the last accepted step (0: none to extrapolate)
  double residualSum_ = 0.0;     // residualSumBound()
  PetscReal floorFactor_ = 10.0;  // C of the round-off floor (roundOffFloor; -solver_roundoff_floor)
  Vec diag_ = nullptr;           // the tangent's diagonal (work)
  PetscReal kmax_ = 0.0;         // its largest entry, at the last tangent
  double xmax_ = 0.0;            // the largest reference coordinate
  double floor_ = 0.0;           // the round-off floor of the current iterate
  double umax_ = 0.0;            // its largest displacement
  bool singular_ = false;  // the last failed solve's correction dwarfed the step's motion
  bool iterative_ = false;  // Krylov + algebraic multigrid instead of a direct factorization
};

}  // namespace compax
