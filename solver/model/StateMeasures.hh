// The quantities of the committed state that both the stage controller (its stop rules: the
// energy guard, -stop_relative_density) and the recorder (history.csv) read: the energy balance,
// the balance of the rigid-body forces and whether the state is quasi-static, and, in a die, the
// relative density and the die stresses. Computed once per recorded state, here below both, so
// output never feeds control.
#pragma once

#include <string>
#include <vector>

#include "solver/model/DieMeasures.hh"

namespace compax {

template <int dim>
class Model;

// What the stage knows of the state and the model does not hold: the kinetic energy of the state,
// that of the initial velocities, what explicit-stage damping has removed so far (N·mm/mm), and
// the forces beyond those of the static problem (Σ over the dofs of |force|, N/mm: Newton's
// residual, the dashpots', or inertia and damping).
struct StageEnergies {
  double kinetic = 0.0, initialKinetic = 0.0, damping = 0.0;
  double unbalancedForce = 0.0;
};

// E_kin(0) + W_ext = E_kin + E_strain + E_contact + D_plastic + D_contact + D_damping +
// D_fracture; `error` is its defect relative to the larger of the two sides, or to a floor where
// both are small (see StateMeasures::Balance). E_strain includes the elastic energy of the
// cohesive links.
struct EnergyBalance {
  double kinetic = 0.0;             // E_kin
  double contactDissipation = 0.0;  // D_contact
  double damping = 0.0;             // D_damping: explicit-stage damping and the dashpots' work
  double error = 0.0;               // energy_error
};

template <int dim>
class StateMeasures {
 public:
  // A state is quasi-static when the forces beyond the static problem's (as a sum of magnitudes
  // over the dofs) are at most this fraction of the largest rigid-body force.
  static constexpr double kQuasiStaticTol = 0.01;
  struct Values {
    EnergyBalance energy;
    // |Σ rigid-body forces| / max |rigid-body force| (0 without forces): 0 when they balance.
    double forceImbalance = 0.0;
    bool quasiStatic = true;
    double kineticRatio = 0.0;  // E_kin / (E_strain + E_contact) (0 when nothing is stored)
    typename DieMeasures<dim>::Values die;  // zero without a die
  };
  // walls: -die_walls (empty: no die). Checks that they bound a region at the model's time.
  // energyScale: E·L², whose 1e-12 is the energy_error's absolute floor.
  PetscErrorCode setup(MPI_Comm comm, const std::vector<std::string> &walls, const Model<dim> &model,
                       double energyScale);
  bool hasDie() const { return hasDie_; }
  // The largest work so far (the energy error's floor): a checkpoint carries it.
  double maxWork() const { return maxWork_; }
  void setMaxWork(double w) { maxWork_ = w; }
  PetscErrorCode compute(const Model<dim> &model, const StageEnergies &stage, Values &v);
  // floor: the energy below which neither side counts as work done.
  static EnergyBalance Balance(const Model<dim> &model, const StageEnergies &stage, double floor);

 private:
  DieMeasures<dim> die_;
  bool hasDie_ = false;
  double energyScale_ = 0.0, maxWork_ = 0.0;
};

}  // namespace compax
