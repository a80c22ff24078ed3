// The cohesive links of brittle particles as a residual term (solver/fracture/CohesiveZone.hh
// does the work).
#pragma once

#include "solver/fracture/CohesiveZone.hh"
#include "solver/model/ResidualTerm.hh"

namespace compax {

template <int dim>
class CohesiveTerm : public ResidualTerm {
 public:
  CohesiveTerm(CohesiveZone<dim> &zone, typename CohesiveZone<dim>::Result &result) : zone_(zone), result_(result) {}
  Account account() const override { return Account::Assembly; }
  PetscErrorCode evaluate(const TermInput &in, double *R, Mat K) override
  {
    return zone_.evaluate(in.x, R, K, result_);
  }
  void setProbe(bool on) override { zone_.setProbe(on); }

 private:
  CohesiveZone<dim> &zone_;
  typename CohesiveZone<dim>::Result &result_;
};

}  // namespace compax
