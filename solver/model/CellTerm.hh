// The particles' bulk as a residual term: every cell's material, the history and stresses of its
// quadrature points, and the element loop over them (solver/fem/CellKernels.hh). Owns the point
// state the commit advances and the output reads.
#pragma once

#include <vector>

#include "materials/Material.hh"
#include "solver/fem/CellKernels.hh"
#include "solver/fem/CellScatter.hh"
#include "solver/fem/Discretization.hh"
#include "solver/model/ResidualTerm.hh"
#include "utils/StateArchive.hh"

namespace compax {

template <int dim>
class CellTerm : public ResidualTerm {
 public:
  // cellMaterial: the material of every cell of disc (owned elsewhere); cachedPositions:
  // -assembly_cached_positions.
  void setup(const Discretization<dim> *disc, std::vector<const Material<dim> *> cellMaterial, Kinematics kin,
             bool cachedPositions);
  Account account() const override { return Account::Assembly; }
  PetscErrorCode evaluate(const TermInput &in, double *R, Mat K) override;
  PetscErrorCode assembled(Mat K) override;
  // Accepts the trial history of the last evaluation.
  void commit() { points_.histOld = points_.histNew; }
  // The point history and the last evaluation's stresses and totals (a checkpoint).
  void save(StateArchive &a) const
  {
    a.put("cells.hist_old", points_.histOld);
    a.put("cells.hist_new", points_.histNew);
    a.put("cells.stress", points_.stress);
    a.put("cells.yielded", points_.yielded);
    a.put("cells.totals", totals_);
  }
  PetscErrorCode load(const StateArchive &a)
  {
    PetscFunctionBeginUser;
    PetscCall(a.get("cells.hist_old", points_.histOld, points_.histOld.size()));
    PetscCall(a.get("cells.hist_new", points_.histNew, points_.histNew.size()));
    PetscCall(a.get("cells.stress", points_.stress, points_.stress.size()));
    PetscCall(a.get("cells.yielded", points_.yielded, points_.yielded.size()));
    PetscCall(a.get("cells.totals", totals_));
    PetscFunctionReturn(0);
  }

  const PointStorage &points() const { return points_; }
  const CellTotals &totals() const { return totals_; }  // of the last evaluation
  const Material<dim> &material(int c) const { return *cellMaterial_[c]; }
  Kinematics kinematics() const { return kin_; }
  // Plastic work dissipated up to the committed state (N·mm/mm).
  double plasticDissipation() const;
  // The cell tangent of the next evaluation into K goes straight into its value array
  // (-assembly_cached_positions, after one assembly of K's current pattern).
  PetscErrorCode cachedPositionsValid(Mat K, bool &yes) const { return scatter_.valid(K, yes); }

 private:
  const Discretization<dim> *disc_ = nullptr;
  std::vector<const Material<dim> *> cellMaterial_;
  Kinematics kin_ = Kinematics::Finite;
  PointStorage points_;
  CellTotals totals_;
  CellScatter scatter_;  // cell tangent entries' places in the matrix (-assembly_cached_positions)
  bool cachedPositions_ = true;
};

}  // namespace compax
