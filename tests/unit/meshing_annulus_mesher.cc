// Unit tests of AnnulusMesher: the conventions its header promises (boundary nodes on the circles
// or exactly on the axes, straight edge nodes at midpoints, faces with the body on the left in
// closed loops, positive cells), the area, determinism and input validation.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "meshing/AnnulusMesher.hh"

namespace compax {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Case {
  int order;
  bool quarter;
};

class AnnulusMesherTest : public ::testing::TestWithParam<Case> {};

// Requirement: the mesh of the ring (or its quadrant) follows the TemplateMesh conventions.
TEST_P(AnnulusMesherTest, Conventions)
{
  const Case k = GetParam();
  const double a = 0.5, b = 1.0, h = 1.0 / 16;
  AnnulusMeshParams p{a, b, h, k.order, k.quarter};
  TemplateMesh m;
  std::string err;
  ASSERT_TRUE(AnnulusMesher::build(p, m, err)) << err;
  const int npc = k.order == 2 ? 6 : 3, nfn = k.order == 2 ? 3 : 2;
  EXPECT_EQ(m.nodesPerCell, npc);
  EXPECT_EQ(m.nodesPerFace, nfn);
  EXPECT_EQ(m.order, k.order);
  const double tol = 1e-12;
  auto radius = [&](int n) { return std::hypot(m.X[2 * n], m.X[2 * n + 1]); };

  // Every node inside the ring (and the quadrant); corner-triangle areas positive and summing to
  // the polygonal area, which approaches the exact one.
  double area = 0.0;
  for (int n = 0; n < m.numNodes(); ++n) {
    EXPECT_GE(radius(n), a * (1 - tol));
    EXPECT_LE(radius(n), b * (1 + tol));
    if (k.quarter) EXPECT_TRUE(m.X[2 * n] >= 0.0 && m.X[2 * n + 1] >= 0.0);
  }
  for (int c = 0; c < m.numCells(); ++c) {
    const std::int32_t *n = &m.cells[(size_t)c * npc];
    for (int j = 0; j < 3; ++j) EXPECT_LT(n[j], m.numVertices);
    for (int j = 3; j < npc; ++j) EXPECT_GE(n[j], m.numVertices);
    const double ax = m.X[2 * n[1]] - m.X[2 * n[0]], ay = m.X[2 * n[1] + 1] - m.X[2 * n[0] + 1];
    const double bx = m.X[2 * n[2]] - m.X[2 * n[0]], by = m.X[2 * n[2] + 1] - m.X[2 * n[0] + 1];
    const double A = 0.5 * (ax * by - ay * bx);
    EXPECT_GT(A, 0.0);
    area += A;
  }
  const double exact = (k.quarter ? 0.25 : 1.0) * kPi * (b * b - a * a);
  EXPECT_NEAR(area / exact, 1.0, 5e-3);

  // Faces: each starts where the previous one of its loop ends; a point just left of the face
  // midpoint is inside the body; face nodes lie on a circle or (quarter) exactly on an axis; P2
  // face mid-nodes on a circle for arc faces, at the exact midpoint for straight ones.
  int loops = 0, arcFaces = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const std::int32_t *fn = &m.faces[(size_t)f * nfn];
    const int prevEnd = f > 0 ? m.faces[(size_t)(f - 1) * nfn + 1] : -1;
    if (fn[0] != prevEnd) ++loops;
    const double x0 = m.X[2 * fn[0]], y0 = m.X[2 * fn[0] + 1], x1 = m.X[2 * fn[1]], y1 = m.X[2 * fn[1] + 1];
    const double mx = 0.5 * (x0 + x1), my = 0.5 * (y0 + y1), tx = x1 - x0, ty = y1 - y0;
    const double px = mx - 0.1 * ty, py = my + 0.1 * tx, pr = std::hypot(px, py);
    EXPECT_TRUE(pr > a && pr < b && (!k.quarter || (px > 0 && py > 0))) << "face " << f;
    const bool inner = std::abs(radius(fn[0]) - a) < tol * a && std::abs(radius(fn[1]) - a) < tol * a;
    const bool outer = std::abs(radius(fn[0]) - b) < tol * b && std::abs(radius(fn[1]) - b) < tol * b;
    const bool xAxis = y0 == 0.0 && y1 == 0.0, yAxis = x0 == 0.0 && x1 == 0.0;
    EXPECT_TRUE(inner || outer || (k.quarter && (xAxis || yAxis))) << "face " << f;
    arcFaces += inner || outer;
    if (k.order == 2) {
      const int mid = fn[2];
      if (inner || outer)
        EXPECT_NEAR(radius(mid), inner ? a : b, tol);
      else
        EXPECT_TRUE(m.X[2 * mid] == 0.5 * (x0 + x1) && m.X[2 * mid + 1] == 0.5 * (y0 + y1));
    }
  }
  EXPECT_EQ(loops, k.quarter ? 1 : 2);
  // Uniform size on the circles: about (arc length)/h edges.
  const double arcs = (k.quarter ? 0.5 : 2.0) * kPi * (a + b);
  EXPECT_NEAR(arcFaces / (arcs / h), 1.0, 0.15);
  // Loops start at the vertex of smallest polar angle, inner circle first: (a, 0).
  EXPECT_EQ(m.X[2 * m.faces[0]], a);
  EXPECT_EQ(m.X[2 * m.faces[0] + 1], 0.0);

  // Deterministic: a second build is bitwise identical.
  TemplateMesh again;
  ASSERT_TRUE(AnnulusMesher::build(p, again, err)) << err;
  EXPECT_EQ(again.X, m.X);
  EXPECT_EQ(again.cells, m.cells);
  EXPECT_EQ(again.faces, m.faces);
}

INSTANTIATE_TEST_SUITE_P(Annulus, AnnulusMesherTest,
                         ::testing::Values(Case{1, true}, Case{2, true}, Case{1, false}, Case{2, false}),
                         [](const ::testing::TestParamInfo<Case> &i) {
                           return std::string(i.param.quarter ? "Quarter" : "Ring") + "P" +
                                  std::to_string(i.param.order);
                         });

// Requirement: invalid parameters are refused with a message naming the parameter.
TEST(AnnulusMesher, RejectsInvalidParameters)
{
  TemplateMesh m;
  std::string err;
  EXPECT_FALSE(AnnulusMesher::build({1.0, 0.5, 0.1, 2, true}, m, err));
  EXPECT_NE(err.find("outer_radius"), std::string::npos) << err;
  EXPECT_FALSE(AnnulusMesher::build({0.5, 1.0, 0.6, 2, true}, m, err));
  EXPECT_NE(err.find("h must not exceed"), std::string::npos) << err;
  EXPECT_FALSE(AnnulusMesher::build({0.5, 1.0, 0.1, 3, true}, m, err));
  EXPECT_NE(err.find("order"), std::string::npos) << err;
  EXPECT_EQ(m.numCells(), 0);
  EXPECT_EQ(AnnulusMesher::get({0.5, 1.0, -1.0, 2, true}, err).numCells(), 0);
}

}  // namespace
}  // namespace compax

int main(int argc, char **argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
