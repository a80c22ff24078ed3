// A particle mesh as gmsh leaves it (GmshSession::extractCells), before a mesher mirrors it and
// numbers it into a TemplateMesh.
#pragma once

#include <cstdint>
#include <vector>

namespace compax {

struct RawMesh {
  int dim = 2;           // coordinates per node
  int nodesPerCell = 3;  // in gmsh order: 3/6 (triangle), 4/10 (tetrahedron)
  std::vector<double> X;
  std::vector<std::int32_t> cells;

  int numNodes() const { return static_cast<int>(X.size()) / dim; }
  int numCells() const { return static_cast<int>(cells.size()) / nodesPerCell; }
};

}  // namespace compax
