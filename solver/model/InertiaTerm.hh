// The inertia of an implicit dynamic step as a residual term (backward Euler): with the lumped
// mass M and the step Δt, the step's equation M (u − u*)/Δt² + R(u) = 0, u* = u_n + Δt v_n the
// position the particles would reach coasting, is R(u) plus a spring M/Δt² from every dof to u*.
// Off (and free) outside dynamic stages.
#pragma once

#include <vector>

#include "solver/model/ResidualTerm.hh"

namespace compax {

class InertiaTerm : public ResidualTerm {
 public:
  // mass: the lumped mass per dof (t/mm).
  void setup(std::vector<double> mass) { mass_ = std::move(mass); }
  // From now on the term acts, for a step dt towards the coasting position target (per dof).
  void activate(double dt, std::vector<double> target)
  {
    dt_ = dt;
    target_ = std::move(target);
    on_ = true;
  }
  void deactivate() { on_ = false; }
  bool active() const { return on_; }
  Account account() const override { return Account::Assembly; }
  PetscErrorCode evaluate(const TermInput &in, double *R, Mat K) override;
  // ½ Σ M (u − u*)²/Δt² at the last evaluation: the term's part of the incremental potential.
  double energy() const { return energy_; }
  const std::vector<double> &mass() const { return mass_; }

 private:
  std::vector<double> mass_, target_;
  double dt_ = 0.0, energy_ = 0.0;
  bool on_ = false;
};

}  // namespace compax
