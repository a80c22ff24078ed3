// The symmetry planes' constraint (solver/scene/SymmetryPlanes.hh) as the last residual term:
// every particle node on a plane that cuts its particle is held normal to the plane (u·e = 0),
// the mirror condition of a symmetric full model. Its rows of R and its rows and columns of K are
// cleared (K keeps its diagonal, so the constrained increments are zero and K's scaling and
// symmetry are kept); what R held there is the force the plane exerts, kept as its reaction.
// The constrained displacements start at zero and are never moved: no predictor, Newton update or
// explicit step changes them, because their residual and their coupling are zero.
#pragma once

#include <petscvec.h>

#include <vector>

#include "solver/model/ResidualTerm.hh"

namespace compax {

class SymmetryTerm : public ResidualTerm {
 public:
  SymmetryTerm() = default;
  SymmetryTerm(const SymmetryTerm &) = delete;
  SymmetryTerm &operator=(const SymmetryTerm &) = delete;
  ~SymmetryTerm() override;
  // dofs: the constrained dofs (sorted), plane: the plane index of each, of numPlanes.
  void setup(std::vector<PetscInt> dofs, std::vector<int> plane, int numPlanes);
  bool active() const { return !dofs_.empty(); }
  Account account() const override { return Account::None; }
  // With R: the reactions (Σ R over each plane's dofs) are taken, then those rows cleared.
  PetscErrorCode evaluate(const TermInput &in, double *R, Mat K) override;
  // Clears the constrained rows and columns of the assembled K, keeping the diagonal.
  PetscErrorCode assembled(Mat K) override;
  // Force of each plane on the particles along its normal e_axis (N/mm in 2D), at the last
  // evaluation with a residual.
  const std::vector<double> &reactions() const { return reactions_; }
  const std::vector<PetscInt> &dofs() const { return dofs_; }
  // The particles no plane cuts must stay on the planes' positive side: a plane is not a contact
  // surface, and in the full model such a particle would meet its mirror image there. watch: per
  // plane, its axis, position and the dofs (node coordinate along the axis) of those particles.
  void watch(int axis, double offset, std::vector<PetscInt> dofs) { watched_.push_back({axis, offset, std::move(dofs)}); }
  // The first watched dof past its plane at coordinates x (false: none); plane: its index.
  bool crossed(const double *x, int &plane, PetscInt &dof) const;
  double watchedOffset(int plane) const { return watched_[plane].offset; }

 private:
  std::vector<PetscInt> dofs_;
  std::vector<int> plane_;
  std::vector<double> reactions_, diagonal_;
  Vec diag_ = nullptr;  // K's diagonal, created with the first matrix
  struct Watched {
    int axis;
    double offset;
    std::vector<PetscInt> dofs;
  };
  std::vector<Watched> watched_;
};

}  // namespace compax
