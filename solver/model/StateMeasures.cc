#include "solver/model/StateMeasures.hh"

#include <algorithm>
#include <cmath>

#include "solver/model/Model.hh"

namespace compax {

template <int dim>
PetscErrorCode StateMeasures<dim>::setup(MPI_Comm comm, const std::vector<std::string> &walls,
                                         const Model<dim> &model)
{
  PetscFunctionBeginUser;
  hasDie_ = !walls.empty();
  if (hasDie_) PetscCall(die_.setup(comm, walls, model.bodies(), model.committedTime()));
  PetscFunctionReturn(0);
}

template <int dim>
EnergyBalance StateMeasures<dim>::Balance(const Model<dim> &m, const StageEnergies &stage)
{
  EnergyBalance e;
  const double Ek = stage.kinetic, Dp = m.plasticDissipation(), Dc = m.contactDissipation();
  const double Dd = stage.damping + m.energy().stabilizationDissipation(), W = stage.initialKinetic + m.energy().externalWork();
  const double stored = Ek + m.energy().strainEnergy() + m.energy().contactEnergy() + Dp + Dc + Dd + m.fractureDissipation();
  const double scale = std::max({std::abs(W), stored, 1e-300});
  e.kinetic = Ek;
  e.contactDissipation = Dc;
  e.damping = Dd;
  e.error = std::abs(W - stored) / scale;
  return e;
}

template <int dim>
PetscErrorCode StateMeasures<dim>::compute(const Model<dim> &model, const StageEnergies &stage, Values &v) const
{
  PetscFunctionBeginUser;
  v.energy = Balance(model, stage);
  if (hasDie_) PetscCall(die_.compute(model, model.committed(), v.die));
  PetscFunctionReturn(0);
}

template class StateMeasures<2>;
template class StateMeasures<3>;

}  // namespace compax
