#include "solver/model/SymmetryImage.hh"

#include <algorithm>
#include <cmath>

namespace compax {

template <int dim>
PetscErrorCode SymmetryImage<dim>::setup(MPI_Comm comm, const SymmetryPlanes &planes,
                                         const std::vector<RigidBody<dim>> &bodies)
{
  PetscFunctionBeginUser;
  copies_ = planes.copies();
  axes_ = 0;
  cut_.assign(bodies.size(), 0);
  for (const SymmetryPlane &p : planes.planes()) {
    axes_ |= 1 << p.axis;
    for (size_t b = 0; b < bodies.size(); ++b) {
      const RigidBody<dim> &body = bodies[b];
      const std::vector<Vec> c = body.corners();
      double lo = c[0](p.axis), hi = lo, size = 0.0;
      for (const Vec &x : c) lo = std::min(lo, x(p.axis)), hi = std::max(hi, x(p.axis)), size = std::max(size, (x - c[0]).norm());
      const double tol = 1e-9 * std::max(size, std::abs(p.offset));
      PetscCheck(hi > p.offset - tol, comm, PETSC_ERR_USER_INPUT,
                 "rigid body '%s' lies on the far side of the symmetry plane %s: a reduced model keeps the positive "
                 "side (its mirror image there stands for it)", body.name().c_str(), p.text().c_str());
      if (lo >= p.offset - tol) continue;
      // Cut by the plane: it must be its own mirror image, and stay so.
      bool symmetric = std::abs(body.normal()(p.axis)) <= 1e-12;
      for (const Vec &x : c) {
        Vec r = x;
        r(p.axis) = 2.0 * p.offset - x(p.axis);
        symmetric = symmetric && std::any_of(c.begin(), c.end(), [&](const Vec &y) { return (y - r).norm() <= tol; });
      }
      for (const Vec &u : body.historyDisplacements()) symmetric = symmetric && u(p.axis) == 0.0;
      PetscCheck(symmetric, comm, PETSC_ERR_USER_INPUT,
                 "rigid body '%s' is cut by the symmetry plane %s but is not its own mirror image (a body a plane "
                 "cuts needs its normal in the plane, a face symmetric about it, and no motion across it)",
                 body.name().c_str(), p.text().c_str());
      cut_[b] |= 1 << p.axis;
    }
  }
  PetscFunctionReturn(0);
}

template <int dim>
typename SymmetryImage<dim>::Vec SymmetryImage<dim>::bodyForce(size_t b, const Vec &f) const
{
  Vec g = f * (double)(1 << Count(cut_[b]));
  for (int k = 0; k < dim; ++k)
    if (cut_[b] >> k & 1) g(k) = 0.0;
  return g;
}

template <int dim>
typename SymmetryImage<dim>::Vec SymmetryImage<dim>::momentum(const Vec &p) const
{
  Vec g = p * (double)copies_;
  for (int k = 0; k < dim; ++k)
    if (axes_ >> k & 1) g(k) = 0.0;
  return g;
}

template class SymmetryImage<2>;
template class SymmetryImage<3>;

}  // namespace compax
