// A closed curve through given points: the uniform Catmull-Rom spline that gmsh's built-in
// kernel makes of `Spline` with its first point repeated at the end (checked to 5e-16 on gmsh
// 4.8's mesh nodes: tests/unit/meshing_contour_mesher.cc). The contour shapes of issue 25 are
// meshed through gmsh; the scene needs the same curve before meshing (overlaps, reach, area),
// so it is evaluated here, not asked of gmsh.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace compax {

class ClosedSpline {
 public:
  using Point = std::array<double, 2>;

  // The spline through points (at least 3; none equal to the next, the last not repeating the
  // first). Check with invalid() before use.
  explicit ClosedSpline(std::vector<Point> points) : p_(std::move(points)) {}

  // Why the points cannot make a particle outline (empty: they can): fewer than 3 points, a
  // repeated or non-finite point, zero area, or a curve that crosses itself (segments sampled
  // 32 per span).
  std::string invalid() const;

  int spans() const { return static_cast<int>(p_.size()); }
  const std::vector<Point> &points() const { return p_; }
  // The curve on span i (from point i to point i + 1, cyclically) at t in [0, 1], and dx/dt.
  Point at(int i, double t) const;
  Point tangent(int i, double t) const;
  // Signed area (positive counter-clockwise) and area centroid, exact: on each cubic span the
  // integrands of Green's theorem are polynomials, integrated by 5-point Gauss-Legendre.
  double signedArea() const;
  Point centroid() const;
  // The curve sampled at k points per span, in order.
  std::vector<Point> sample(int perSpan) const;

  // The same shape with its area centroid at the origin, counter-clockwise, and scaled so that
  // its farthest sampled point (256 per span) is at distance 1: the particle's unit outline,
  // which the particle's radius scales (a Catmull-Rom spline is affine-invariant).
  ClosedSpline unitOutline() const;

 private:
  const Point &pt(int i) const { return p_[(i % spans() + spans()) % spans()]; }
  std::vector<Point> p_;
};

// Reads a contour file: one point per line, "x,y" (or separated by spaces), '#' comments and one
// header line (before the first point) allowed. False with a message naming the file and line on error.
bool ReadContourFile(const std::string &path, std::vector<ClosedSpline::Point> &points, std::string &error);

}  // namespace compax
