// The quantities of the committed state that both the stage controller (its stop rules: the
// energy guard, -stop_relative_density) and the recorder (history.csv) read: the energy balance
// and, in a die, the relative density and the die stresses. Computed once per recorded state, here
// below both, so output never feeds control.
#pragma once

#include <string>
#include <vector>

#include "solver/model/DieMeasures.hh"

namespace compax {

template <int dim>
class Model;

// The stage's own energies, which the model does not hold: the kinetic energy of the state, that
// of the initial velocities, and what explicit-stage damping has removed so far (N·mm/mm).
struct StageEnergies {
  double kinetic = 0.0, initialKinetic = 0.0, damping = 0.0;
};

// E_kin(0) + W_ext = E_kin + E_strain + E_contact + D_plastic + D_contact + D_damping +
// D_fracture; `error` is its defect relative to the larger of the two sides (so it is bounded and
// defined at the start). E_strain includes the elastic energy of the cohesive links.
struct EnergyBalance {
  double kinetic = 0.0;             // E_kin
  double contactDissipation = 0.0;  // D_contact
  double damping = 0.0;             // D_damping: explicit-stage damping and the dashpots' work
  double error = 0.0;               // energy_error
};

template <int dim>
class StateMeasures {
 public:
  struct Values {
    EnergyBalance energy;
    typename DieMeasures<dim>::Values die;  // zero without a die
  };
  // walls: -die_walls (empty: no die). Checks that they bound a region at the model's time.
  PetscErrorCode setup(MPI_Comm comm, const std::vector<std::string> &walls, const Model<dim> &model);
  bool hasDie() const { return hasDie_; }
  PetscErrorCode compute(const Model<dim> &model, const StageEnergies &stage, Values &v) const;
  static EnergyBalance Balance(const Model<dim> &model, const StageEnergies &stage);

 private:
  DieMeasures<dim> die_;
  bool hasDie_ = false;
};

}  // namespace compax
