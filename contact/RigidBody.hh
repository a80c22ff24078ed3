// Rigid bodies (platens, punches, die walls): analytic signed-distance contactors driven by a
// prescribed displacement history, piecewise linear in load time (MOOSE-style rigid tools).
//
// A body is a flat face: a reference origin o, a unit normal n pointing to the side where the
// particles are, and in-plane axes t_k with extents [lo_k, hi_k]. In 2D it is the segment from
// `-rigid_<name>_segment x0,y0,x1,y1`. The body translates rigidly by u(t).
#pragma once

#include <Eigen/Core>
#include <petscsys.h>

#include <algorithm>
#include <string>
#include <vector>

namespace compax {

template <int dim>
class RigidBody {
 public:
  using Vec = Eigen::Matrix<double, dim, 1>;
  using TVec = Eigen::Matrix<double, dim - 1, 1>;  // components in the in-plane axes

  // Reads -rigid_<name>_* options and validates them.
  PetscErrorCode setFromOptions(MPI_Comm comm, const std::string &name);

  const std::string &name() const { return name_; }
  const Vec &normal() const { return n_; }
  // Prescribed displacement at load time t (constant beyond the last time point).
  Vec displacement(double t) const;
  // The face's reference corner moved to time t (a point of its plane).
  Vec origin(double t) const { return o_ + displacement(t); }
  // Latest time of the history (the natural end of a run driven by this body).
  double endTime() const { return times_.back(); }
  bool moves() const;

  // Signed distance of the current point x from the face at time t: g > 0 on the particles' side.
  // Returns false when x does not project onto the face (beyond its extents).
  bool gap(const Vec &x, double t, double &g) const
  {
    const Vec d = x - o_ - displacement(t);
    for (int k = 0; k < dim - 1; ++k) {
      const double s = d.dot(axes_[k]);
      if (s < lo_[k] - tol_ || s > hi_[k] + tol_) return false;
    }
    g = d.dot(n_);
    return true;
  }
  // Coordinate of x along the first in-plane axis (for contact widths).
  double tangential(const Vec &x, double t) const { return (x - o_ - displacement(t)).dot(axes_[0]); }
  // Coordinates of x along all in-plane axes, relative to the body at time t: their change between
  // two times is the slip of a point over the face, the body's own motion subtracted.
  TVec tangentialCoords(const Vec &x, double t) const
  {
    const Vec d = x - o_ - displacement(t);
    TVec s;
    for (int k = 0; k < dim - 1; ++k) s(k) = d.dot(axes_[k]);
    return s;
  }
  // Unit in-plane axis k (k < dim − 1): the tangent basis of friction tractions.
  const Vec &axis(int k) const { return axes_[k]; }
  // Current length (2D) of the face, used to turn forces into stresses.
  double length() const { return hi_[0] - lo_[0]; }
  // Size of the face: its length in 2D (per unit thickness), its area in 3D.
  double area() const
  {
    double a = 1.0;
    for (int k = 0; k < dim - 1; ++k) a *= hi_[k] - lo_[k];
    return a;
  }

  // Distance from x to the face (its segment or rectangle, not its plane) at time t.
  double distance(const Vec &x, double t) const
  {
    Vec d = x - o_ - displacement(t), q = Vec::Zero();
    for (int k = 0; k < dim - 1; ++k) q += std::min(std::max(d.dot(axes_[k]), lo_[k]), hi_[k]) * axes_[k];
    return (d - q).norm();
  }
  // The corners of the face in the reference position (2 in 2D, 4 in 3D).
  std::vector<Vec> corners() const
  {
    std::vector<Vec> c;
    for (int m = 0; m < (1 << (dim - 1)); ++m) {
      Vec x = o_;
      for (int k = 0; k < dim - 1; ++k) x += (m >> k & 1 ? hi_[k] : lo_[k]) * axes_[k];
      c.push_back(x);
    }
    return c;
  }
  // The prescribed displacements at the times of the history.
  const std::vector<Vec> &historyDisplacements() const { return disp_; }
  // The times of the displacement history (the motion is linear between them).
  const std::vector<double> &historyTimes() const { return times_; }

  // Friction coefficient against particles (0: frictionless, no friction terms assembled).
  double friction() const { return mu_; }

 private:
  std::string name_;
  Vec o_, n_;
  Vec axes_[dim - 1];
  double lo_[dim - 1], hi_[dim - 1];
  double tol_ = 0.0;
  double mu_ = 0.0;
  std::vector<double> times_;
  std::vector<Vec> disp_;
};

}  // namespace compax
