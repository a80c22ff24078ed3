// Finite-element mesh of one sphere (a 3D particle), built with gmsh.
#pragma once

#include <string>
#include <tuple>

#include "meshing/GradedSizes.hh"
#include "meshing/Mesher.hh"
#include "meshing/RawMesh.hh"
#include "meshing/TemplateMesh.hh"

namespace compax {

// Parameters of one sphere mesh; same meaning as DiscMeshParams.
struct SphereMeshParams {
  double radius = 1.0;
  double h_surface = 0.1;         // element size on the sphere
  double h_interior = 0.3;        // element size reached at grading_distance from the sphere
  double grading_distance = 0.0;  // <= 0 selects 0.5 * radius
  int order = 2;                  // 1: 4-node tetrahedra, 2: 10-node isoparametric tetrahedra
  // Mesh one octant and mirror it about x = 0, y = 0 and z = 0.
  bool symmetric = true;
  // Refinement at the poles (0, 0, ±radius), where platens or neighbours along z touch first:
  // size h_pole within pole_radius of a pole, growing linearly to h_surface over the next
  // pole_radius. h_pole <= 0: no pole refinement.
  double h_pole = 0.0;
  double pole_radius = 0.0;
  // Symmetry planes of the scene through the centre (bit k: x_k = 0), as DiscMeshParams::cut:
  // the octant is not mirrored about them and their faces are dropped. Requires symmetric.
  int cut = 0;
};

// Meshes spheres centred at the origin (validate, build, get: Mesher.hh). Same guarantees as
// DiscMesher (serialised, no exceptions, no PETSc, deterministic, bitwise-exact mirror symmetry).
//
// Output conventions (see TemplateMesh):
//  - nodes [0, numVertices) are tetrahedron corners, the rest are P2 edge nodes;
//  - cells in gmsh order (Tetrahedron10: v0 v1 v2 v3 n01 n12 n20 n03 n23 n13), positively
//    oriented: (v1 - v0) x (v2 - v0) . (v3 - v0) > 0;
//  - faces are the boundary triangles [v0 v1 v2] or [v0 v1 v2 n01 n12 n20], with the
//    outward normal given by the right-hand rule, in order of their cells;
//  - P2 edge nodes of boundary edges lie on the sphere; all others are exact midpoints.
class SphereMesher : public Mesher<SphereMesher, SphereMeshParams> {
 public:
  static double gradingDistance(const SphereMeshParams &p) { return GradingDistance(p); }

 private:
  friend class Mesher<SphereMesher, SphereMeshParams>;
  static constexpr const char *kName = "sphere mesh";
  static std::string invalid(const SphereMeshParams &p);
  // Keyed like DiscMesher, pole refinement values dropped where it is off.
  static std::tuple<double, double, double, double, int, bool, double, double, int> key(const SphereMeshParams &p);
  static bool meshWithGmsh(const SphereMeshParams &p, RawMesh &raw, std::string &error);
  static bool assemble(RawMesh raw, const SphereMeshParams &p, TemplateMesh &out, std::string &error);
};

}  // namespace compax
