// What a reduced model (solver/scene/SymmetryPlanes.hh) reports of the full one: the full model is
// the reduced one and its mirror copies, 2 per plane. Extensive quantities (energies, work,
// yielded points, particle contact lengths, fragments) are the copies' sum. A rigid body a plane
// cuts is its own mirror image: its force along the plane's normal cancels with the image's and
// the rest doubles, as its contact width (area) does. A body on one side of a plane is reported as
// it is: its mirror image is another body of the full model. Momentum along a plane's normal
// cancels.
#pragma once

#include <petscsys.h>

#include <cmath>
#include <utility>
#include <vector>

#include "contact/RigidBody.hh"
#include "solver/scene/SymmetryPlanes.hh"

namespace compax {

template <int dim>
class SymmetryImage {
 public:
  using Vec = typename RigidBody<dim>::Vec;
  // Checks that each rigid body lies on the positive side of every plane, or is cut by it and
  // symmetric about it (its normal in the plane, its face symmetric, no motion across it).
  PetscErrorCode setup(MPI_Comm comm, const SymmetryPlanes &planes, const std::vector<RigidBody<dim>> &bodies);
  bool active() const { return copies_ > 1; }
  int copies() const { return copies_; }
  // An extensive quantity of the reduced model as the full model's.
  double extensive(double v) const { return copies_ * v; }
  Vec bodyForce(size_t b, const Vec &f) const;
  double bodyMeasure(size_t b, double w) const { return (1 << Count(cut_[b])) * w; }
  Vec momentum(const Vec &p) const;
  // How many nodes of the full model each node of the reduced one stands for: copies() halved for
  // every plane it lies on (empty without planes).
  void setNodeCopies(std::vector<double> c) { nodeCopies_ = std::move(c); }
  const std::vector<double> &nodeCopies() const { return nodeCopies_; }
  // The 2-norm of a residual r (dim per node) of the full model: Newton's tolerances then mean the
  // same in a reduced model as in the full one.
  double fullNorm(const double *r) const
  {
    double s = 0.0;
    for (size_t n = 0; n < nodeCopies_.size(); ++n)
      for (int d = 0; d < dim; ++d) s += nodeCopies_[n] * r[n * dim + d] * r[n * dim + d];
    return std::sqrt(s);
  }
  // The full model's number of dofs.
  double fullDofs() const
  {
    double s = 0.0;
    for (double c : nodeCopies_) s += dim * c;
    return s;
  }

 private:
  static int Count(int mask) { return __builtin_popcount((unsigned)mask); }
  int copies_ = 1, axes_ = 0;  // axes_: bit k for the plane normal to e_k
  std::vector<int> cut_;       // per body: the planes (bits by axis) that cut it
  std::vector<double> nodeCopies_;
};

}  // namespace compax
