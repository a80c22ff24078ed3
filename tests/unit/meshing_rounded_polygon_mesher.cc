// Unit tests of RoundedPolygon and RoundedPolygonMesher: the geometry against independent
// computations, the meshed area converging to the exact area at the order of the element, the
// boundary nodes on the outline, and bad parameters refused with the parameter named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "meshing/RoundedPolygon.hh"
#include "meshing/RoundedPolygonMesher.hh"
#include "meshing_support.hh"

namespace compax {
namespace {

TemplateMesh BuildOrDie(const RoundedPolygonMeshParams &p)
{
  TemplateMesh m;
  std::string error;
  EXPECT_TRUE(RoundedPolygonMesher::build(p, m, error)) << error;
  return m;
}

// The rounded hexagon of the mixture: R 0.25 mm, corner radius 0.08 mm (arcs 0.084 long).
const RoundedPolygon kHex{6, 0.25, 0.08};

// Shoelace area of a closed polyline.
double PolylineArea(const std::vector<std::array<double, 2>> &pts)
{
  double a = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto &p = pts[i], &q = pts[(i + 1) % pts.size()];
    a += 0.5 * (p[0] * q[1] - p[1] * q[0]);
  }
  return a;
}

}  // namespace

// Requirement: the exact area (Steiner's formula) agrees with an independent computation, the
// shoelace area of the outline sampled at k points per arc, whose error is the arcs' chords:
// n·r²(θ − sin θ)/2 summed over k chords per arc of angle 2π/n, O(1/k²). At k = 4096 that is
// 3e-9 of the area; the tolerance 1e-8 leaves 3x. The limiting cases: r → R is the disc πR², and
// the square of corner r has (2a)² − (4 − π) r² with a its half-width (an independent formula).
TEST(RoundedPolygon, AreaAgreesWithIndependentComputations)
{
  EXPECT_NEAR(PolylineArea(kHex.sample(4096)), kHex.area(), 1e-8 * kHex.area());
  const RoundedPolygon nearDisc{5, 1.0, 1.0 - 1e-12};
  EXPECT_NEAR(nearDisc.area(), M_PI, 1e-10);
  const RoundedPolygon square{4, 1.0, 0.3};
  const double half = (1.0 - 0.3) * std::cos(M_PI / 4) + 0.3;  // apothem
  EXPECT_NEAR(square.area(), 4 * half * half - (4 - M_PI) * 0.3 * 0.3, 1e-14);
}

// Requirement: the support function and the signed distance agree with the sampled outline:
// every sampled point has distance 0 (to 1e-15), and the largest projection of the samples on a
// direction is the reach, to the sagitta of half a sample spacing, r(1 − cos(π/(n k))) = 6.5e-10
// at k = 4096: the tolerance is 1e-9.
TEST(RoundedPolygon, ReachAndDistanceAgreeWithTheOutline)
{
  const auto pts = kHex.sample(4096);
  for (const auto &x : pts) EXPECT_NEAR(kHex.signedDistance(x.data()), 0.0, 1e-15);
  const double centre[2] = {0.0, 0.0};
  EXPECT_NEAR(kHex.signedDistance(centre), -((0.25 - 0.08) * std::cos(M_PI / 6) + 0.08), 1e-15);
  for (int k = 0; k < 36; ++k) {
    const double n[2] = {std::cos(k * M_PI / 18 + 0.1), std::sin(k * M_PI / 18 + 0.1)};
    double best = -1.0;
    for (const auto &x : pts) best = std::max(best, x[0] * n[0] + x[1] * n[1]);
    EXPECT_NEAR(kHex.reach(n), best, 1e-9) << "direction " << k;
  }
}

// Requirement: the meshed area converges to the exact area at the order of the element: P1 at
// rate 2 (the arcs' chords; the sides are exact), P2 at rate 4 (isoparametric arcs; every arc end
// is a mesh node, so no element straddles the kink in curvature). Observed over h_surface =
// r/2 ... r/32; the last halving's rate must be within 0.3 of 2 and 4. A P2 mesh whose arc edge
// nodes sat at chord midpoints would converge at rate 2. Measured: P1 1.47, 1.69, 1.83, 1.91 and
// P2 2.94, 3.39, 3.67, 3.8x (reaching the asymptote from below: the arcs are few elements long).
TEST(RoundedPolygonMesher, AreaConvergesAtTheOrderOfTheElement)
{
  for (int order : {1, 2}) {
    double previous = 0.0, rate = 0.0;
    for (double k : {2.0, 4.0, 8.0, 16.0, 32.0}) {
      const double hs = kHex.corner / k;
      const TemplateMesh m = BuildOrDie(RoundedPolygonMeshParams{6, kHex.radius, kHex.corner, hs, 4 * hs, 0.0, order});
      const double e = std::abs(meshArea(m) - kHex.area()) / kHex.area();
      if (previous > 0.0) rate = std::log2(previous / e);
      std::printf("[ area     ] order %d h_s = r/%-3g relative area error %.3e rate %.2f\n", order, k, e, rate);
      previous = e;
    }
    EXPECT_NEAR(rate, order == 1 ? 2.0 : 4.0, 0.3) << "order " << order;
  }
}

// Requirement: every boundary node lies on the outline (signed distance below 1e-12 of R), for
// P1 and P2, and for a triangle, a square and an octagon as well as the hexagon; the mesh's
// boundary is one loop (AssembleLoop checks it).
TEST(RoundedPolygonMesher, BoundaryNodesLieOnTheOutline)
{
  for (int sides : {3, 4, 6, 8})
    for (int order : {1, 2}) {
      const RoundedPolygon shape{sides, 0.25, 0.05};
      const TemplateMesh m = BuildOrDie(RoundedPolygonMeshParams{sides, 0.25, 0.05, 0.02, 0.06, 0.0, order});
      ASSERT_GT(m.numFaces(), 0);
      for (int f = 0; f < m.numFaces(); ++f)
        for (int j = 0; j < m.nodesPerFace; ++j) {
          const int n = m.faces[m.nodesPerFace * f + j];
          EXPECT_NEAR(shape.signedDistance(&m.X[2 * n]), 0.0, 1e-12 * 0.25)
              << sides << " sides, order " << order << ", node " << n;
        }
    }
}

// Requirement: bad parameters are refused, naming the parameter, before gmsh runs.
TEST(RoundedPolygonMesher, BadParametersAreRefused)
{
  EXPECT_EQ(RoundedPolygonMesher::validate(RoundedPolygonMeshParams{2, 0.25, 0.05, 0.02, 0.06, 0.0, 2}),
            "rounded polygon mesh: a polygon needs at least 3 sides (got 2)");
  EXPECT_EQ(RoundedPolygonMesher::validate(RoundedPolygonMeshParams{6, 0.25, 0.25, 0.02, 0.06, 0.0, 2}),
            "rounded polygon mesh: the corner radius must be positive and below the radius (got corner 0.25, radius "
            "0.25)");
  EXPECT_EQ(RoundedPolygonMesher::validate(RoundedPolygonMeshParams{6, 0.25, 0.0, 0.02, 0.06, 0.0, 2}),
            "rounded polygon mesh: the corner radius must be positive and below the radius (got corner 0, radius "
            "0.25)");
  EXPECT_EQ(RoundedPolygonMesher::validate(RoundedPolygonMeshParams{6, 0.25, 0.05, 0.02, 0.01, 0.0, 2}),
            "rounded polygon mesh: h_interior must be finite and >= h_surface (got h_interior = 0.01, h_surface = "
            "0.02)");
  EXPECT_EQ(RoundedPolygonMesher::validate(RoundedPolygonMeshParams{6, 0.25, 0.05, 0.02, 0.06, 0.0, 2}), "");
}

}  // namespace compax

int main(int argc, char **argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
