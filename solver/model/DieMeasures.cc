#include "solver/model/DieMeasures.hh"

#include <algorithm>
#include <cmath>

#include "solver/model/Model.hh"
#include "utils/Format.hh"

namespace compax {

namespace {

using Point2 = Eigen::Vector2d;

// The particle side of a wall: {x : n·x ≥ c}.
struct HalfPlane {
  Point2 n;
  double c;
};

}  // namespace

template <int dim>
const std::vector<std::string> &DieMeasures<dim>::columns()
{
  static const std::vector<std::string> c = {"relative_density", "sigma_x", "sigma_y", "sigma_z",
                                             "p", "q", "q_paper"};
  return c;
}

template <int dim>
PetscErrorCode DieMeasures<dim>::setup(MPI_Comm comm, const std::vector<std::string> &walls,
                                       const std::vector<RigidBody<dim>> &bodies, double t)
{
  PetscFunctionBeginUser;
  label_ = "-die_walls " + Join(walls);
  walls_.clear();
  index_.clear();
  axis_.clear();
  for (const std::string &w : walls) {
    int idx = -1;
    for (size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].name() == w) idx = (int)b;
    // DieSettings::setFromOptions has checked the names against -rigid_bodies.
    PetscCheck(idx >= 0, comm, PETSC_ERR_PLIB, "-die_walls: '%s' is not a rigid body", w.c_str());
    walls_.push_back(bodies[idx]);
    index_.push_back(idx);
    // The axis the wall's normal lies along, or -1 (oblique: 2D only).
    const Point n = bodies[idx].normal();
    int axis = -1;
    for (int a = 0; a < dim; ++a) {
      bool along = true;
      for (int b = 0; b < dim; ++b)
        if (b != a && std::abs(n(b)) > 1e-6 * std::abs(n(a))) along = false;
      if (along) axis = a;
    }
    PetscCheck(dim == 2 || axis >= 0, comm, PETSC_ERR_USER_INPUT,
               "%s: wall '%s' is oblique: 3D dies need walls normal to x, y or z", label_.c_str(), w.c_str());
    axis_.push_back(axis);
  }
  Region r;
  PetscCall(region(t, r));
  for (size_t k = 0; k < walls_.size(); ++k)
    PetscCheck(r.wallLength[k] > 0.0, comm, PETSC_ERR_USER_INPUT,
               "%s: wall '%s' does not bound the die region (the other walls' region lies entirely "
               "on its particle side)",
               label_.c_str(), walls_[k].name().c_str());
  for (int a = 0; a < dim; ++a)
    PetscCheck(std::find(axis_.begin(), axis_.end(), a) != axis_.end(), comm, PETSC_ERR_USER_INPUT,
               "%s: no wall has its normal along %c (needed for sigma_%c)", label_.c_str(), "xyz"[a],
               "xyz"[a]);
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode DieMeasures<dim>::region(const std::string &label, const std::vector<RigidBody<dim>> &walls,
                                        double t, Region &r)
{
  if constexpr (dim == 3) {
    // The box between walls normal to x, y and z.
    PetscFunctionBeginUser;
    PetscCall(boxRegion(label, walls, t, r));
    PetscFunctionReturn(0);
  } else {
    struct Vertex {
      Point2 x;
      int wall;  // constraint of the edge starting here: wall index, or < 0 for the bounding box
    };
    const size_t nw = walls.size();
    std::vector<HalfPlane> hp(nw);
    std::vector<Point2> anchor(nw);  // a point on each wall line
    Point2 centre = Point2::Zero();
    double scale = 0.0;
    PetscFunctionBeginUser;
    for (size_t k = 0; k < nw; ++k) {
      hp[k].n = walls[k].normal();
      hp[k].c = walls[k].origin(t).dot(hp[k].n);  // (o + u(t))·n
      anchor[k] = hp[k].c / hp[k].n.squaredNorm() * hp[k].n;
      centre += anchor[k] / nw;
      scale = std::max(scale, walls[k].length());
    }
    for (size_t k = 0; k < nw; ++k) scale = std::max(scale, (anchor[k] - centre).norm());
    const std::string when = t == 0.0 ? "" : " at t = " + FormatReal(t);
    // Clip a box much larger than the walls' layout by each half-plane (Sutherland–Hodgman on a
    // convex polygon), keeping for each edge the constraint it lies on. A box edge left at the end
    // means the walls leave the region open.
    const double B = 1e4 * scale;
    std::vector<Vertex> poly = {{centre + Point2(-B, -B), -1},
                                {centre + Point2(B, -B), -2},
                                {centre + Point2(B, B), -3},
                                {centre + Point2(-B, B), -4}};
    for (size_t k = 0; k < nw && !poly.empty(); ++k) {
      std::vector<Vertex> out;
      for (size_t i = 0; i < poly.size(); ++i) {
        const Vertex &P = poly[i], &Q = poly[(i + 1) % poly.size()];
        const double dP = hp[k].n.dot(P.x) - hp[k].c, dQ = hp[k].n.dot(Q.x) - hp[k].c;
        const bool inP = dP >= 0.0, inQ = dQ >= 0.0;
        if (inP) out.push_back(P);
        if (inP != inQ) {
          const Point2 I = P.x + dP / (dP - dQ) * (Q.x - P.x);
          // Leaving: the edge from I runs along the clipping line; entering: along P's edge.
          out.push_back({I, inP ? (int)k : P.wall});
        }
      }
      poly.swap(out);
    }
    // Drop zero-length edges (a vertex lying on a clipping line is emitted twice).
    const double tiny = 1e-12 * scale;
    for (size_t i = 0; i < poly.size() && poly.size() > 1;) {
      if ((poly[(i + 1) % poly.size()].x - poly[i].x).norm() <= tiny) poly.erase(poly.begin() + i);
      else ++i;
    }
    PetscCheck(poly.size() >= 3, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT,
               "%s: the particle sides of the walls do not overlap%s: there is no die region (check "
               "the -rigid_<name>_normal directions)",
               label.c_str(), when.c_str());
    for (const Vertex &v : poly)
      PetscCheck(v.wall >= 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT,
                 "%s: the walls do not bound a finite region%s (their particle sides must enclose the "
                 "die, e.g. left,right,bottom,punch)",
                 label.c_str(), when.c_str());
    // Vertices again as intersections of the two wall lines meeting there: exact to round-off
    // whatever the size of the clipping box.
    const size_t nv = poly.size();
    r.vertices.assign(nv, Point::Zero());
    for (size_t i = 0; i < nv; ++i) {
      const HalfPlane &a = hp[poly[(i + nv - 1) % nv].wall], &b = hp[poly[i].wall];
      const double det = a.n(0) * b.n(1) - a.n(1) * b.n(0);
      if (std::abs(det) > 1e-12) r.vertices[i] = Point2((a.c * b.n(1) - b.c * a.n(1)) / det,
                                                        (a.n(0) * b.c - b.n(0) * a.c) / det);
      else r.vertices[i] = poly[i].x;
    }
    r.area = 0.0;
    r.wallLength.assign(nw, 0.0);
    for (size_t i = 0; i < nv; ++i) {
      const Point &p = r.vertices[i], &q = r.vertices[(i + 1) % nv];
      r.area += 0.5 * (p(0) * q(1) - q(0) * p(1));
      r.wallLength[poly[i].wall] += (q - p).norm();
    }
    PetscCheck(r.area > tiny * scale, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT,
               "%s: the die region has no area%s (the walls' particle sides meet only along a line)",
               label.c_str(), when.c_str());
    PetscFunctionReturn(0);
  }
}

template <int dim>
PetscErrorCode DieMeasures<dim>::boxRegion(const std::string &label, const std::vector<RigidBody<dim>> &walls,
                                           double t, Region &r)
{
  // Each wall bounds one coordinate: x_a >= c (normal +e_a) or x_a <= c (normal -e_a), with c the
  // coordinate of its plane at time t. The region is the box of the tightest bounds.
  const size_t nw = walls.size();
  std::vector<int> axis(nw, -1);
  std::vector<double> plane(nw, 0.0);
  double lo[3] = {-INFINITY, -INFINITY, -INFINITY}, hi[3] = {INFINITY, INFINITY, INFINITY};
  const std::string when = t == 0.0 ? "" : " at t = " + FormatReal(t);
  PetscFunctionBeginUser;
  for (size_t k = 0; k < nw; ++k) {
    const Point n = walls[k].normal();
    for (int a = 0; a < dim; ++a)
      if (std::abs(n(a)) > 0.5) axis[k] = a;
    PetscCheck(axis[k] >= 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT,
               "%s: wall '%s' is oblique: 3D dies need walls normal to x, y or z", label.c_str(),
               walls[k].name().c_str());
    const int a = axis[k];
    plane[k] = walls[k].origin(t)(a);
    if (n(a) > 0) lo[a] = std::max(lo[a], plane[k]);
    else hi[a] = std::min(hi[a], plane[k]);
  }
  r.vertices.clear();
  r.area = 1.0;
  for (int a = 0; a < dim; ++a) {
    PetscCheck(std::isfinite(lo[a]) && std::isfinite(hi[a]), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT,
               "%s: the walls do not bound a finite region%s (a 3D die needs a wall on each side along x, y "
               "and z)",
               label.c_str(), when.c_str());
    PetscCheck(hi[a] > lo[a], PETSC_COMM_SELF, PETSC_ERR_USER_INPUT,
               "%s: the particle sides of the walls do not overlap%s: there is no die region (check the "
               "-rigid_<name>_normal directions)",
               label.c_str(), when.c_str());
    r.area *= hi[a] - lo[a];
  }
  // A wall's face on the box: the box's cross-section normal to its axis, if its plane is the bound.
  r.wallLength.assign(nw, 0.0);
  for (size_t k = 0; k < nw; ++k) {
    const int a = axis[k];
    const bool bounds = walls[k].normal()(a) > 0 ? plane[k] == lo[a] : plane[k] == hi[a];
    if (bounds) r.wallLength[k] = r.area / (hi[a] - lo[a]);
  }
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode DieMeasures<dim>::compute(const Model<dim> &model, Vec U, Values &v) const
{
  {
    const Discretization<dim> &d = model.disc();
    const int nc = d.numCells(), nqp = d.quadraturePoints(), nen = d.nodesPerCell();
    const int *cn = d.cellNodes().data();
    const double *G = d.gradN().data(), *W = d.wdetJ().data();
    const double *S = model.cells().points().stress.data();
    const bool small = model.kinematics() == Kinematics::Small;
    const double t = model.committedTime();
    const PetscScalar *u;
    Region r;
    PetscFunctionBeginUser;
    PetscCall(region(t, r));
    // Current particle area ∫ J dV0 and the J-weighted σzz, at the Gauss points. (For the
    // isoparametric P2 cells det(∂x/∂ξ) is quadratic, so the 3-point rule gives the exact area of
    // the deformed mesh.)
    double area = 0.0, sz = 0.0;
    PetscCall(VecGetArrayRead(U, &u));
    for (int c = 0; c < nc; ++c) {
      const int *nodes = &cn[(size_t)c * nen];
      for (int q = 0; q < nqp; ++q) {
        const size_t cq = (size_t)c * nqp + q;
        const double *g = &G[cq * nen * dim];
        double H[dim][dim] = {};
        for (int a = 0; a < nen; ++a)
          for (int i = 0; i < dim; ++i)
            for (int J = 0; J < dim; ++J) H[i][J] += u[(size_t)nodes[a] * dim + i] * g[a * dim + J];
        double Jac;
        if constexpr (dim == 2) {
          Jac = small ? 1.0 + H[0][0] + H[1][1] : (1.0 + H[0][0]) * (1.0 + H[1][1]) - H[0][1] * H[1][0];
        } else {
          Eigen::Matrix3d F;
          for (int i = 0; i < 3; ++i)
            for (int J = 0; J < 3; ++J) F(i, J) = (i == J ? 1.0 : 0.0) + H[i][J];
          Jac = small ? 1.0 + H[0][0] + H[1][1] + H[2][2] : F.determinant();
        }
        const double w = Jac * W[cq];
        area += w;
        sz += w * S[cq * 6 + 2];
      }
    }
    PetscCall(VecRestoreArrayRead(U, &u));

    v.particleArea = area;
    v.dieArea = r.area;
    v.relativeDensity = area / r.area;
    // σ_b = −(f_b·n_b)/L_b: the wall pushing on the particles (f·n > 0) is compression.
    double sum[3] = {0.0, 0.0, 0.0};
    int count[3] = {0, 0, 0};
    for (size_t k = 0; k < walls_.size(); ++k) {
      if (axis_[k] < 0) continue;
      PetscCheck(r.wallLength[k] > 0.0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT,
                 "%s: at t = %s wall '%s' no longer bounds the die region", label_.c_str(),
                 FormatReal(t).c_str(), walls_[k].name().c_str());
      const Point n = walls_[k].normal().normalized();
      sum[axis_[k]] += -model.bodyForce()[index_[k]].dot(n) / r.wallLength[k];
      count[axis_[k]]++;
    }
    // + 0.0 turns −0 (no force) into 0.
    for (int a = 0; a < dim; ++a) v.sigma[a] = sum[a] / count[a] + 0.0;
    // Plane strain: σz is the particles' own (no wall along z).
    if (dim == 2) v.sigma[2] = sz / area + 0.0;
    const double *s = v.sigma;
    const double m = (s[0] + s[1] + s[2]) / 3.0;
    v.p = -m + 0.0;
    const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
    v.q = std::sqrt(0.5 * (a * a + b * b + c * c));
    v.qPaper = 0.5 * std::sqrt((s[0] - m) * (s[0] - m) + (s[1] - m) * (s[1] - m) + (s[2] - m) * (s[2] - m));
    PetscFunctionReturn(0);
  }
}

template class DieMeasures<2>;
template class DieMeasures<3>;

}  // namespace compax
