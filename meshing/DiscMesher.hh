// Finite-element mesh of one disc (a 2D particle), built with gmsh.
#pragma once

#include <string>
#include <tuple>

#include "meshing/GradedSizes.hh"
#include "meshing/Mesher.hh"
#include "meshing/RawMesh.hh"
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
  // Symmetry planes of the scene through the centre (bit 0: x = 0, bit 1: y = 0): the disc is
  // meshed as its part on their positive side (the quarter not mirrored about them), and the faces
  // on them are dropped (ShapeMeshSteps.hh DropFacesOnCuts). Requires symmetric.
  int cut = 0;
};

// Meshes discs centred at the origin (validate, build, get: Mesher.hh). gmsh is global state:
// its use is serialised by one process-wide lock (GmshSession, shared with the other meshers).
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
// identical meshes, in any process, whatever was meshed before. The cache key is the parameter
// set with a default grading distance replaced by its value.
class DiscMesher : public Mesher<DiscMesher, DiscMeshParams> {
 public:
  // The grading distance actually used for p.
  static double gradingDistance(const DiscMeshParams &p) { return GradingDistance(p); }

 private:
  friend class Mesher<DiscMesher, DiscMeshParams>;
  static constexpr const char *kName = "disc mesh";
  static std::string invalid(const DiscMeshParams &p);
  static std::tuple<double, double, double, double, int, bool, bool, int> key(const DiscMeshParams &p);
  static bool meshWithGmsh(const DiscMeshParams &p, RawMesh &raw, std::string &error);
  static bool assemble(RawMesh raw, const DiscMeshParams &p, TemplateMesh &out, std::string &error);
};

}  // namespace compax
