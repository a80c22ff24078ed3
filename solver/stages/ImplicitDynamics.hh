// The state of an implicit dynamic stage (backward Euler with the lumped mass, as Abaqus/Standard's
// *DYNAMIC, APPLICATION=QUASI-STATIC): the velocities, and what each step does with them. The
// step's equation M (u_{n+1} − u_n − Δt v_n)/Δt² + R(u_{n+1}; t_{n+1}) = 0 is solved by the
// quasi-static Newton solver with the model's inertia term on; v_{n+1} = (u_{n+1} − u_n)/Δt.
//
// Why backward Euler: its step is set by accuracy, not stability (unconditionally stable), and its
// numerical dissipation damps the modes the step does not resolve, so a mechanism snaps through in
// a few small steps and the motion dies out as the steps grow again; its energy identity
// ΔE_kin + ½ΔvᵀMΔv + Δuᵀf_int = Δuᵀf_ext names the dissipation ½ΔvᵀMΔv ≥ 0 exactly, which goes into
// D_damping.
#pragma once

#include <petscvec.h>

#include "solver/model/Model.hh"

namespace compax {

template <int dim>
class ImplicitDynamics {
 public:
  ~ImplicitDynamics();
  PetscErrorCode setup(Model<dim> *model);
  // Starts a stage from the committed state with velocity v = dU/dt (dt = 0: at rest).
  PetscErrorCode begin(Vec dU, double dt);
  // Before an attempt of a step dt from the committed state.
  PetscErrorCode prepare(double dt);
  // After the attempt converged and was committed.
  PetscErrorCode accepted(double dt);
  void end() { model_->inertia().deactivate(); }

  double kineticEnergy() const { return kinetic_; }
  // Of the last step: ½ΔvᵀMΔv, and Σ |M Δv/Δt| over the dofs (the inertia forces).
  double stepDissipation() const { return dissipation_; }
  double inertiaForce() const { return inertia_; }

 private:
  Model<dim> *model_ = nullptr;
  Vec V_ = nullptr, Un_ = nullptr;  // velocity, and the state the step starts from
  double kinetic_ = 0.0, dissipation_ = 0.0, inertia_ = 0.0;
};

}  // namespace compax
