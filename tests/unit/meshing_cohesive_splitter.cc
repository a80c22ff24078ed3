// Unit tests of CohesiveSplitter: a split mesh is the source mesh with private nodes per triangle
// and one link per interior edge, whose two sides are the same edge traversed both ways.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "meshing/CohesiveSplitter.hh"
#include "meshing/DiscMesher.hh"

namespace {

using namespace compax;

class CohesiveSplitterTest : public ::testing::TestWithParam<int> {};

TEST_P(CohesiveSplitterTest, LinksEveryInteriorEdgeOnce)
{
  // Requirement: every interior edge of the source becomes exactly one link, boundary edges none;
  // node copies sit at their source node; each cell keeps its orientation; and the two sides of a
  // link run along the same edge in opposite directions. Counting identities are exact: with nb
  // boundary edges, 3·cells = 2·interior + nb.
  DiscMeshParams p;
  p.radius = 0.25;
  p.h_surface = 0.05;
  p.h_interior = 0.1;
  p.order = GetParam();
  std::string err;
  const TemplateMesh &T = DiscMesher::get(p, err);
  ASSERT_GT(T.numCells(), 0) << err;
  SplitMesh S;
  ASSERT_TRUE(CohesiveSplitter::split(T, S, err)) << err;
  const int nc = T.numCells(), nb = T.numFaces(), nen = T.nodesPerCell;
  EXPECT_EQ(S.mesh.numCells(), nc);
  EXPECT_EQ(S.mesh.numNodes(), nc * nen);
  EXPECT_EQ(S.mesh.numVertices, 3 * nc);
  EXPECT_EQ(S.mesh.numFaces(), nb);
  EXPECT_EQ(2 * S.numLinks() + nb, 3 * nc);
  for (int n = 0; n < S.mesh.numNodes(); ++n)
    for (int d = 0; d < 2; ++d) EXPECT_EQ(S.mesh.X[(size_t)n * 2 + d], T.X[(size_t)S.origin[n] * 2 + d]);
  std::set<int> used;
  for (int c = 0; c < nc; ++c)
    for (int a = 0; a < nen; ++a) {
      const int node = S.mesh.cells[(size_t)c * nen + a];
      EXPECT_TRUE(used.insert(node).second) << "node " << node << " is shared";
      EXPECT_EQ(S.origin[node], T.cells[(size_t)c * nen + a]);
    }
  for (int l = 0; l < S.numLinks(); ++l) {
    const int *L = &S.links[(size_t)l * 4];
    auto corner = [&](int c, int a) { return S.origin[S.mesh.cells[(size_t)c * nen + a]]; };
    EXPECT_EQ(corner(L[0], L[1]), corner(L[2], (L[3] + 1) % 3));
    EXPECT_EQ(corner(L[0], (L[1] + 1) % 3), corner(L[2], L[3]));
    if (nen == 6) EXPECT_EQ(corner(L[0], 3 + L[1]), corner(L[2], 3 + L[3]));
  }
}

INSTANTIATE_TEST_SUITE_P(Orders, CohesiveSplitterTest, ::testing::Values(1, 2));

}  // namespace

int main(int argc, char **argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
