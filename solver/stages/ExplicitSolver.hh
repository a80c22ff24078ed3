// Explicit dynamic stage: central differences with a lumped mass and variable time increments
// (the paper's eqs 2-4),
//   v_{n+1/2} = v_{n-1/2} + ½(Δt_{n-1} + Δt_n) a_n,   u_{n+1} = u_n + Δt_n v_{n+1/2},
//   a_{n+1} = −M⁻¹ R(u_{n+1}; t_{n+1}),
// R the model's static residual (internal minus contact forces) with the rigid bodies at their
// prescribed position at t_{n+1}. Every step is committed (material and contact history advance).
//
// Why not PETSc TS (TSBASICSYMPLECTIC is velocity Verlet, the same scheme): a step here must be
// rejected and retried when it pushes a point past a halo barrier, history must be committed
// exactly once per accepted step, the velocity-dependent forces (damping) must use the lagged
// half-step velocity, and the stage ends on a condition on the state (kinetic energy decayed) that
// the hybrid controller checks between steps. TS's RHS callbacks see trial states without knowing
// whether they will be kept, so each of these would need a workaround; a 150-line loop over the
// Model's own residual does all of them directly.
//
// Damping (both off by default): mass-proportional, force −α M v; and local non-viscous (Cundall),
// force −β |f_i| sign(v_i) per dof with f the unbalanced force: scale-free, it damps rearrangement
// without a frequency to tune. Their work is accumulated as the damping dissipation.
// Mass scaling (off by default): all masses are scaled by one factor so that the stable step is
// at least -explicit_mass_scaling_dt; the added mass is reported.
#pragma once

#include <petscvec.h>

#include <vector>

#include "solver/model/Model.hh"
#include "solver/stages/SolverStats.hh"
#include "solver/stages/StableTimeStep.hh"

namespace compax {

struct ExplicitSettings {
  double safety = 0.8;          // -explicit_dt_safety: Δt = safety · 2/ω_max
  double dt = 0.0;              // -explicit_dt: fixed increment (0: the estimate)
  double massScalingDt = 0.0;   // -explicit_mass_scaling_dt (0: off)
  bool massScalingLocal = false;  // -explicit_mass_scaling_local: per node, not one factor
  bool gershgorin = false;      // -explicit_dt_estimate gershgorin: row-sum bound, not power iteration
  double dampingMass = 0.0;     // -explicit_damping_mass α (1/s)
  double dampingLocal = -1.0;   // -explicit_damping_local β (< 0: the mode's default)
  int estimateEvery = 10;       // -explicit_dt_every
  int outputEvery = 100;        // -explicit_output_every
};

template <int dim>
class ExplicitSolver {
 public:
  ~ExplicitSolver();
  static PetscErrorCode ReadSettings(MPI_Comm comm, ExplicitSettings &s);
  // dampingLocalDefault: β when -explicit_damping_local is not given (the hybrid controller
  // damps its stages; an always-explicit run is undamped unless asked).
  PetscErrorCode setup(Model<dim> *model, const ExplicitSettings &s, double dampingLocalDefault,
                       SolverStats *stats);
  // Starts a stage from the model's committed state with velocity V0 (null: at rest).
  // massScalingDt > 0 overrides -explicit_mass_scaling_dt for this stage (the hybrid controller
  // scales the mass so a stage covers its load interval in a set number of steps).
  PetscErrorCode begin(Vec V0, double massScalingDt = 0.0);
  // Hold the rigid bodies where they are (the load time stops; the dynamic clock goes on): the
  // settling phase of a hybrid stage, a dynamic relaxation at fixed load.
  // extraDamping: mass-proportional damping added while held, as a fraction of ω_max (a
  // dimensionless rate: 0.01 damps a mode of ω_max/100 critically).
  void holdLoad(bool on, double extraDamping = 0.0)
  {
    hold_ = on;
    holdDamping_ = on ? extraDamping : 0.0;
  }
  // One step, committed; tEnd caps the increment. Not converged, with a diagnosis, when the state
  // diverges (energy out of bounds, NaN) or no increment respects a barrier.
  PetscErrorCode step(double tEnd, StepResult &result);
  PetscErrorCode end();  // leaves the stage: restores the static solver's settings in the model
  // What carries over from one stage to the next (the scaled masses, the estimate's memory): a
  // checkpoint is taken between stages.
  PetscErrorCode save(StateArchive &a) const;
  PetscErrorCode load(const StateArchive &a);
  PetscErrorCode dropMatrix() { return stable_.dropMatrix(); }

  double kineticEnergy() const { return kinetic_; }
  // |R|_2 of the static residual at the current state (the unbalanced force).
  PetscErrorCode residualNorm(double &norm) const
  {
    PetscReal n;
    PetscFunctionBeginUser;
    PetscCall(VecNorm(R_, NORM_2, &n));
    norm = n;
    PetscFunctionReturn(0);
  }
  double lastDt() const { return dtPrev_; }
  double stableDt() const { return dtStable_; }
  Vec velocity() const { return V_; }
  Vec solution() const { return U_; }
  const ExplicitSettings &settings() const { return set_; }

 private:
  PetscErrorCode estimateDt();
  PetscErrorCode accelerations(Vec R);  // A = −M⁻¹R (+ local damping), from R at U_

  Model<dim> *model_ = nullptr;
  ExplicitSettings set_;
  SolverStats *stats_ = nullptr;
  StableTimeStep<dim> stable_;
  std::vector<double> m0_, m_;  // physical and (scaled) lumped mass per dof
  double scale_ = 1.0;          // mass scaling factor
  Vec U_ = nullptr, V_ = nullptr, A_ = nullptr, R_ = nullptr, Usave_ = nullptr, Fd_ = nullptr;  // Fd: local damping force
  double dtPrev_ = 0.0, dtStable_ = 0.0, kinetic_ = 0.0, budget_ = 0.0, tiny_ = 0.0;
  // A hybrid stage's mass is scaled to put its increment at the stable limit itself: it estimates
  // that limit from the Gershgorin bound (see begin).
  bool bounded_ = false;
  double lastRatio_ = 0.0;
  int sinceEstimate_ = 0, sinceShrink_ = 0;
  bool hold_ = false;
  double holdDamping_ = 0.0;
  std::uint64_t lastSignature_ = 0;
};

}  // namespace compax
