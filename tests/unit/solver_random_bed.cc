// Random beds (-particles_layout random): the radii follow the requested distribution, the
// particles never overlap and keep the clearance, the same seed gives the same bed, and impossible
// requests are refused with one line naming the option.
#include "PetscTestMain.hh"
#include "solver/scene/Deposition.hh"
#include "solver/scene/RandomPacking.hh"

#include <algorithm>
#include <cmath>

using namespace compax;
using namespace compax::test;

namespace {

// The smallest surface gap between two particles of a bed (negative: an overlap), and which.
double SmallestGap(int dim, const std::vector<ParticleDesc> &p, int &a, int &b)
{
  double g = INFINITY;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) {
      double d2 = 0.0;
      for (int d = 0; d < dim; ++d) d2 += (p[i].center[d] - p[j].center[d]) * (p[i].center[d] - p[j].center[d]);
      const double gap = std::sqrt(d2) - p[i].radius - p[j].radius;
      if (gap < g) {
        g = gap;
        a = (int)i;
        b = (int)j;
      }
    }
  return g;
}

}  // namespace

// Requirement: deposition of 200 equal discs leaves no two overlapping (to round-off, 1e-12 of a
// radius) and every disc inside the box.
TEST(RandomBed, DepositionNeverOverlaps)
{
  for (double std : {0.0, 0.05}) {
    RadiusDistribution dist;
    ASSERT_EQ(dist.set(PETSC_COMM_SELF, RadiusDistribution::Kind::Normal, 0.25, std, 0.1, 0.4), 0);
    SplitMix64 rng(1);
    std::vector<double> radii;
    for (int i = 0; i < 200; ++i) radii.push_back(dist.sample(rng));
    std::vector<ParticleDesc> p;
    ASSERT_EQ(DepositDiscs(PETSC_COMM_SELF, {0, 0, 0}, {5, 40, 0}, 0.0, radii, rng, p), 0);
    int a = -1, b = -1;
    EXPECT_GE(SmallestGap(2, p, a, b), -1e-12 * 0.25) << "std " << std << ": discs " << a << " and " << b;
    for (const auto &q : p) {
      EXPECT_GE(q.center[0] - q.radius, -1e-12);
      EXPECT_LE(q.center[0] + q.radius, 5 + 1e-12);
      EXPECT_GE(q.center[1] - q.radius, -1e-12);
    }
  }
}

namespace {

// Kolmogorov–Smirnov: the statistic D of the draws against cdf, and its asymptotic p-value
// (Kolmogorov's series, with Stephens' small-sample correction of the argument).
template <class Cdf>
double KolmogorovSmirnovP(std::vector<double> x, Cdf cdf)
{
  std::sort(x.begin(), x.end());
  const double n = (double)x.size();
  double D = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double F = cdf(x[i]);
    D = std::max({D, (i + 1) / n - F, F - i / n});
  }
  const double lambda = (std::sqrt(n) + 0.12 + 0.11 / std::sqrt(n)) * D;
  double p = 0.0;
  for (int k = 1; k <= 100; ++k) p += 2 * (k % 2 ? 1 : -1) * std::exp(-2.0 * k * k * lambda * lambda);
  return std::min(std::max(p, 0.0), 1.0);
}

std::vector<double> Draws(const RadiusDistribution &dist, int n, std::uint64_t seed)
{
  SplitMix64 rng(seed);
  std::vector<double> r;
  for (int i = 0; i < n; ++i) r.push_back(dist.sample(rng));
  return r;
}

// The normal CDF, written here from erfc (independent of RadiusDistribution's).
double Phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

}  // namespace

// Requirement: 1000 radii drawn from each distribution follow it (Kolmogorov–Smirnov, p > 0.01),
// against CDFs written independently here: uniform on [0.2, 0.3]; normal (0.25, 0.05) truncated to
// [0.18, 0.35]; lognormal with radius mean 0.25 and std 0.05 truncated to ±3σ of ln r. p > 0.01
// fails a correct sampler once in a hundred seeds; the seeds are fixed, so the test is repeatable.
// The same draws against a CDF shifted by 0.005 mm (a tenth of the std) must be rejected
// (p < 0.01): the test has the power to see a sampler that is slightly off.
TEST(RandomBed, RadiiFollowTheDistribution)
{
  using Kind = RadiusDistribution::Kind;
  const double m = 0.25, s = 0.05;
  struct Case {
    Kind kind;
    double lo, hi;
  };
  const double sig = std::sqrt(std::log(1 + s * s / (m * m))), mu = std::log(m) - 0.5 * sig * sig;
  for (const Case &c : {Case{Kind::Uniform, 0.2, 0.3}, Case{Kind::Normal, 0.18, 0.35},
                        Case{Kind::Lognormal, std::exp(mu - 3 * sig), std::exp(mu + 3 * sig)}}) {
    RadiusDistribution dist;
    ASSERT_EQ(dist.set(PETSC_COMM_SELF, c.kind, m, s, c.lo, c.hi), 0);
    const auto F = [&](double r, double shift) {
      r -= shift;
      if (r <= c.lo) return 0.0;
      if (r >= c.hi) return 1.0;
      if (c.kind == Kind::Uniform) return (r - c.lo) / (c.hi - c.lo);
      const auto G = [&](double x) { return c.kind == Kind::Normal ? Phi((x - m) / s) : Phi((std::log(x) - mu) / sig); };
      return (G(r) - G(c.lo)) / (G(c.hi) - G(c.lo));
    };
    const std::vector<double> r = Draws(dist, 1000, 11);
    for (double x : r) {
      ASSERT_GE(x, c.lo);
      ASSERT_LE(x, c.hi);
    }
    EXPECT_GT(KolmogorovSmirnovP(r, [&](double x) { return F(x, 0.0); }), 0.01) << "kind " << (int)c.kind;
    EXPECT_LT(KolmogorovSmirnovP(r, [&](double x) { return F(x, 0.005); }), 0.01) << "kind " << (int)c.kind;
    // And the class's own CDF (used nowhere else) agrees with the independent one.
    for (double x = c.lo; x <= c.hi; x += 0.01) EXPECT_NEAR(dist.cdf(x), F(x, 0.0), 1e-12);
  }
}

// Requirement: a file's radii are drawn with equal weight (each of 4 values about a quarter of
// 4000 draws: binomial std 27, so ±100 is 3.7 std).
TEST(RandomBed, FileRadiiAreDrawnWithEqualWeight)
{
  RadiusDistribution dist;
  ASSERT_EQ(dist.set(PETSC_COMM_SELF, RadiusDistribution::Kind::File, 0, 0, 0, 0, {0.3, 0.1, 0.2, 0.4}), 0);
  int count[4] = {0, 0, 0, 0};
  for (double r : Draws(dist, 4000, 5)) {
    const int k = (int)std::lround(r * 10) - 1;
    ASSERT_TRUE(k >= 0 && k < 4 && std::abs(r - 0.1 * (k + 1)) < 1e-15) << r;
    ++count[k];
  }
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(count[k], 1000, 100) << "radius " << 0.1 * (k + 1);
}

namespace {

PackingRequest Box(int dim, double side, int count, double density, double clearance, std::uint64_t seed)
{
  PackingRequest q;
  q.dim = dim;
  for (int d = 0; d < dim; ++d) q.upper[d] = side;
  q.count = count;
  q.density = density;
  q.clearance = clearance;
  q.seed = seed;
  return q;
}

RadiusDistribution Lognormal()
{
  RadiusDistribution dist;
  dist.set(PETSC_COMM_SELF, RadiusDistribution::Kind::Lognormal, 0.25, 0.05, NAN, NAN);
  return dist;
}

// Every particle keeps the clearance c from every other and from the box's sides, to round-off
// (1e-12 of a radius: deposited discs touch their supports, at gaps of ±1e-16 mm).
void ExpectClear(const PackingRequest &q, const std::vector<ParticleDesc> &p)
{
  const double tol = 1e-12 * 0.25;
  int a = -1, b = -1;
  EXPECT_GE(SmallestGap(q.dim, p, a, b), q.clearance - tol) << "particles " << a << " and " << b;
  for (const auto &x : p)
    for (int d = 0; d < q.dim; ++d) {
      EXPECT_GE(x.center[d] - x.radius - q.lower[d], q.clearance - tol);
      EXPECT_GE(q.upper[d] - x.center[d] - x.radius, q.clearance - tol);
    }
}

double Density(const PackingRequest &q, const std::vector<ParticleDesc> &p)
{
  double v = 0.0;
  for (const auto &x : p) v += q.dim == 2 ? M_PI * x.radius * x.radius : 4.0 / 3.0 * M_PI * std::pow(x.radius, 3);
  return v / q.boxVolume();
}

}  // namespace

// Requirement: random sequential addition keeps the clearance (0.01 mm) between all particles and
// to the box, in 2D (200 discs, density about 0.4) and 3D (60 spheres, about 0.15), and places the
// number asked for.
TEST(RandomBed, SequentialAdditionKeepsTheClearance)
{
  for (int dim : {2, 3}) {
    const PackingRequest q = Box(dim, dim == 2 ? 10.0 : 3.0, dim == 2 ? 200 : 60, 0.0, 0.01, 3);
    std::vector<ParticleDesc> p;
    ASSERT_EQ(RandomPacking(PETSC_COMM_SELF, q, Lognormal(), p), 0);
    ASSERT_EQ((int)p.size(), q.count);
    ExpectClear(q, p);
  }
}

// Requirement: a target density is met to within the last particle's share: the bed is the
// shortest prefix of the draws whose volume is closest to the target, so |φ − target| is at most
// half the volume of the largest particle over the box's.
TEST(RandomBed, DensityTargetIsMetToOneParticle)
{
  for (auto fill : {PackingRequest::Fill::Sequential, PackingRequest::Fill::Deposition}) {
    PackingRequest q = Box(2, 6.0, 0, 0.45, 0.0, 9);
    q.fill = fill;
    std::vector<ParticleDesc> p;
    ASSERT_EQ(RandomPacking(PETSC_COMM_SELF, q, Lognormal(), p), 0);
    double rmax = 0.0;
    for (const auto &x : p) rmax = std::max(rmax, x.radius);
    EXPECT_LE(std::abs(Density(q, p) - 0.45), 0.5 * M_PI * rmax * rmax / q.boxVolume());
    ExpectClear(q, p);
  }
}

// Requirement: the same seed gives the same bed bit for bit, and another seed a different one.
TEST(RandomBed, SeedReproducesTheBed)
{
  for (auto fill : {PackingRequest::Fill::Sequential, PackingRequest::Fill::Deposition}) {
    std::vector<ParticleDesc> a, b, c;
    PackingRequest q = Box(2, 5.0, 40, 0.0, 0.0, 4);
    q.fill = fill;
    ASSERT_EQ(RandomPacking(PETSC_COMM_SELF, q, Lognormal(), a), 0);
    ASSERT_EQ(RandomPacking(PETSC_COMM_SELF, q, Lognormal(), b), 0);
    q.seed = 5;
    ASSERT_EQ(RandomPacking(PETSC_COMM_SELF, q, Lognormal(), c), 0);
    bool same = true, differs = false;
    for (size_t i = 0; i < a.size(); ++i)
      for (int d = 0; d < 2; ++d) {
        same = same && a[i].center[d] == b[i].center[d] && a[i].radius == b[i].radius;
        differs = differs || a[i].center[d] != c[i].center[d];
      }
    EXPECT_TRUE(same);
    EXPECT_TRUE(differs);
  }
}

// Requirement: deposition pours a dense bed. Equal discs dropped and rolled to rest fill the part
// of the box they occupy to about 0.82 (Visscher & Bolsterli 1972 report 0.82 for 2D sequential
// deposition); they must exceed the 0.547 jamming limit of random sequential addition by far.
// Measured here: the solid fraction below the bed's top, excluding its ragged top row.
TEST(RandomBed, DepositionIsDenserThanSequentialAddition)
{
  RadiusDistribution one;
  ASSERT_EQ(one.set(PETSC_COMM_SELF, RadiusDistribution::Kind::Uniform, 0, 0, 0.25, 0.25), 0);
  PackingRequest q = Box(2, 10.0, 400, 0.0, 0.0, 2);
  q.upper[1] = 100.0;
  q.fill = PackingRequest::Fill::Deposition;
  std::vector<ParticleDesc> p;
  ASSERT_EQ(RandomPacking(PETSC_COMM_SELF, q, one, p), 0);
  // Below y = 0.8 × the mean height of the particles' centres × 2: clear of the top row.
  double mean = 0.0;
  for (const auto &x : p) mean += x.center[1] / p.size();
  const double H = 1.6 * mean;
  double solid = 0.0;  // discs wholly below H, plus the parts of those it cuts (circular segments)
  for (const auto &x : p) {
    const double r = x.radius, h = H - x.center[1];
    if (h >= r) solid += M_PI * r * r;
    else if (h > -r) solid += r * r * std::acos(-h / r) + h * std::sqrt(r * r - h * h);
  }
  const double phi = solid / (10.0 * H);
  EXPECT_GT(phi, 0.75) << phi;
  EXPECT_LT(phi, 0.9069) << phi;  // hexagonal close packing, the densest possible
}

namespace {

// Ellipse boundary point k of n (global coordinates), written here from the definition.
std::array<double, 2> EllipsePoint(const ParticleDesc &p, int k, int n)
{
  const double t = 2 * M_PI * k / n, a = p.radius, b = p.radius / p.aspect;
  const double c = std::cos(p.orientation), s = std::sin(p.orientation);
  const double x = a * std::cos(t), y = b * std::sin(t);
  return {p.center[0] + c * x - s * y, p.center[1] + s * x + c * y};
}

bool Inside(const ParticleDesc &p, const std::array<double, 2> &x)
{
  const double c = std::cos(p.orientation), s = std::sin(p.orientation);
  const double dx = x[0] - p.center[0], dy = x[1] - p.center[1];
  const double u = (c * dx + s * dy) / p.radius, v = (-s * dx + c * dy) * p.aspect / p.radius;
  return u * u + v * v < 1.0 - 1e-9;
}

PackingRequest Ellipses(double density, bool random)
{
  PackingRequest q = Box(2, 8.0, 0, density, 0.01, 6);
  q.shapes.kinds = {ParticleShape::Ellipse};
  q.shapes.aspect = 2.0;
  q.shapes.randomOrientation = random;
  if (!random) q.shapes.orientations = {0.3};
  return q;
}

}  // namespace

// Requirement: random sequential addition places ellipses (aspect 2) as themselves: no two
// overlap, checked here with 4000 points on each boundary (ten times the placement's own
// sampling, so a miss of the placement would show), and every boundary point lies inside the
// box less the clearance; with random orientations and with one fixed orientation.
TEST(RandomBed, EllipsesNeverOverlap)
{
  for (bool random : {true, false}) {
    const PackingRequest q = Ellipses(0.3, random);
    std::vector<ParticleDesc> p;
    ASSERT_EQ(RandomPacking(PETSC_COMM_SELF, q, Lognormal(), p), 0);
    ASSERT_GT(p.size(), 100u);
    for (size_t i = 0; i < p.size(); ++i) {
      EXPECT_EQ(p[i].aspect, 2.0);
      if (!random) EXPECT_EQ(p[i].orientation, 0.3);
      for (int k = 0; k < 4000; ++k) {
        const auto x = EllipsePoint(p[i], k, 4000);
        ASSERT_TRUE(x[0] >= 0.01 - 1e-12 && x[0] <= 8 - 0.01 + 1e-12 && x[1] >= 0.01 - 1e-12 &&
                    x[1] <= 8 - 0.01 + 1e-12)
            << "particle " << i;
      }
      for (size_t j = 0; j < i; ++j) {
        if (std::hypot(p[i].center[0] - p[j].center[0], p[i].center[1] - p[j].center[1]) >= p[i].radius + p[j].radius)
          continue;
        for (int k = 0; k < 4000; ++k)
          ASSERT_FALSE(Inside(p[j], EllipsePoint(p[i], k, 4000)) || Inside(p[i], EllipsePoint(p[j], k, 4000)))
              << "ellipses " << i << " and " << j;
      }
    }
  }
}

namespace {

// n points of a rounded polygon's outline (global coordinates), written here from the definition:
// corner arcs of radius r about the vertices of the regular n-gon of circumradius R - r (one on
// the particle's axis), joined by straight sides.
std::vector<std::array<double, 2>> PolygonPoints(const ParticleDesc &p, int perPiece)
{
  std::vector<std::array<double, 2>> out;
  const int n = p.sides;
  const double rp = p.radius - p.corner;
  for (int k = 0; k < n; ++k) {
    const double phi = p.orientation + 2 * M_PI * k / n, next = phi + 2 * M_PI / n;
    const double vx = p.center[0] + rp * std::cos(phi), vy = p.center[1] + rp * std::sin(phi);
    const double wx = p.center[0] + rp * std::cos(next), wy = p.center[1] + rp * std::sin(next);
    for (int j = 0; j < perPiece; ++j) {
      const double a = phi - M_PI / n + (2 * M_PI / n) * j / perPiece;
      out.push_back({vx + p.corner * std::cos(a), vy + p.corner * std::sin(a)});
    }
    const double a = phi + M_PI / n, t0 = p.corner * std::cos(a), t1 = p.corner * std::sin(a);
    for (int j = 0; j < perPiece; ++j) {
      const double t = double(j) / perPiece;
      out.push_back({vx + t * (wx - vx) + t0, vy + t * (wy - vy) + t1});
    }
  }
  return out;
}

// Even-odd test of x against a closed polyline.
bool InsidePolyline(const std::vector<std::array<double, 2>> &poly, const std::array<double, 2> &x)
{
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i][1] > x[1]) != (poly[j][1] > x[1]) &&
        x[0] < poly[i][0] + (x[1] - poly[i][1]) * (poly[j][0] - poly[i][0]) / (poly[j][1] - poly[i][1]))
      in = !in;
  return in;
}

}  // namespace

// Requirement: random sequential addition places rounded hexagons (corner radius 0.05 mm, random
// orientations) as themselves: checked with 200 points per corner arc and per side, written from
// the definition, no point of one lies inside another, and the outlines keep the clearance 0.01 mm
// to the placement's resolution: it tests 60 points per side and arc, between which a grown corner
// (radius r + c/2) can poke by s²/(8(r + c/2)), 8e-5 mm for the longest side drawn (0.35 mm);
// the tolerance is 1e-4 mm (the sampled gap here overestimates the true one by 1e-5 at most);
// every outline point lies inside the box less the clearance; orientations are uniform over the
// hexagon's period, 60 degrees (Kolmogorov-Smirnov, p > 0.01); the density target counts the
// polygons' exact area (Steiner's formula), to one particle.
TEST(RandomBed, RoundedPolygonsNeverOverlap)
{
  PackingRequest q = Box(2, 8.0, 0, 0.3, 0.01, 6);
  q.shapes.kinds = {ParticleShape::Polygon};
  q.shapes.sides = 6;
  q.shapes.corner = 0.05;
  q.shapes.randomOrientation = true;
  std::vector<ParticleDesc> p;
  ASSERT_EQ(RandomPacking(PETSC_COMM_SELF, q, Lognormal(), p), 0);
  ASSERT_GT(p.size(), 100u);
  std::vector<std::vector<std::array<double, 2>>> outline;
  std::vector<double> turn;
  double area = 0.0, largest = 0.0;
  for (const auto &x : p) {
    ASSERT_EQ(x.shape, ParticleShape::Polygon);
    outline.push_back(PolygonPoints(x, 200));
    turn.push_back(x.orientation);
    const double rp = x.radius - x.corner;
    const double a = 3 * std::sqrt(3.0) / 2 * rp * rp + 6 * rp * x.corner + M_PI * x.corner * x.corner;
    area += a, largest = std::max(largest, a);
  }
  for (size_t i = 0; i < p.size(); ++i) {
    for (const auto &x : outline[i])
      ASSERT_TRUE(x[0] >= 0.01 - 1e-12 && x[0] <= 8 - 0.01 + 1e-12 && x[1] >= 0.01 - 1e-12 && x[1] <= 8 - 0.01 + 1e-12)
          << "particle " << i;
    for (size_t j = 0; j < i; ++j) {
      if (std::hypot(p[i].center[0] - p[j].center[0], p[i].center[1] - p[j].center[1]) >=
          p[i].radius + p[j].radius + 0.01)
        continue;
      double gap = 1e300;
      for (const auto &x : outline[i]) {
        ASSERT_FALSE(InsidePolyline(outline[j], x)) << "polygons " << i << " and " << j;
        for (const auto &y : outline[j]) gap = std::min(gap, std::hypot(x[0] - y[0], x[1] - y[1]));
      }
      EXPECT_GT(gap, 0.01 - 1e-4) << "polygons " << i << " and " << j;
    }
  }
  EXPECT_GT(KolmogorovSmirnovP(turn, [](double x) { return std::min(std::max(x / (M_PI / 3), 0.0), 1.0); }), 0.01);
  EXPECT_LE(std::abs(area / 64.0 - 0.3), 0.5 * largest / 64.0);
}

// Requirement: with a palette and -particles_shape_fractions each drawn particle's shape comes
// from the palette at those number fractions (binomial: 300 draws at 0.3 keep the count within
// 4 standard deviations, ±32, of 90), ellipses and polygons in one bed never overlap (each pair
// checked with 2000 points of each outline written here, as in the tests above), and the same
// shape seed gives the same bed.
TEST(RandomBed, ShapeFractionsMixEllipsesAndPolygons)
{
  PackingRequest q = Box(2, 12.0, 300, 0.0, 0.0, 3);
  q.shapes.kinds = {ParticleShape::Ellipse, ParticleShape::Polygon};
  q.shapes.fractions = {0.3, 0.7};
  q.shapes.aspect = 1.5;
  q.shapes.sides = 6;
  q.shapes.corner = 0.04;
  q.shapes.randomOrientation = true;
  std::vector<ParticleDesc> p, again;
  ASSERT_EQ(RandomPacking(PETSC_COMM_SELF, q, Lognormal(), p), 0);
  ASSERT_EQ(RandomPacking(PETSC_COMM_SELF, q, Lognormal(), again), 0);
  ASSERT_EQ(p.size(), 300u);
  int ellipses = 0;
  std::vector<std::vector<std::array<double, 2>>> outline;
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p[i].center, again[i].center);
    EXPECT_EQ(p[i].shape, again[i].shape);
    if (p[i].shape == ParticleShape::Ellipse) {
      ++ellipses;
      std::vector<std::array<double, 2>> e;
      for (int k = 0; k < 2000; ++k) e.push_back(EllipsePoint(p[i], k, 2000));
      outline.push_back(e);
    } else {
      ASSERT_EQ(p[i].shape, ParticleShape::Polygon);
      outline.push_back(PolygonPoints(p[i], 167));
    }
  }
  EXPECT_NEAR(ellipses, 90, 32);
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = 0; j < i; ++j) {
      if (std::hypot(p[i].center[0] - p[j].center[0], p[i].center[1] - p[j].center[1]) >= p[i].radius + p[j].radius)
        continue;
      for (const auto &x : outline[i]) ASSERT_FALSE(InsidePolyline(outline[j], x)) << i << " in " << j;
      for (const auto &x : outline[j]) ASSERT_FALSE(InsidePolyline(outline[i], x)) << j << " in " << i;
    }
}

// Requirement: random orientations are uniform on [0, π) (Kolmogorov–Smirnov, p > 0.01, over the
// bed's particles), and the density target counts the ellipses' own area πab, to one particle.
TEST(RandomBed, EllipseOrientationsAreUniform)
{
  const PackingRequest q = Ellipses(0.3, true);
  std::vector<ParticleDesc> p;
  ASSERT_EQ(RandomPacking(PETSC_COMM_SELF, q, Lognormal(), p), 0);
  std::vector<double> t;
  double area = 0.0, largest = 0.0;
  for (const auto &x : p) {
    t.push_back(x.orientation);
    area += M_PI * x.radius * x.radius / x.aspect;
    largest = std::max(largest, M_PI * x.radius * x.radius / x.aspect);
  }
  EXPECT_GT(KolmogorovSmirnovP(t, [](double x) { return std::min(std::max(x / M_PI, 0.0), 1.0); }), 0.01);
  EXPECT_LE(std::abs(area / 64.0 - 0.3), 0.5 * largest / 64.0);
}
