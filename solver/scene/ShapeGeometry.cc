#include "solver/scene/ShapeGeometry.hh"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "meshing/ClosedSpline.hh"
#include "meshing/RoundedPolygon.hh"

namespace compax {

namespace {

using Point = std::array<double, 2>;

RoundedPolygon PolygonOf(const ParticleDesc &p) { return RoundedPolygon{p.sides, p.radius, p.corner}; }

// A global direction or offset in the particle's frame (turned back by its orientation).
Point ToLocal(const ParticleDesc &p, double x, double y)
{
  const double c = std::cos(p.orientation), s = std::sin(p.orientation);
  return {c * x + s * y, -s * x + c * y};
}

// A contour's outline (particle frame, scaled) sampled k times per span, each point moved by
// inset (relative to the radius) along the inward normal (the unit outline is counter-clockwise).
std::vector<Point> ContourOutline(const ParticleDesc &p, int k, double inset)
{
  const ClosedSpline &s = *p.contour;
  std::vector<Point> out;
  out.reserve((size_t)s.spans() * k);
  for (int i = 0; i < s.spans(); ++i)
    for (int j = 0; j < k; ++j) {
      const Point x = s.at(i, double(j) / k), t = s.tangent(i, double(j) / k);
      const double len = std::hypot(t[0], t[1]);
      out.push_back({p.radius * (x[0] - inset * t[1] / len), p.radius * (x[1] + inset * t[0] / len)});
    }
  return out;
}

// About 720 points of the boundary in the particle's frame, moved inwards by inset of its size.
std::vector<Point> Outline(const ParticleDesc &p, double inset)
{
  std::vector<Point> out;
  if (p.shape == ParticleShape::Contour) return ContourOutline(p, std::max(8, 720 / p.contour->spans()), inset);
  if (p.shape == ParticleShape::Polygon) {
    out = PolygonOf(p).sample(std::max(4, 360 / p.sides));
    for (Point &x : out) x = {(1.0 - inset) * x[0], (1.0 - inset) * x[1]};
    return out;
  }
  const double a = (1.0 - inset) * p.radius, b = a / p.aspect;
  for (int k = 0; k < 720; ++k) {
    const double t = 2 * M_PI * k / 720;
    out.push_back({a * std::cos(t), b * std::sin(t)});
  }
  return out;
}

// Whether X (particle frame) is inside the closed polyline (even-odd rule).
bool InsidePolyline(const std::vector<Point> &poly, const Point &X)
{
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point &a = poly[i], &b = poly[j];
    if ((a[1] > X[1]) != (b[1] > X[1]) && X[0] < a[0] + (X[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])) inside = !inside;
  }
  return inside;
}

// Whether x (global coordinates) is inside contour particle p, whose outline (particle frame,
// ContourOutline(p, 64, 0)) is given: computed once when many points are tested.
bool InsideContour(const ParticleDesc &p, const std::vector<Point> &outline, const double *x)
{
  const Point X = ToLocal(p, x[0] - p.center[0], x[1] - p.center[1]);
  return X[0] * X[0] + X[1] * X[1] < p.radius * p.radius && InsidePolyline(outline, X);
}

}  // namespace

double ParticleDesc::reach(const double *n) const
{
  switch (shape) {
    case ParticleShape::Round: return radius;
    case ParticleShape::Ellipse: {
      const double c = std::cos(orientation), s = std::sin(orientation), b = radius / aspect;
      const double n1 = n[0] * c + n[1] * s, n2 = -n[0] * s + n[1] * c;
      return std::sqrt(radius * radius * n1 * n1 + b * b * n2 * n2);
    }
    case ParticleShape::Polygon: {
      const Point m = ToLocal(*this, n[0], n[1]);
      return PolygonOf(*this).reach(m.data());
    }
    case ParticleShape::Contour: {
      const Point m = ToLocal(*this, n[0], n[1]);
      double best = -radius;
      for (const Point &x : ContourOutline(*this, 64, 0.0)) best = std::max(best, x[0] * m[0] + x[1] * m[1]);
      return best;
    }
  }
  return radius;
}

void ParticleDesc::place(int dim, const double *X, double *x) const
{
  if (dim == 2 && orientation != 0.0) {
    const double c = std::cos(orientation), s = std::sin(orientation);
    x[0] = center[0] + c * X[0] - s * X[1];
    x[1] = center[1] + s * X[0] + c * X[1];
    return;
  }
  for (int d = 0; d < dim; ++d) x[d] = X[d] + center[d];
}

bool ParticleDesc::contains(int dim, const double *x) const
{
  if (round()) {
    double r2 = 0.0;
    for (int d = 0; d < dim; ++d) r2 += (x[d] - center[d]) * (x[d] - center[d]);
    return r2 < radius * radius;
  }
  const Point X = ToLocal(*this, x[0] - center[0], x[1] - center[1]);
  switch (shape) {
    case ParticleShape::Ellipse: {
      const double u = X[0] / radius, v = X[1] / (radius / aspect);
      return u * u + v * v < 1.0;
    }
    case ParticleShape::Polygon: return PolygonOf(*this).signedDistance(X.data()) < 0.0;
    default: return InsideContour(*this, ContourOutline(*this, 64, 0.0), x);
  }
}

double ShapeVolume(int dim, const ParticleDesc &p)
{
  const double r = p.radius;
  if (dim == 3) return 4.0 / 3.0 * M_PI * r * r * r;
  if (p.shape == ParticleShape::Polygon) return PolygonOf(p).area();
  if (p.shape == ParticleShape::Contour) return p.contour->signedArea() * r * r;
  return M_PI * r * r / p.aspect;
}

bool ShapesOverlap(int dim, const ParticleDesc &a, const ParticleDesc &b)
{
  double d2 = 0.0;
  for (int d = 0; d < dim; ++d) d2 += (a.center[d] - b.center[d]) * (a.center[d] - b.center[d]);
  const double rsum = a.radius + b.radius;
  if (std::sqrt(d2) >= rsum * (1.0 - 1e-9)) return false;
  if (a.round() && b.round()) return true;
  // A boundary point of one, moved in by 1e-9 of its size, inside the other.
  for (const auto &[p, q] : {std::pair(&a, &b), std::pair(&b, &a)}) {
    // A contour's outline is sampled once for all the points tested against it.
    const std::vector<Point> outline = q->shape == ParticleShape::Contour ? ContourOutline(*q, 64, 0.0)
                                                                          : std::vector<Point>();
    for (const Point &X : Outline(*p, 1e-9)) {
      double x[2];
      p->place(2, X.data(), x);
      if (q->shape == ParticleShape::Contour ? InsideContour(*q, outline, x) : q->contains(2, x)) return true;
    }
  }
  return false;
}

bool ShapesCloserThan(int dim, const ParticleDesc &a, const ParticleDesc &b, double c)
{
  if (c == 0.0) return ShapesOverlap(dim, a, b);
  if (a.shape == ParticleShape::Contour || b.shape == ParticleShape::Contour) {
    if (ShapesOverlap(dim, a, b)) return true;
    std::vector<Point> pa = Outline(a, 0.0), pb = Outline(b, 0.0);
    for (const auto &[p, pts] : {std::pair(&a, &pa), std::pair(&b, &pb)})
      for (Point &X : *pts) {
        Point x;
        p->place(2, X.data(), x.data());
        X = x;
      }
    for (const Point &x : pa)
      for (const Point &y : pb)
        if (std::hypot(x[0] - y[0], x[1] - y[1]) < c) return true;
    return false;
  }
  ParticleDesc ga = a, gb = b;
  for (ParticleDesc *g : {&ga, &gb}) {
    const double semiMinor = g->radius / g->aspect;
    g->radius += 0.5 * c;
    if (g->ellipse()) g->aspect = g->radius / (semiMinor + 0.5 * c);
    if (g->shape == ParticleShape::Polygon) g->corner += 0.5 * c;
  }
  return ShapesOverlap(dim, ga, gb);
}

}  // namespace compax
