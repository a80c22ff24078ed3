// Contact with the rigid bodies as a residual term (contact/RigidContact.hh does the work).
#pragma once

#include "contact/RigidContact.hh"
#include "solver/model/ResidualTerm.hh"

namespace compax {

template <int dim>
class RigidContactTerm : public ResidualTerm {
 public:
  // result: where each evaluation's result goes (the model reads it).
  RigidContactTerm(RigidContact<dim> &contact, typename RigidContact<dim>::Result &result)
    : contact_(contact), result_(result)
  {
  }
  Account account() const override { return Account::Contact; }
  PetscErrorCode evaluate(const TermInput &in, double *R, Mat K) override
  {
    return contact_.evaluate(in.x, in.t, R, K, result_);
  }
  void setProbe(bool on) override { contact_.setProbe(on); }

 private:
  RigidContact<dim> &contact_;
  typename RigidContact<dim>::Result &result_;
};

}  // namespace compax
