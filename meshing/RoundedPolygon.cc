#include "meshing/RoundedPolygon.hh"

#include <algorithm>
#include <cmath>
#include <limits>

namespace compax {

std::array<double, 2> RoundedPolygon::vertex(int k) const
{
  const double phi = 2.0 * M_PI * k / sides;
  return {innerRadius() * std::cos(phi), innerRadius() * std::sin(phi)};
}

double RoundedPolygon::area() const
{
  const double rp = innerRadius(), n = sides;
  const double polygon = 0.5 * n * rp * rp * std::sin(2.0 * M_PI / n);
  const double perimeter = 2.0 * n * rp * std::sin(M_PI / n);
  return polygon + perimeter * corner + M_PI * corner * corner;
}

double RoundedPolygon::reach(const double *n) const
{
  double best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < sides; ++k) {
    const auto v = vertex(k);
    best = std::max(best, v[0] * n[0] + v[1] * n[1]);
  }
  return best + corner;
}

double RoundedPolygon::signedDistance(const double *x) const
{
  // The inner polygon is convex: inside it, the distance is minus the smallest distance to a
  // side line; outside, the distance to the nearest side segment.
  double inside = std::numeric_limits<double>::infinity(), outside = inside;
  bool isInside = true;
  for (int k = 0; k < sides; ++k) {
    const auto a = vertex(k), b = vertex(k + 1);
    const double ex = b[0] - a[0], ey = b[1] - a[1], len = std::hypot(ex, ey);
    const double side = ((x[0] - a[0]) * ey - (x[1] - a[1]) * ex) / len;  // > 0: outside this side
    if (side > 0) isInside = false;
    inside = std::min(inside, -side);
    const double t = std::clamp(((x[0] - a[0]) * ex + (x[1] - a[1]) * ey) / (len * len), 0.0, 1.0);
    outside = std::min(outside, std::hypot(x[0] - a[0] - t * ex, x[1] - a[1] - t * ey));
  }
  return (isInside ? -inside : outside) - corner;
}

std::vector<std::array<double, 2>> RoundedPolygon::sample(int k) const
{
  std::vector<std::array<double, 2>> out;
  out.reserve(2 * k * sides);
  const double half = M_PI / sides;
  for (int c = 0; c < sides; ++c) {
    const auto v = vertex(c), w = vertex(c + 1);
    const double phi = 2.0 * M_PI * c / sides;
    for (int j = 0; j < k; ++j) {  // the corner arc, normals from phi - π/n to phi + π/n
      const double a = phi - half + 2.0 * half * j / k;
      out.push_back({v[0] + corner * std::cos(a), v[1] + corner * std::sin(a)});
    }
    const double a = phi + half;  // the side, offset by r along its normal
    const double ox = corner * std::cos(a), oy = corner * std::sin(a);
    for (int j = 0; j < k; ++j) {
      const double t = double(j) / k;
      out.push_back({v[0] + t * (w[0] - v[0]) + ox, v[1] + t * (w[1] - v[1]) + oy});
    }
  }
  return out;
}

}  // namespace compax
