#include "solver/stages/ImplicitDynamics.hh"

#include <cmath>

namespace compax {

template <int dim>
ImplicitDynamics<dim>::~ImplicitDynamics()
{
  for (Vec *v : {&V_, &Un_})
    if (*v) VecDestroy(v);
}

template <int dim>
PetscErrorCode ImplicitDynamics<dim>::setup(Model<dim> *model)
{
  PetscFunctionBeginUser;
  model_ = model;
  PetscCall(model->createVector(&V_));
  PetscCall(model->createVector(&Un_));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode ImplicitDynamics<dim>::begin(Vec dU, double dt)
{
  PetscFunctionBeginUser;
  if (dt > 0.0) {
    PetscCall(VecCopy(dU, V_));
    PetscCall(VecScale(V_, 1.0 / dt));
  } else {
    PetscCall(VecZeroEntries(V_));
  }
  const std::vector<double> &m = model_->inertia().mass();
  const PetscScalar *v;
  PetscCall(VecGetArrayRead(V_, &v));
  kinetic_ = 0.0;
  for (size_t i = 0; i < m.size(); ++i) kinetic_ += 0.5 * m[i] * v[i] * v[i];
  PetscCall(VecRestoreArrayRead(V_, &v));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode ImplicitDynamics<dim>::prepare(double dt)
{
  const PetscScalar *u, *v;
  PetscFunctionBeginUser;
  PetscCall(VecCopy(model_->committed(), Un_));
  std::vector<double> target(model_->inertia().mass().size());
  PetscCall(VecGetArrayRead(Un_, &u));
  PetscCall(VecGetArrayRead(V_, &v));
  for (size_t i = 0; i < target.size(); ++i) target[i] = u[i] + dt * v[i];
  PetscCall(VecRestoreArrayRead(V_, &v));
  PetscCall(VecRestoreArrayRead(Un_, &u));
  model_->inertia().activate(dt, std::move(target));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode ImplicitDynamics<dim>::accepted(double dt)
{
  const PetscScalar *u, *un;
  PetscScalar *v;
  PetscFunctionBeginUser;
  const std::vector<double> &m = model_->inertia().mass();
  PetscCall(VecGetArrayRead(model_->committed(), &u));
  PetscCall(VecGetArrayRead(Un_, &un));
  PetscCall(VecGetArray(V_, &v));
  kinetic_ = dissipation_ = inertia_ = 0.0;
  for (size_t i = 0; i < m.size(); ++i) {
    const double vn = (u[i] - un[i]) / dt, dv = vn - v[i];
    kinetic_ += 0.5 * m[i] * vn * vn;
    dissipation_ += 0.5 * m[i] * dv * dv;
    inertia_ += m[i] * std::abs(dv) / dt;
    v[i] = vn;
  }
  PetscCall(VecRestoreArray(V_, &v));
  PetscCall(VecRestoreArrayRead(Un_, &un));
  PetscCall(VecRestoreArrayRead(model_->committed(), &u));
  PetscFunctionReturn(0);
}

template class ImplicitDynamics<2>;
template class ImplicitDynamics<3>;

}  // namespace compax
