#include "solver/model/StateMeasures.hh"

#include <algorithm>
#include <cmath>

#include "solver/model/Model.hh"

namespace compax {

template <int dim>
PetscErrorCode StateMeasures<dim>::setup(MPI_Comm comm, const std::vector<std::string> &walls,
                                         const Model<dim> &model, double energyScale)
{
  PetscFunctionBeginUser;
  hasDie_ = !walls.empty();
  PetscCheck(!(hasDie_ && model.image().active()), comm, PETSC_ERR_SUP,
             "-die_walls with -symmetry_planes is not supported: the die region would be bounded by the planes too");
  energyScale_ = energyScale;
  if (hasDie_) PetscCall(die_.setup(comm, walls, model.bodies(), model.committedTime()));
  PetscFunctionReturn(0);
}

template <int dim>
EnergyBalance StateMeasures<dim>::Balance(const Model<dim> &m, const StageEnergies &stage, double floor)
{
  EnergyBalance e;
  const EnergyLedger &ledger = m.energy();
  const double Ek = stage.kinetic, Dp = m.plasticDissipation(), Dc = m.contactDissipation();
  const double Dd = stage.damping + ledger.stabilizationDissipation(), W = stage.initialKinetic + ledger.externalWork();
  const double stored = Ek + ledger.strainEnergy() + ledger.contactEnergy() + Dp + Dc + Dd + m.fractureDissipation();
  const double scale = std::max({std::abs(W), stored, floor, 1e-300});
  e.kinetic = Ek;
  e.contactDissipation = Dc;
  e.damping = Dd;
  e.error = std::abs(W - stored) / scale;
  return e;
}

template <int dim>
PetscErrorCode StateMeasures<dim>::compute(const Model<dim> &model, const StageEnergies &stage, Values &v)
{
  PetscFunctionBeginUser;
  // The floor: a millionth of the most work done so far, and 1e-12 E·L² (the explicit stage's
  // energy floor). Without it the first rows of a run, where both sides are round-off, showed an
  // error of 1 (|W − stored| over a side of the same size).
  maxWork_ = std::max(maxWork_, std::abs(stage.initialKinetic + model.energy().externalWork()));
  v.energy = Balance(model, stage, std::max(1e-6 * maxWork_, 1e-12 * energyScale_));
  typename Model<dim>::BodyVec sum = Model<dim>::BodyVec::Zero();
  double largest = 0.0;
  // The symmetry planes are supports too: they balance the bodies of a reduced model.
  for (const auto *forces : {&model.bodyForce(), &model.planeForce()})
    for (const auto &f : *forces) {
      sum += f;
      largest = std::max(largest, f.norm());
    }
  v.forceImbalance = largest > 0.0 ? sum.norm() / largest : 0.0;
  // Against the largest rigid-body force, as force_imbalance is: the resultant of the unbalanced
  // forces, which is what unbalances the rigid-body forces, is at most their sum of magnitudes.
  v.quasiStatic = stage.unbalancedForce <= kQuasiStaticTol * largest;
  const double stored = model.energy().strainEnergy() + model.energy().contactEnergy();
  v.kineticRatio = stored > 0.0 ? stage.kinetic / stored : 0.0;
  if (hasDie_) PetscCall(die_.compute(model, model.committed(), v.die));
  PetscFunctionReturn(0);
}

template class StateMeasures<2>;
template class StateMeasures<3>;

}  // namespace compax
