// Finite-element mesh of an annulus (a thick-walled ring) or of its first quadrant, built with
// gmsh: a non-disc particle shape for verification problems such as the thick cylinder under
// internal pressure. The result is a TemplateMesh a ParticleDesc can point to (ParticleDesc::mesh).
#pragma once

#include <string>
#include <tuple>

#include "meshing/Mesher.hh"
#include "meshing/RawMesh.hh"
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

// Meshes annuli centred at the origin (validate, build, get: Mesher.hh), with the same conventions
// and guarantees as DiscMesher (one process-wide gmsh lock, one thread, no exceptions,
// deterministic output):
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
class AnnulusMesher : public Mesher<AnnulusMesher, AnnulusMeshParams> {
 private:
  friend class Mesher<AnnulusMesher, AnnulusMeshParams>;
  static constexpr const char *kName = "annulus mesh";
  static std::string invalid(const AnnulusMeshParams &p);
  static std::tuple<double, double, double, int, bool> key(const AnnulusMeshParams &p);
  static bool meshWithGmsh(const AnnulusMeshParams &p, RawMesh &raw, std::string &error);
  static bool assemble(RawMesh raw, const AnnulusMeshParams &p, TemplateMesh &out, std::string &error);
};

}  // namespace compax
