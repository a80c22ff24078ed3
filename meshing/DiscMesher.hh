// Finite-element mesh of one disc (a 2D particle), built with gmsh.
#pragma once

#include <string>

#include "meshing/TemplateMesh.hh"

namespace compax {

// Parameters of one disc mesh. Aggregate, so DiscMeshParams{R, hs, hi, d, order, sym, diag}
// works.
struct DiscMeshParams {
  double radius = 1.0;
  double h_surface = 0.05;  // element size on the circle
  double h_interior = 0.2;  // element size reached at grading_distance from the circle
  // Distance from the circle over which the size grows linearly from h_surface to
  // h_interior. <= 0 selects the default 0.5 * radius: contact stresses decay over a
  // fraction of the radius, and grading further in only adds cells.
  double grading_distance = 0.0;
  int order = 2;  // 1: 3-node triangles, 2: 6-node isoparametric triangles
  // Mesh a quarter disc and mirror it about x = 0 and y = 0, so that the mesh itself has
  // the symmetry of the particle (a symmetric load then gives a symmetric response).
  bool symmetric = true;
  // With symmetric: mesh the octant 0 <= angle <= 45 degrees and mirror it about x = y
  // first, so that the mesh is also invariant under x <-> y (the 8-fold symmetry of a
  // square packing; equal x and y loads then give bitwise-symmetric responses). Requires
  // symmetric.
  bool diagonal = false;
};

// Meshes discs centred at the origin. gmsh is global state: its use is serialised by one
// process-wide lock (GmshSession, shared with SphereMesher), so the entry points are
// thread-safe. None of them throws (gmsh exceptions become messages) or calls PETSc.
//
// Output conventions (see TemplateMesh):
//  - nodes [0, numVertices) are triangle corners, the rest are P2 edge nodes, each group in
//    order of first use by the cells;
//  - cells in gmsh order (Triangle6: v0 v1 v2 n01 n12 n20), counter-clockwise;
//  - faces are the boundary edges [v0 v1] or [v0 v1 n01], counter-clockwise (body on the
//    left), listed as one closed loop starting at the node (radius, 0);
//  - P2 edge nodes of boundary edges lie on the circle (gmsh places them at the mid
//    parameter of the arc); all other edge nodes are exact midpoints of straight edges.
// The mesh is a deterministic function of the parameters: identical calls return bitwise
// identical meshes, in any process, whatever was meshed before.
class DiscMesher {
 public:
  // Empty string if p is valid, else a message saying which parameter is wrong.
  static std::string validate(const DiscMeshParams &p);

  // Meshes the disc into out. Returns false with a message in error on failure (out is
  // then left empty).
  static bool build(const DiscMeshParams &p, TemplateMesh &out, std::string &error);

  // Cached build: each distinct parameter set (after replacing a default grading distance
  // by its value) is meshed once per process; the reference stays valid for the process
  // lifetime. On failure returns an empty mesh (numCells() == 0) and sets error.
  static const TemplateMesh &get(const DiscMeshParams &p, std::string &error);
  // Same, for callers that have validated p and only need the mesh.
  static const TemplateMesh &get(const DiscMeshParams &p);

  // The grading distance actually used for p.
  static double gradingDistance(const DiscMeshParams &p);
};

}  // namespace compax
