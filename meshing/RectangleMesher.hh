// Finite-element mesh of a rectangle (a block), built with gmsh: a non-disc particle shape for
// friction and contact verification (a block sliding on a platen, the contact patch test with two
// blocks of non-matching meshes). The result is a TemplateMesh a ParticleDesc can point to
// (ParticleDesc::mesh).
#pragma once

#include <string>
#include <tuple>

#include "meshing/Mesher.hh"
#include "meshing/RawMesh.hh"
#include "meshing/TemplateMesh.hh"

namespace compax {

// Aggregate, so RectangleMeshParams{a, b, h, order, structured} works.
struct RectangleMeshParams {
  double width = 1.0;   // a: extent along x, the block is [-a/2, a/2] x [-b/2, b/2]
  double height = 1.0;  // b: extent along y
  double h = 0.1;       // element size (edges on the boundary and inside)
  int order = 2;        // 1: 3-node triangles, 2: 6-node triangles (straight edges)
  // false: unstructured Frontal-Delaunay triangles of uniform size h. true: a structured grid of
  // nx = max(1, round(a/h)) by ny = max(1, round(b/h)) rectangles, each split into two triangles
  // along alternating diagonals (exact, regular node spacing a/nx, b/ny along the sides).
  bool structured = false;
};

// Meshes rectangles centred at the origin (validate, build, get: Mesher.hh), with the same
// conventions and guarantees as DiscMesher (one process-wide gmsh lock, one thread, no
// exceptions, deterministic output):
//  - nodes [0, numVertices) are triangle corners, the rest are P2 edge nodes, each group in
//    order of first use by the cells;
//  - cells in gmsh order (Triangle6: v0 v1 v2 n01 n12 n20), counter-clockwise;
//  - faces are the boundary edges [v0 v1] or [v0 v1 n01], counter-clockwise (body on the left),
//    listed as one closed loop starting at the corner (-a/2, -b/2): bottom side, right, top, left;
//  - boundary nodes lie exactly on their side (x = ±a/2 or y = ±b/2 bitwise); every P2 edge node
//    is the exact midpoint of its (straight) edge.
class RectangleMesher : public Mesher<RectangleMesher, RectangleMeshParams> {
 private:
  friend class Mesher<RectangleMesher, RectangleMeshParams>;
  static constexpr const char *kName = "rectangle mesh";
  static std::string invalid(const RectangleMeshParams &p);
  static std::tuple<double, double, double, int, bool> key(const RectangleMeshParams &p);
  static bool meshWithGmsh(const RectangleMeshParams &p, RawMesh &raw, std::string &error);
  static bool assemble(RawMesh raw, const RectangleMeshParams &p, TemplateMesh &out, std::string &error);
};

}  // namespace compax
