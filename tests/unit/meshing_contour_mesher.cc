// Unit tests of ClosedSpline and ContourMesher: the spline is gmsh's (mesh nodes on it), its
// exact area and centroid against independent computations, the meshed area converging to it,
// bad contours refused, and contour files read or refused with the file and line named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "meshing/ClosedSpline.hh"
#include "meshing/ContourMesher.hh"
#include "meshing_support.hh"

namespace compax {
namespace {

// A concave "peanut", r(θ) = ρ(1 + 0.35 cos 2θ) at n points (concave near θ = ±π/2, where
// r² + 2r'² − r r'' < 0), shifted off the origin so that centring is exercised.
std::vector<ClosedSpline::Point> Peanut(int n, double rho = 0.25)
{
  std::vector<ClosedSpline::Point> p;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n, r = rho * (1 + 0.35 * std::cos(2 * t));
    p.push_back({0.1 + r * std::cos(t), -0.05 + r * std::sin(t)});
  }
  return p;
}

TemplateMesh BuildOrDie(const ContourMeshParams &p)
{
  TemplateMesh m;
  std::string error;
  EXPECT_TRUE(ContourMesher::build(p, m, error)) << error;
  return m;
}

// Distance from x to the spline: the nearest of 4000 samples per span, refined by ternary search.
double DistanceToSpline(const ClosedSpline &s, const double *x)
{
  auto d = [&](int i, double t) {
    const auto p = s.at(i, t);
    return std::hypot(p[0] - x[0], p[1] - x[1]);
  };
  double best = 1e300, bt = 0;
  int bi = 0;
  for (int i = 0; i < s.spans(); ++i)
    for (int k = 0; k <= 4000; ++k)
      if (d(i, k / 4000.0) < best) best = d(i, k / 4000.0), bi = i, bt = k / 4000.0;
  double lo = std::max(0.0, bt - 2.5e-4), hi = std::min(1.0, bt + 2.5e-4);
  for (int it = 0; it < 100; ++it) {
    const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
    (d(bi, a) < d(bi, b) ? hi : lo) = d(bi, a) < d(bi, b) ? b : a;
  }
  return std::min(best, d(bi, 0.5 * (lo + hi)));
}

}  // namespace

// Requirement: gmsh meshes the same curve that the scene computes with: every boundary node of a
// P2 mesh of the peanut (corners and edge nodes) lies on ClosedSpline's uniform Catmull-Rom curve
// to 1e-12 of its size (measured 5e-16 on gmsh 4.8). A different spline (a chordal Catmull-Rom, a
// B-spline) misses by 1e-4 or more.
TEST(ContourMesher, BoundaryNodesLieOnTheSpline)
{
  const auto pts = Peanut(9);
  const ClosedSpline s(pts);
  const TemplateMesh m = BuildOrDie(ContourMeshParams{pts, 0.02, 0.06, 0.0, 2});
  double worst = 0.0;
  for (int f = 0; f < m.numFaces(); ++f)
    for (int j = 0; j < m.nodesPerFace; ++j) worst = std::max(worst, DistanceToSpline(s, &m.X[2 * m.faces[m.nodesPerFace * f + j]]));
  std::printf("[ spline   ] farthest boundary node from the spline %.2e mm\n", worst);
  EXPECT_LT(worst, 1e-12 * 0.3);
}

// Requirement: the exact area and centroid (Gauss-Legendre on each cubic span) agree with the
// shoelace area and centroid of the spline sampled 4096 times per span (chord error O(1/k²):
// 1e-9 relative here, so 1e-8 is the tolerance); the unit outline has its centroid at 0 (1e-15)
// and its farthest point at 1, counter-clockwise, from clockwise input.
TEST(ClosedSpline, AreaCentroidAndUnitOutline)
{
  auto pts = Peanut(9);
  const ClosedSpline s(pts);
  const auto sample = s.sample(4096);
  double a = 0, cx = 0, cy = 0;
  for (size_t i = 0; i < sample.size(); ++i) {
    const auto &p = sample[i], &q = sample[(i + 1) % sample.size()];
    const double c = p[0] * q[1] - q[0] * p[1];
    a += 0.5 * c, cx += (p[0] + q[0]) * c / 6, cy += (p[1] + q[1]) * c / 6;
  }
  EXPECT_NEAR(s.signedArea(), a, 1e-8 * a);
  EXPECT_NEAR(s.centroid()[0], cx / a, 1e-8);
  EXPECT_NEAR(s.centroid()[1], cy / a, 1e-8);
  std::reverse(pts.begin(), pts.end());
  const ClosedSpline u = ClosedSpline(pts).unitOutline();
  EXPECT_GT(u.signedArea(), 0.0);
  EXPECT_NEAR(u.centroid()[0], 0.0, 1e-15);
  EXPECT_NEAR(u.centroid()[1], 0.0, 1e-15);
  double far = 0;
  for (const auto &p : u.sample(256)) far = std::max(far, std::hypot(p[0], p[1]));
  EXPECT_DOUBLE_EQ(far, 1.0);
}

// Requirement: the meshed area converges to the spline's exact area: P1 at rate 2 (chords); P2
// at rate 3, not 4, because the spline's curvature jumps at its knots, which are not mesh
// nodes: the few elements straddling a knot miss by O(Δκ h³) each, with a sign and size that
// depend on where the knot falls, so single halvings scatter (measured 2.76, 3.96, 2.60). Observed
// over h_surface = 0.04 ... 0.005 mm on the peanut of 9 points; the mean rate over the three
// halvings must be within 0.3 of 2 (P1, measured 2.01) and of 3 (P2, measured 3.10). P2 edge nodes
// left at chord midpoints would give 2.
TEST(ContourMesher, AreaConvergesToTheSplinesArea)
{
  const auto pts = Peanut(9);
  const double exact = ClosedSpline(pts).signedArea();
  for (int order : {1, 2}) {
    double previous = 0.0, rate = 0.0, first = 0.0;
    for (double hs : {0.04, 0.02, 0.01, 0.005}) {
      const TemplateMesh m = BuildOrDie(ContourMeshParams{pts, hs, 4 * hs, 0.0, order});
      const double e = std::abs(meshArea(m) - exact) / exact;
      if (previous > 0.0) rate = std::log2(previous / e);
      std::printf("[ area     ] order %d h_s = %-6g relative area error %.3e rate %.2f\n", order, hs, e, rate);
      if (first == 0.0) first = e;
      previous = e;
    }
    const double meanRate = std::log2(first / previous) / 3.0;
    std::printf("[ area     ] order %d mean rate %.2f\n", order, meanRate);
    EXPECT_NEAR(meanRate, order == 1 ? 2.0 : 3.0, 0.3) << "order " << order;
  }
}

// Requirement: contours that cannot outline a particle are refused with the reason.
TEST(ContourMesher, BadContoursAreRefused)
{
  EXPECT_EQ(ContourMesher::validate(ContourMeshParams{{{0, 0}, {1, 0}}, 0.02, 0.06, 0.0, 2}),
            "contour mesh: a contour needs at least 3 points (got 2)");
  EXPECT_EQ(ContourMesher::validate(ContourMeshParams{{{0, 0}, {1, 0}, {1, 1}, {0, 0}}, 0.02, 0.06, 0.0, 2}),
            "contour mesh: point 4 repeats the next one (do not close the contour by repeating the first point)");
  // A figure of eight.
  EXPECT_EQ(ContourMesher::validate(ContourMeshParams{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, 0.02, 0.06, 0.0, 2}).rfind(
                "contour mesh: the spline through the points crosses itself", 0),
            0u);
  EXPECT_EQ(ContourMesher::validate(ContourMeshParams{Peanut(9), 0.02, 0.06, 0.0, 2}), "");
}

// Requirement: a contour file gives its points (header line and comments skipped); a malformed
// line is refused naming the file and the line.
TEST(ReadContourFile, ReadsPointsAndNamesBadLines)
{
  const std::string path = testing::TempDir() + "contour.csv";
  std::ofstream(path) << "x,y\n0,0\n# a comment\n1, 0\n0.5 0.8\n";
  std::vector<ClosedSpline::Point> pts;
  std::string error;
  ASSERT_TRUE(ReadContourFile(path, pts, error)) << error;
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_EQ(pts[2][0], 0.5);
  EXPECT_EQ(pts[2][1], 0.8);
  std::ofstream(path) << "0,0\n1,0\n1,x\n";
  EXPECT_FALSE(ReadContourFile(path, pts, error));
  EXPECT_EQ(error, path + ":3: expected two numbers x, y");
  EXPECT_FALSE(ReadContourFile(path + ".missing", pts, error));
  EXPECT_EQ(error, path + ".missing: cannot be opened");
}

}  // namespace compax

int main(int argc, char **argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
