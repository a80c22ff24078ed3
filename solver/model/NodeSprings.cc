#include "solver/model/NodeSprings.hh"

#include <cmath>

namespace compax {

template <int dim>
void NodeSprings<dim>::setStabilization(double eta)
{
  coef_.assign(weight_.size(), 0.0);
  for (size_t n = 0; n < weight_.size(); ++n) coef_[n] = eta * T_ * weight_[n];
  if (eta <= 0.0) coef_.clear();
}

template <int dim>
PetscErrorCode NodeSprings<dim>::evaluate(const TermInput &in, double *R, Mat K)
{
  PetscFunctionBeginUser;
  springEnergy_ = stabEnergy_ = 0.0;
  double stabForce2 = 0.0, force1 = 0.0;
  const double stepTime = in.t - in.tn;
  const bool stab = regularize_ && stabilized_ && !coef_.empty() && stepTime > 0.0;
  const int nn = (int)spring_.size();
  for (int n = 0; n < nn && regularize_; ++n) {
    const double ks = stab ? coef_[n] / stepTime : 0.0, k = spring_[n] + ks;
    for (int i = 0; i < dim; ++i) {
      const PetscInt row = n * dim + i;
      const double d = in.u[row] - in.un[row];
      springEnergy_ += 0.5 * spring_[n] * d * d;
      stabEnergy_ += 0.5 * ks * d * d;
      stabForce2 += ks * d * ks * d;
      force1 += std::abs(k * d);
      if (R) R[row] += k * d;
      if (K && k > 0.0) PetscCall(MatSetValue(K, row, row, k, ADD_VALUES));
    }
  }
  stabForce_ = std::sqrt(stabForce2);
  force1_ = force1;
  PetscFunctionReturn(0);
}

template class NodeSprings<2>;
template class NodeSprings<3>;

}  // namespace compax
