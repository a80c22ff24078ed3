// Finite-element mesh of one particle outlined by a closed contour of points (ClosedSpline.hh),
// meshed through a gmsh spline: the third of the irregular shapes (issue 25), and the only one
// that may be concave.
#pragma once

#include <array>
#include <string>
#include <tuple>
#include <vector>

#include "meshing/Mesher.hh"
#include "meshing/RawMesh.hh"
#include "meshing/TemplateMesh.hh"

namespace compax {

// Parameters of one contour mesh: the spline's points in the particle frame (as placed: a
// particle's orientation turns the mesh where it is placed) and the sizes of DiscMeshParams.
struct ContourMeshParams {
  std::vector<std::array<double, 2>> points;
  double h_surface = 0.05;
  double h_interior = 0.2;
  double grading_distance = 0.0;  // <= 0: half the radius of the disc of equal area
  int order = 2;
};

// Meshes the region inside the closed uniform Catmull-Rom spline through the points (validate,
// build, get: Mesher.hh), with the conventions of DiscMesher except symmetry. P2 nodes of boundary
// edges lie on the spline, all other edge nodes are exact midpoints; the boundary loop starts at
// the node of smallest polar angle.
class ContourMesher : public Mesher<ContourMesher, ContourMeshParams> {
 public:
  static double gradingDistance(const ContourMeshParams &p);

 private:
  friend class Mesher<ContourMesher, ContourMeshParams>;
  static constexpr const char *kName = "contour mesh";
  static std::string invalid(const ContourMeshParams &p);
  static std::tuple<std::vector<std::array<double, 2>>, double, double, double, int> key(const ContourMeshParams &p);
  static bool meshWithGmsh(const ContourMeshParams &p, RawMesh &raw, std::string &error);
  static bool assemble(RawMesh raw, const ContourMeshParams &p, TemplateMesh &out, std::string &error);
};

}  // namespace compax
