// Mesh of one particle in its own coordinates (centred at the origin), before replication.
#pragma once

#include <cstdint>
#include <vector>

namespace compax {

struct TemplateMesh {
  int dim = 2;            // 2: triangles, 3: tetrahedra
  int order = 1;          // 1: linear, 2: quadratic (isoparametric, curved boundary)
  int nodesPerCell = 3;   // 3/6 (triangle), 4/10 (tetrahedron)
  int nodesPerFace = 2;   // 2/3 (edge), 3/6 (triangle)
  int numVertices = 0;    // nodes [0, numVertices) are element corners; the rest are edge nodes
  std::vector<double> X;  // node coordinates, dim per node
  // Cell connectivity in gmsh order: corners first, then edge nodes. Triangle6: v0 v1 v2 n01 n12 n20.
  // Cells are positively oriented (counter-clockwise in 2D).
  std::vector<std::int32_t> cells;
  // Boundary faces, oriented with the body on the left in 2D: [v0 v1] or [v0 v1 n01].
  std::vector<std::int32_t> faces;

  int numNodes() const { return static_cast<int>(X.size()) / dim; }
  int numCells() const { return static_cast<int>(cells.size()) / nodesPerCell; }
  int numFaces() const { return static_cast<int>(faces.size()) / nodesPerFace; }
};

}  // namespace compax
