// Springs and dashpots from every node to its last accepted position, as one residual term.
//
// Regularisation: a spring of stiffness α·E/L² per unit volume (L the particle diameter). It
// removes the rigid-body modes of particles that float or touch at one point; at a converged step
// it exerts α·E/L²·Δu, so its effect on equilibrium is of relative order α (checked by a test).
// Off in explicit stages: mass does that there, and the springs would be an external drag.
//
// Viscous stabilisation (as Abaqus' *STATIC, STABILIZE): a dashpot c = η·E/L²·V·T per node (T the
// load duration), which a step of length Δt sees as a spring c/Δt to its last accepted position.
// Why a dashpot and not a larger spring: at a lost static path (the case-1 columns of frictionless
// discs buckle sideways near density 0.80: the failing Newton correction is a lateral slide of the
// disc contacts, 3.4e-4 mm against 1e-7 mm of step motion) the load steps shrink, and c/Δt then
// grows until it outweighs the negative stiffness of the unstable mode, so Newton converges again
// and the mode creeps on at the rate the dashpots allow. On a stable path the force is c times the
// velocity, a drag of about η·E/L²·V·T·v / F (measured 0.017% of the force on the soft plastic
// disc at η = 1e-6: tests/integration/test_stabilization.py).
#pragma once

#include <vector>

#include "solver/model/ResidualTerm.hh"

namespace compax {

template <int dim>
class NodeSprings : public ResidualTerm {
 public:
  // weight: E/L²·V per node (the dashpots' scale); spring: the regularising stiffness per node,
  // computed by the caller in its own order of operations (the symmetric mixture cell's isostatic
  // path is a bifurcation point, and a last-bit change of the springs there broke σx = σy by 12%,
  // measured); T: the load duration.
  void setup(std::vector<double> weight, std::vector<double> spring, double T)
  {
    weight_ = std::move(weight);
    spring_ = std::move(spring);
    T_ = T;
  }
  Account account() const override { return Account::None; }
  PetscErrorCode evaluate(const TermInput &in, double *R, Mat K) override;

  void setRegularization(bool on) { regularize_ = on; }
  bool regularization() const { return regularize_; }
  // η of the dashpots (0: none), and whether they act (the hybrid's stabilized stages switch them).
  void setStabilization(double eta);
  void setStabilized(bool on) { stabilized_ = on && !coef_.empty(); }
  bool stabilized() const { return stabilized_; }
  bool stabilizationAvailable() const { return !coef_.empty(); }
  // At the last evaluation: |dashpot forces| (2-norm, N/mm), the springs' energy, and ½ Σ (c/Δt)
  // Δu², half the dashpots' work over the step.
  double stabilizationForce() const { return stabForce_; }
  // Σ over the dofs of |spring + dashpot force|: what the springs and dashpots hold the particles
  // with, which is not part of the physical static problem.
  double forceSum() const { return force1_; }
  double energy() const { return springEnergy_; }
  double stabilizationEnergy() const { return stabEnergy_; }

 private:
  std::vector<double> weight_, spring_, coef_;  // per node: E/L²·V, α·E/L²·V, the dashpot c (empty: off)
  double T_ = 0.0;
  bool regularize_ = true, stabilized_ = false;
  double stabForce_ = 0.0, force1_ = 0.0, springEnergy_ = 0.0, stabEnergy_ = 0.0;
};

}  // namespace compax
