// Contact between particles (and between the fragments of one) as a residual term
// (contact/ParticleContact.hh does the work).
#pragma once

#include "contact/ParticleContact.hh"
#include "solver/model/ResidualTerm.hh"

namespace compax {

template <int dim>
class ParticleContactTerm : public ResidualTerm {
 public:
  ParticleContactTerm(ParticleContact<dim> &contact, typename ParticleContact<dim>::Result &result)
    : contact_(contact), result_(result)
  {
  }
  Account account() const override { return Account::Contact; }
  PetscErrorCode evaluate(const TermInput &in, double *R, Mat K) override
  {
    contact_.setStepTime(in.t - in.tn);
    return contact_.evaluate(in.x, in.xn, R, K, result_);
  }
  void setProbe(bool on) override { contact_.setProbe(on); }

 private:
  ParticleContact<dim> &contact_;
  typename ParticleContact<dim>::Result &result_;
};

}  // namespace compax
