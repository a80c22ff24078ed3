// Unit tests of RectangleMesher: the conventions its header promises (area, boundary nodes
// exactly on the sides, one closed counter-clockwise loop of faces with the body on the left from
// the corner (-a/2, -b/2), positive cells, corners numbered before edge nodes, P2 edge nodes at
// midpoints), the structured grid's exact spacing, determinism, caching and input validation.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "meshing/RectangleMesher.hh"

namespace compax {
namespace {

struct Case {
  int order;
  bool structured;
};

class RectangleMesherTest : public ::testing::TestWithParam<Case> {};

// Requirement: the mesh of the block follows the TemplateMesh conventions.
TEST_P(RectangleMesherTest, Conventions)
{
  const Case k = GetParam();
  // A 1 x 0.5 block (the friction test's) with a size that does not divide the sides evenly in
  // the unstructured case.
  const double a = 1.0, b = 0.5, h = 0.07;
  const RectangleMeshParams p{a, b, h, k.order, k.structured};
  TemplateMesh m;
  std::string err;
  ASSERT_TRUE(RectangleMesher::build(p, m, err)) << err;
  const int npc = k.order == 2 ? 6 : 3, nfn = k.order == 2 ? 3 : 2;
  EXPECT_EQ(m.dim, 2);
  EXPECT_EQ(m.nodesPerCell, npc);
  EXPECT_EQ(m.nodesPerFace, nfn);
  EXPECT_EQ(m.order, k.order);

  // Every node inside the block; corner-triangle areas positive and summing to a·b (straight
  // edges: the polygonal area is the exact one, to round-off).
  for (int n = 0; n < m.numNodes(); ++n) {
    EXPECT_TRUE(std::abs(m.X[2 * n]) <= 0.5 * a && std::abs(m.X[2 * n + 1]) <= 0.5 * b) << "node " << n;
  }
  double area = 0.0;
  for (int c = 0; c < m.numCells(); ++c) {
    const std::int32_t *n = &m.cells[(size_t)c * npc];
    for (int j = 0; j < 3; ++j) EXPECT_LT(n[j], m.numVertices);
    for (int j = 3; j < npc; ++j) {
      EXPECT_GE(n[j], m.numVertices);
      // Edge node j (edge j − 3 from corner j − 3 to the next) at the exact midpoint.
      const int va = n[j - 3], vb = n[(j - 2) % 3];
      EXPECT_TRUE(m.X[2 * n[j]] == 0.5 * (m.X[2 * va] + m.X[2 * vb]) &&
                  m.X[2 * n[j] + 1] == 0.5 * (m.X[2 * va + 1] + m.X[2 * vb + 1]))
          << "cell " << c << " edge node " << j;
    }
    const double ax = m.X[2 * n[1]] - m.X[2 * n[0]], ay = m.X[2 * n[1] + 1] - m.X[2 * n[0] + 1];
    const double bx = m.X[2 * n[2]] - m.X[2 * n[0]], by = m.X[2 * n[2] + 1] - m.X[2 * n[0] + 1];
    const double A = 0.5 * (ax * by - ay * bx);
    EXPECT_GT(A, 0.0) << "cell " << c;
    area += A;
  }
  EXPECT_NEAR(area, a * b, 1e-13);

  // Faces: one closed loop from (-a/2, -b/2); each face starts where the previous one ends; a
  // point just left of the face midpoint is inside the block; both end nodes (and the P2 mid-node)
  // exactly on one side; the sides are visited bottom, right, top, left; their lengths add up.
  ASSERT_GT(m.numFaces(), 0);
  EXPECT_EQ(m.X[2 * m.faces[0]], -0.5 * a);
  EXPECT_EQ(m.X[2 * m.faces[0] + 1], -0.5 * b);
  auto sideOf = [&](int v0, int v1) {
    const double x0 = m.X[2 * v0], y0 = m.X[2 * v0 + 1], x1 = m.X[2 * v1], y1 = m.X[2 * v1 + 1];
    if (y0 == -0.5 * b && y1 == -0.5 * b) return 0;
    if (x0 == 0.5 * a && x1 == 0.5 * a) return 1;
    if (y0 == 0.5 * b && y1 == 0.5 * b) return 2;
    if (x0 == -0.5 * a && x1 == -0.5 * a) return 3;
    return -1;
  };
  double length[4] = {0, 0, 0, 0};
  int count[4] = {0, 0, 0, 0}, lastSide = 0;
  std::set<int> boundaryVertices;
  for (int f = 0; f < m.numFaces(); ++f) {
    const std::int32_t *fn = &m.faces[(size_t)f * nfn];
    const int prevEnd = m.faces[(size_t)((f + m.numFaces() - 1) % m.numFaces()) * nfn + 1];
    EXPECT_EQ(fn[0], prevEnd) << "face " << f;
    const double x0 = m.X[2 * fn[0]], y0 = m.X[2 * fn[0] + 1], x1 = m.X[2 * fn[1]], y1 = m.X[2 * fn[1] + 1];
    const double tx = x1 - x0, ty = y1 - y0, len = std::hypot(tx, ty);
    const double px = 0.5 * (x0 + x1) - 0.1 * ty, py = 0.5 * (y0 + y1) + 0.1 * tx;
    EXPECT_TRUE(std::abs(px) < 0.5 * a && std::abs(py) < 0.5 * b) << "face " << f << " body not on the left";
    const int s = sideOf(fn[0], fn[1]);
    ASSERT_GE(s, 0) << "face " << f << " is not on a side";
    EXPECT_GE(s, lastSide) << "face " << f << ": sides out of counter-clockwise order";
    lastSide = s;
    length[s] += len;
    count[s]++;
    if (k.order == 2) EXPECT_EQ(sideOf(fn[2], fn[2]), s) << "face " << f << " mid-node off its side";
    boundaryVertices.insert(fn[0]);
  }
  EXPECT_EQ((int)boundaryVertices.size(), m.numFaces());
  EXPECT_NEAR(length[0], a, 1e-14);
  EXPECT_NEAR(length[1], b, 1e-14);
  EXPECT_NEAR(length[2], a, 1e-14);
  EXPECT_NEAR(length[3], b, 1e-14);
  const double sides[4] = {a, b, a, b};
  for (int s = 0; s < 4; ++s) {
    if (k.structured) {
      // Exactly round(side/h) equal edges.
      const int nd = (int)std::lround(sides[s] / h);
      EXPECT_EQ(count[s], nd) << "side " << s;
    } else {
      // Uniform size: about side/h edges.
      EXPECT_NEAR(count[s] / (sides[s] / h), 1.0, 0.2) << "side " << s;
    }
  }
  if (k.structured) {
    const int nx = (int)std::lround(a / h), ny = (int)std::lround(b / h);
    EXPECT_EQ(m.numCells(), 2 * nx * ny);
    EXPECT_EQ(m.numVertices, (nx + 1) * (ny + 1));
  }

  // Deterministic: a second build is bitwise identical; the cache hands out one mesh.
  TemplateMesh again;
  ASSERT_TRUE(RectangleMesher::build(p, again, err)) << err;
  EXPECT_EQ(again.X, m.X);
  EXPECT_EQ(again.cells, m.cells);
  EXPECT_EQ(again.faces, m.faces);
  const TemplateMesh &c1 = RectangleMesher::get(p, err);
  EXPECT_TRUE(err.empty()) << err;
  EXPECT_EQ(&c1, &RectangleMesher::get(p, err));
  EXPECT_EQ(c1.X, m.X);
}

INSTANTIATE_TEST_SUITE_P(Rectangle, RectangleMesherTest,
                         ::testing::Values(Case{1, false}, Case{2, false}, Case{1, true}, Case{2, true}),
                         [](const ::testing::TestParamInfo<Case> &i) {
                           return std::string(i.param.structured ? "Structured" : "Uniform") + "P" +
                                  std::to_string(i.param.order);
                         });

// Requirement: a tall thin block (sides not a multiple of h, coordinates not of order 1) meshes
// too, with its sides exact.
TEST(RectangleMesher, ScalesAndAspect)
{
  TemplateMesh m;
  std::string err;
  ASSERT_TRUE(RectangleMesher::build({0.003, 0.02, 0.0011, 2, false}, m, err)) << err;
  double area = 0.0;
  for (int c = 0; c < m.numCells(); ++c) {
    const std::int32_t *n = &m.cells[(size_t)c * 6];
    const double ax = m.X[2 * n[1]] - m.X[2 * n[0]], ay = m.X[2 * n[1] + 1] - m.X[2 * n[0] + 1];
    const double bx = m.X[2 * n[2]] - m.X[2 * n[0]], by = m.X[2 * n[2] + 1] - m.X[2 * n[0] + 1];
    area += 0.5 * (ax * by - ay * bx);
  }
  EXPECT_NEAR(area / (0.003 * 0.02), 1.0, 1e-12);
  EXPECT_EQ(m.X[2 * m.faces[0]], -0.0015);
  EXPECT_EQ(m.X[2 * m.faces[0] + 1], -0.01);
}

// Requirement: invalid parameters are refused with a message naming the parameter.
TEST(RectangleMesher, RejectsInvalidParameters)
{
  TemplateMesh m;
  std::string err;
  EXPECT_FALSE(RectangleMesher::build({-1.0, 0.5, 0.1, 2, false}, m, err));
  EXPECT_NE(err.find("width"), std::string::npos) << err;
  EXPECT_FALSE(RectangleMesher::build({1.0, NAN, 0.1, 2, false}, m, err));
  EXPECT_NE(err.find("height"), std::string::npos) << err;
  EXPECT_FALSE(RectangleMesher::build({1.0, 0.5, 0.0, 2, false}, m, err));
  EXPECT_NE(err.find("h must be"), std::string::npos) << err;
  EXPECT_FALSE(RectangleMesher::build({1.0, 0.5, 0.6, 2, true}, m, err));
  EXPECT_NE(err.find("shorter side"), std::string::npos) << err;
  EXPECT_FALSE(RectangleMesher::build({1.0, 0.5, 0.1, 3, false}, m, err));
  EXPECT_NE(err.find("order"), std::string::npos) << err;
  EXPECT_EQ(m.numCells(), 0);
  EXPECT_EQ(RectangleMesher::get({1.0, 0.5, -1.0, 2, false}, err).numCells(), 0);
  EXPECT_FALSE(err.empty());
}

}  // namespace
}  // namespace compax

int main(int argc, char **argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
