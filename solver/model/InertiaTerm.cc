#include "solver/model/InertiaTerm.hh"

namespace compax {

PetscErrorCode InertiaTerm::evaluate(const TermInput &in, double *R, Mat K)
{
  PetscFunctionBeginUser;
  energy_ = 0.0;
  if (!on_) PetscFunctionReturn(0);
  const double c = 1.0 / (dt_ * dt_);
  for (size_t i = 0; i < mass_.size(); ++i) {
    const double d = in.u[i] - target_[i], k = mass_[i] * c;
    energy_ += 0.5 * k * d * d;
    if (R) R[i] += k * d;
    if (K) PetscCall(MatSetValue(K, (PetscInt)i, (PetscInt)i, k, ADD_VALUES));
  }
  PetscFunctionReturn(0);
}

}  // namespace compax
