// Finite-element mesh of one rounded regular polygon (a 2D particle: RoundedPolygon.hh), built
// with gmsh: the second of the irregular shapes (issue 25).
#pragma once

#include <string>
#include <tuple>

#include "meshing/Mesher.hh"
#include "meshing/RawMesh.hh"
#include "meshing/TemplateMesh.hh"

namespace compax {

// Parameters of one rounded-polygon mesh: the shape (one corner on +x; a particle's orientation
// turns it where it is placed) and the sizes of DiscMeshParams.
struct RoundedPolygonMeshParams {
  int sides = 6;
  double radius = 1.0;  // centre to a corner's apex
  double corner = 0.1;  // corner radius
  double h_surface = 0.05;
  double h_interior = 0.2;
  double grading_distance = 0.0;  // <= 0: half the radius of the disc of equal area
  int order = 2;
};

// Meshes rounded polygons centred at the origin (validate, build, get: Mesher.hh), with the
// conventions of DiscMesher except symmetry: the whole shape is meshed (n-fold symmetry is not
// imposed on the mesh). The boundary is n circular corner arcs and n straight sides; P2 nodes of
// arc edges lie on the arcs, all other edge nodes are exact midpoints.
class RoundedPolygonMesher : public Mesher<RoundedPolygonMesher, RoundedPolygonMeshParams> {
 public:
  static double gradingDistance(const RoundedPolygonMeshParams &p);

 private:
  friend class Mesher<RoundedPolygonMesher, RoundedPolygonMeshParams>;
  static constexpr const char *kName = "rounded polygon mesh";
  static std::string invalid(const RoundedPolygonMeshParams &p);
  static std::tuple<int, double, double, double, double, double, int> key(const RoundedPolygonMeshParams &p);
  static bool meshWithGmsh(const RoundedPolygonMeshParams &p, RawMesh &raw, std::string &error);
  static bool assemble(RawMesh raw, const RoundedPolygonMeshParams &p, TemplateMesh &out, std::string &error);
};

}  // namespace compax
