#include "meshing/ClosedSpline.hh"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace compax {

namespace {

// 5-point Gauss-Legendre on [0, 1]: exact to degree 9, above the degree 8 of x² y' on a cubic.
constexpr double kGaussX[5] = {0.04691007703066800, 0.2307653449471585, 0.5, 0.7692346550528415,
                               0.9530899229693320};
constexpr double kGaussW[5] = {0.1184634425280945, 0.2393143352496832, 0.2844444444444444, 0.2393143352496832,
                               0.1184634425280945};

// Whether segments ab and cd meet (crossing or touching, collinear overlaps included): segments of
// the sampled curve that are not neighbours must not.
bool Meet(const ClosedSpline::Point &a, const ClosedSpline::Point &b, const ClosedSpline::Point &c,
          const ClosedSpline::Point &d)
{
  auto orient = [](const ClosedSpline::Point &p, const ClosedSpline::Point &q, const ClosedSpline::Point &r) {
    const double o = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    return (o > 0) - (o < 0);
  };
  auto within = [](const ClosedSpline::Point &p, const ClosedSpline::Point &q, const ClosedSpline::Point &r) {
    return std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) && std::min(p[1], q[1]) <= r[1] &&
           r[1] <= std::max(p[1], q[1]);
  };
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) || (o3 == 0 && within(c, d, a)) ||
         (o4 == 0 && within(c, d, b));
}

}  // namespace

ClosedSpline::Point ClosedSpline::at(int i, double t) const
{
  const Point &p0 = pt(i - 1), &p1 = pt(i), &p2 = pt(i + 1), &p3 = pt(i + 2);
  Point r;
  for (int d = 0; d < 2; ++d)
    r[d] = 0.5 * (2.0 * p1[d] + (p2[d] - p0[d]) * t + (2.0 * p0[d] - 5.0 * p1[d] + 4.0 * p2[d] - p3[d]) * t * t +
                  (3.0 * p1[d] - p0[d] - 3.0 * p2[d] + p3[d]) * t * t * t);
  return r;
}

ClosedSpline::Point ClosedSpline::tangent(int i, double t) const
{
  const Point &p0 = pt(i - 1), &p1 = pt(i), &p2 = pt(i + 1), &p3 = pt(i + 2);
  Point r;
  for (int d = 0; d < 2; ++d)
    r[d] = 0.5 * ((p2[d] - p0[d]) + 2.0 * (2.0 * p0[d] - 5.0 * p1[d] + 4.0 * p2[d] - p3[d]) * t +
                  3.0 * (3.0 * p1[d] - p0[d] - 3.0 * p2[d] + p3[d]) * t * t);
  return r;
}

double ClosedSpline::signedArea() const
{
  double a = 0.0;
  for (int i = 0; i < spans(); ++i)
    for (int q = 0; q < 5; ++q) {
      const Point x = at(i, kGaussX[q]), dx = tangent(i, kGaussX[q]);
      a += 0.5 * kGaussW[q] * (x[0] * dx[1] - x[1] * dx[0]);
    }
  return a;
}

ClosedSpline::Point ClosedSpline::centroid() const
{
  // ∫ x dA = ∮ x²/2 dy, ∫ y dA = −∮ y²/2 dx.
  double mx = 0.0, my = 0.0;
  for (int i = 0; i < spans(); ++i)
    for (int q = 0; q < 5; ++q) {
      const Point x = at(i, kGaussX[q]), dx = tangent(i, kGaussX[q]);
      mx += kGaussW[q] * 0.5 * x[0] * x[0] * dx[1];
      my -= kGaussW[q] * 0.5 * x[1] * x[1] * dx[0];
    }
  const double a = signedArea();
  return {mx / a, my / a};
}

std::vector<ClosedSpline::Point> ClosedSpline::sample(int perSpan) const
{
  std::vector<Point> out;
  out.reserve((size_t)spans() * perSpan);
  for (int i = 0; i < spans(); ++i)
    for (int k = 0; k < perSpan; ++k) out.push_back(at(i, double(k) / perSpan));
  return out;
}

std::string ClosedSpline::invalid() const
{
  std::ostringstream msg;
  if (spans() < 3) {
    msg << "a contour needs at least 3 points (got " << spans() << ")";
    return msg.str();
  }
  for (int i = 0; i < spans(); ++i) {
    if (!(std::isfinite(p_[i][0]) && std::isfinite(p_[i][1]))) {
      msg << "point " << i + 1 << " is not finite";
      return msg.str();
    }
    if (p_[i] == pt(i + 1)) {
      msg << "point " << i + 1 << " repeats the next one (do not close the contour by repeating the first point)";
      return msg.str();
    }
  }
  const std::vector<Point> s = sample(32);
  const int n = static_cast<int>(s.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours across the start
      if (Meet(s[i], s[(i + 1) % n], s[j], s[(j + 1) % n])) {
        msg << "the spline through the points crosses itself (near points " << i / 32 + 1 << " and " << j / 32 + 1
            << ")";
        return msg.str();
      }
    }
  if (!(std::abs(signedArea()) > 0)) msg << "the contour encloses no area";
  return msg.str();
}

ClosedSpline ClosedSpline::unitOutline() const
{
  const Point c = centroid();
  std::vector<Point> q = p_;
  if (signedArea() < 0) std::reverse(q.begin(), q.end());
  for (Point &x : q) x = {x[0] - c[0], x[1] - c[1]};
  double far = 0.0;
  for (const Point &x : ClosedSpline(q).sample(256)) far = std::max(far, std::hypot(x[0], x[1]));
  for (Point &x : q) x = {x[0] / far, x[1] / far};
  return ClosedSpline(std::move(q));
}

bool ReadContourFile(const std::string &path, std::vector<ClosedSpline::Point> &points, std::string &error)
{
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot be opened";
    return false;
  }
  points.clear();
  std::string line;
  bool header = false;
  for (int n = 1; std::getline(in, line); ++n) {
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    std::string first;
    if (!(fields >> first)) continue;
    char *end = nullptr;
    const double x = std::strtod(first.c_str(), &end);
    if (*end != '\0') {
      if (points.empty() && !header) {  // a header line, before the first point
        header = true;
        continue;
      }
      error = path + ":" + std::to_string(n) + ": expected two numbers x, y";
      return false;
    }
    double y;
    std::string extra;
    if (!(fields >> y) || (fields >> extra)) {
      error = path + ":" + std::to_string(n) + ": expected two numbers x, y";
      return false;
    }
    points.push_back({x, y});
  }
  if (points.empty()) {
    error = path + ": no points";
    return false;
  }
  return true;
}

}  // namespace compax
