// Unit tests of EllipseMesher: the meshed area converges to πab at the order of the element, the
// boundary nodes lie on the ellipse, the symmetric mesh is its own mirror image, and bad
// parameters are refused with the parameter named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "meshing/EllipseMesher.hh"
#include "meshing_support.hh"

namespace compax {
namespace {

TemplateMesh BuildOrDie(const EllipseMeshParams &p)
{
  TemplateMesh m;
  std::string error;
  EXPECT_TRUE(EllipseMesher::build(p, m, error)) << error;
  return m;
}

const double kA = 0.375, kB = 0.25;  // aspect ratio 1.5 (the mixture)

double AreaError(int order, double hs)
{
  const TemplateMesh m = BuildOrDie(EllipseMeshParams{kA, kB, hs, 2 * hs, 0.0, order, true});
  return std::abs(meshArea(m) - M_PI * kA * kB) / (M_PI * kA * kB);
}

}  // namespace

// Requirement: the meshed area converges to πab at the order of the element: P1, the inscribed
// polygon, at rate 2 (the chord's sagitta, h²/(8ρ), over a length ∝ h per edge); P2, the
// isoparametric arcs, at rate 4 (a quadratic through three points of a smooth arc misses it by
// O(h⁴) on average, the odd terms cancelling). Observed over h_surface = b/4 ... b/32: the rate of
// the last halving must be within 0.3 of 2 (P1) and of 4 (P2). Measured: 2.00 and 4.00 from the
// second halving on; P2 edge nodes left at the chords' midpoints would give 2.
TEST(EllipseMesher, AreaConvergesAtTheOrderOfTheElement)
{
  for (int order : {1, 2}) {
    double previous = 0.0, rate = 0.0;
    for (double k : {4.0, 8.0, 16.0, 32.0}) {
      const double e = AreaError(order, kB / k);
      if (previous > 0.0) rate = std::log2(previous / e);
      std::printf("[ area     ] order %d h_s = b/%-3g relative area error %.3e rate %.2f\n", order, k, e, rate);
      previous = e;
    }
    if (order == 1) EXPECT_NEAR(rate, 2.0, 0.3);
    else EXPECT_NEAR(rate, 4.0, 0.3);
  }
}

// Requirement: every boundary node, corner or P2 edge node, lies on x²/a² + y²/b² = 1 (to 1e-12).
TEST(EllipseMesher, BoundaryNodesLieOnTheEllipse)
{
  for (int order : {1, 2})
    for (bool sym : {true, false}) {
      const TemplateMesh m = BuildOrDie(EllipseMeshParams{kA, kB, kB / 8, kB / 2, 0.0, order, sym});
      ASSERT_GT(m.numFaces(), 0);
      for (int f = 0; f < m.numFaces(); ++f)
        for (int j = 0; j < m.nodesPerFace; ++j) {
          const int n = m.faces[m.nodesPerFace * f + j];
          const double x = m.X[2 * n] / kA, y = m.X[2 * n + 1] / kB;
          EXPECT_NEAR(x * x + y * y, 1.0, 1e-12) << "order " << order << " symmetric " << sym << " node " << n;
        }
      // The loop starts at (a, 0).
      EXPECT_EQ(m.X[2 * m.faces[0]], kA);
      EXPECT_EQ(m.X[2 * m.faces[0] + 1], 0.0);
    }
}

// Requirement: the symmetric mesh is its own image under x -> -x and y -> -y, bitwise, so an
// ellipse loaded along an axis can respond symmetrically.
TEST(EllipseMesher, SymmetricMeshIsItsMirrorImage)
{
  const TemplateMesh m = BuildOrDie(EllipseMeshParams{kA, kB, kB / 8, kB / 2, 0.0, 2, true});
  std::set<std::pair<double, double>> nodes;
  for (int i = 0; i < m.numNodes(); ++i) nodes.insert({m.X[2 * i], m.X[2 * i + 1]});
  for (const auto &[x, y] : nodes) {
    EXPECT_TRUE(nodes.count({x == 0.0 ? 0.0 : -x, y})) << x << "," << y;
    EXPECT_TRUE(nodes.count({x, y == 0.0 ? 0.0 : -y})) << x << "," << y;
  }
}

// Requirement: bad parameters are refused, naming the parameter, before gmsh runs.
TEST(EllipseMesher, BadParametersAreRefused)
{
  EXPECT_EQ(EllipseMesher::validate(EllipseMeshParams{0.2, 0.3, 0.05, 0.1, 0.0, 2, true}),
            "ellipse mesh: semi-axes must be finite with a >= b > 0 (got a = 0.2, b = 0.3)");
  EXPECT_EQ(EllipseMesher::validate(EllipseMeshParams{0.3, 0.2, 0.25, 0.3, 0.0, 2, true}),
            "ellipse mesh: h_surface must be positive and not exceed the semi-minor axis (got h_surface = 0.25, b = 0.2)");
  EXPECT_EQ(EllipseMesher::validate(EllipseMeshParams{0.3, 0.2, 0.05, 0.1, 0.0, 3, true}),
            "ellipse mesh: order must be 1 or 2 (got 3)");
  EXPECT_EQ(EllipseMesher::validate(EllipseMeshParams{0.3, 0.2, 0.05, 0.1, 0.0, 2, true}), "");
}

}  // namespace compax

int main(int argc, char **argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
