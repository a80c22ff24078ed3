// The mesher-independent steps that turn gmsh's triangles into a TemplateMesh (DiscMesher,
// AnnulusMesher, RectangleMesher): orientation, the corners-first numbering, and the boundary
// edges. Each mesher then orders the boundary faces into its own documented loops.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "meshing/TemplateMesh.hh"

namespace compax {

// rawX: 2 coordinates per node; rawCells: 3 (order 1) or 6 (order 2, gmsh's Triangle6 order) nodes
// per cell. Orients every cell counter-clockwise (a cell with |area| <= 1e-14 L² is refused),
// numbers corner nodes first and then edge nodes, each in order of first use by the cells, and
// fills out's dim, order, node counts, X and cells. Refuses a node used both as a corner and an
// edge node, and two nodes at the same place (they would split the body). false: error says why.
bool AssembleTriangles(int order, const std::vector<double> &rawX, std::vector<std::int32_t> rawCells,
                       double lengthScale, TemplateMesh &out, std::string &error);

// The boundary edges of m (edges of exactly one cell), each taken from its cell so that it runs
// counter-clockwise with the body on the left: faces holds nodesPerFace nodes per edge
// ([v0 v1] or [v0 v1 n01]); faceFrom[v] is the edge that starts at corner v (-1: none). Refuses an
// edge of more than two cells and a corner where two boundary edges start.
bool BoundaryFaces(const TemplateMesh &m, std::vector<std::int32_t> &faces,
                   std::vector<std::int32_t> &faceFrom, std::string &error);

}  // namespace compax
