// Finite-element mesh of an annulus (a thick-walled ring) or of its first quadrant, built with
// gmsh: a non-disc particle shape for verification problems such as the thick cylinder under
// internal pressure. The result is a TemplateMesh a ParticleDesc can point to (ParticleDesc::mesh).
#pragma once

#include <string>

#include "meshing/TemplateMesh.hh"

namespace compax {

// Aggregate, so AnnulusMeshParams{a, b, h, order, quarter} works.
struct AnnulusMeshParams {
  double inner_radius = 0.5;
  double outer_radius = 1.0;
  double h = 0.05;  // uniform element size (edges on the circles and inside)
  int order = 2;    // 1: 3-node triangles, 2: 6-node isoparametric triangles
  // Mesh only the sector between +x and +y (for symmetry conditions on the two straight edges
  // x = 0 and y = 0) instead of the whole ring.
  bool quarter = false;
};

// Meshes annuli centred at the origin, with the same conventions and guarantees as DiscMesher
// (one process-wide gmsh lock, one thread, no exceptions, deterministic output):
//  - nodes [0, numVertices) are triangle corners, the rest are P2 edge nodes, each group in
//    order of first use by the cells;
//  - cells in gmsh order (Triangle6: v0 v1 v2 n01 n12 n20), counter-clockwise;
//  - faces are the boundary edges [v0 v1] or [v0 v1 n01], oriented with the body on the left
//    (outer circle counter-clockwise, inner circle clockwise). The boundary is one closed loop
//    for the quarter and two for the whole ring; faces are listed loop by loop, each loop
//    starting at its vertex of smallest polar angle in [0, 2 pi) (ties: the smaller radius), the
//    loops in the order of their start vertices' (angle, radius);
//  - P2 edge nodes of edges on the circles lie on the circles; every other edge node is the exact
//    midpoint of a straight edge; nodes on the quarter's straight edges have an exact 0 coordinate.
class AnnulusMesher {
 public:
  // Empty string if p is valid, else a message saying which parameter is wrong.
  static std::string validate(const AnnulusMeshParams &p);

  // Meshes the annulus into out. Returns false with a message in error on failure (out is then
  // left empty).
  static bool build(const AnnulusMeshParams &p, TemplateMesh &out, std::string &error);

  // Cached build: each distinct parameter set is meshed once per process; the reference stays
  // valid for the process lifetime. On failure returns an empty mesh (numCells() == 0) and sets
  // error.
  static const TemplateMesh &get(const AnnulusMeshParams &p, std::string &error);
};

}  // namespace compax
