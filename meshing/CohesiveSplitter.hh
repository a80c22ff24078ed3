// Splits a particle mesh at every interior edge, for brittle particles: each triangle gets its own
// copies of its nodes, and each interior edge becomes a link between the two triangles that shared
// it (the place where a cohesive law holds them together until the material cracks there).
//
// Why every edge: a crack may then run along any edge of the mesh, and fragments are whatever
// connected pieces the failed links leave (solver/fracture/CohesiveZone.hh); no remeshing is needed during
// the run. The price is about six copies of each vertex, paid only by brittle particles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "meshing/TemplateMesh.hh"

namespace compax {

struct SplitMesh {
  TemplateMesh mesh;  // triangles with private nodes; faces: the outer boundary, as in the source
  // Per link: cell A, local edge of A, cell B, local edge of B (local edge e joins corners e and
  // (e + 1) % 3; P2: edge node 3 + e). A and B traverse their shared edge in opposite directions.
  std::vector<std::int32_t> links;
  std::vector<std::int32_t> origin;  // per node: the node of the source mesh it copies

  int numLinks() const { return static_cast<int>(links.size()) / 4; }
};

class CohesiveSplitter {
 public:
  // Builds the split mesh of T (2D triangles, P1 or P2). Returns false with a message when T is
  // not a conforming triangle mesh (an edge shared by more than two triangles).
  static bool split(const TemplateMesh &T, SplitMesh &out, std::string &error);
  // Cached: each source mesh (by address: template meshes live for the process) is split once.
  static const SplitMesh &get(const TemplateMesh &T, std::string &error);
};

}  // namespace compax
