#include "contact/RigidBody.hh"

#include "utils/Options.hh"

#include <algorithm>
#include <cmath>

namespace compax {

template <int dim>
PetscErrorCode RigidBody<dim>::setFromOptions(MPI_Comm comm, const std::string &name)
{
  const std::string pre = "rigid_" + name + "_";
  const char *nm = name.c_str();
  std::vector<double> seg, rect, normal, times = {0.0, 1.0};
  std::vector<double> comp[3] = {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
  PetscBool hasSeg = PETSC_FALSE, hasRect = PETSC_FALSE, hasNormal = PETSC_FALSE, hasTimes = PETSC_FALSE;
  PetscBool hasComp[3] = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE};
  PetscReal mu = 0.0;
  PetscFunctionBeginUser;
  name_ = name;
  PetscOptionsBegin(comm, pre.c_str(), ("Rigid body " + name).c_str(), "contact");
  if (dim == 2)
    PetscCall(OptionsRealArray(comm, pre.c_str(), "-segment",
                               "Face of the body in the reference configuration: x0,y0,x1,y1 (mm)",
                               nullptr, seg, &hasSeg));
  else
    PetscCall(OptionsRealArray(comm, pre.c_str(), "-rectangle",
                               "Face of the body in the reference configuration (3D): a corner and the "
                               "ends of its two edges, x0,y0,z0,x1,y1,z1,x2,y2,z2 (mm)",
                               nullptr, rect, &hasRect));
  PetscCall(OptionsRealArray(comm, pre.c_str(), "-normal",
                             "Unit normal of the face, pointing towards the particles", nullptr,
                             normal, &hasNormal));
  PetscCall(OptionsRealArray(comm, pre.c_str(), "-times",
                             "Load times of the displacement history (increasing)", nullptr, times,
                             &hasTimes));
  PetscCall(OptionsRealArray(comm, pre.c_str(), "-ux", "x displacement at each history time (mm)",
                             nullptr, comp[0], &hasComp[0]));
  PetscCall(OptionsRealArray(comm, pre.c_str(), "-uy", "y displacement at each history time (mm)",
                             nullptr, comp[1], &hasComp[1]));
  if (dim == 3)
    PetscCall(OptionsRealArray(comm, pre.c_str(), "-uz", "z displacement at each history time (mm)",
                               nullptr, comp[2], &hasComp[2]));
  PetscCall(PetscOptionsReal("-friction", "Coulomb friction coefficient against particles", nullptr,
                             mu, &mu, nullptr));
  PetscOptionsEnd();

  if (dim == 2)
    PetscCheck(hasSeg && seg.size() == 4, comm, PETSC_ERR_USER_INPUT,
               "rigid body '%s': -%ssegment x0,y0,x1,y1 is required (4 numbers)", nm, pre.c_str());
  else
    PetscCheck(hasRect && rect.size() == 9, comm, PETSC_ERR_USER_INPUT,
               "rigid body '%s': -%srectangle x0,y0,z0,x1,y1,z1,x2,y2,z2 is required (9 numbers)", nm,
               pre.c_str());
  PetscCheck(hasNormal && normal.size() == (size_t)dim, comm, PETSC_ERR_USER_INPUT,
             "rigid body '%s': -%snormal needs %d numbers", nm, pre.c_str(), dim);
  PetscCheck(mu >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "rigid body '%s': -%sfriction = %g must be non-negative", nm, pre.c_str(), (double)mu);
  mu_ = mu;
  // The face: its first corner and the ends of its dim - 1 edges from that corner.
  const std::vector<double> &pts = dim == 2 ? seg : rect;
  const char *what = dim == 2 ? "segment" : "rectangle";
  Vec o, n;
  for (int d = 0; d < dim; ++d) o(d) = pts[d], n(d) = normal[d];
  PetscCheck(std::abs(n.norm() - 1.0) < 1e-6, comm, PETSC_ERR_USER_INPUT,
             "rigid body '%s': -%snormal must be a unit vector", nm, pre.c_str());
  o_ = o, n_ = n;
  double size = 0.0;
  for (int k = 0; k < dim - 1; ++k) {
    Vec e;
    for (int d = 0; d < dim; ++d) e(d) = pts[(k + 1) * dim + d] - o(d);
    const double L = e.norm();
    PetscCheck(L > 0.0, comm, PETSC_ERR_USER_INPUT, "rigid body '%s': -%s%s has %szero length", nm,
               pre.c_str(), what, dim == 2 ? "" : "an edge of ");
    axes_[k] = e / L, lo_[k] = 0.0, hi_[k] = L;
    size = std::max(size, L);
    PetscCheck(std::abs(axes_[k].dot(n)) < 1e-6, comm, PETSC_ERR_USER_INPUT,
               "rigid body '%s': -%snormal must be perpendicular to the %s", nm, pre.c_str(), what);
  }
  if (dim == 3)
    PetscCheck(std::abs(axes_[0].dot(axes_[dim - 2])) < 1e-6, comm, PETSC_ERR_USER_INPUT,
               "rigid body '%s': -%srectangle needs perpendicular edges", nm, pre.c_str());
  // Points a hair beyond the edges still project onto the face (round-off at die corners).
  tol_ = 1e-9 * size;

  PetscCheck(!times.empty(), comm, PETSC_ERR_USER_INPUT, "rigid body '%s': -%stimes is empty", nm,
             pre.c_str());
  for (size_t i = 1; i < times.size(); ++i)
    PetscCheck(times[i] > times[i - 1], comm, PETSC_ERR_USER_INPUT,
               "rigid body '%s': -%stimes must be strictly increasing", nm, pre.c_str());
  times_ = times;
  disp_.assign(times.size(), Vec::Zero());
  for (int d = 0; d < dim; ++d) {
    if (!hasComp[d]) comp[d].assign(times.size(), 0.0);
    PetscCheck(comp[d].size() == times.size(), comm, PETSC_ERR_USER_INPUT,
               "rigid body '%s': -%su%c has %d values but -%stimes has %d", nm, pre.c_str(), "xyz"[d],
               (int)comp[d].size(), pre.c_str(), (int)times.size());
    for (size_t i = 0; i < times.size(); ++i) disp_[i](d) = comp[d][i];
  }
  PetscFunctionReturn(0);
}

template <int dim>
typename RigidBody<dim>::Vec RigidBody<dim>::displacement(double t) const
{
  if (t <= times_.front()) return disp_.front();
  if (t >= times_.back()) return disp_.back();
  size_t i = 1;
  while (times_[i] < t) ++i;
  const double f = (t - times_[i - 1]) / (times_[i] - times_[i - 1]);
  return (1.0 - f) * disp_[i - 1] + f * disp_[i];
}

template <int dim>
bool RigidBody<dim>::moves() const
{
  for (const Vec &d : disp_)
    if (d.norm() > 0.0) return true;
  return false;
}

template class RigidBody<2>;
template class RigidBody<3>;

}  // namespace compax
