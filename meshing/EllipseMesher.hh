// Finite-element mesh of one ellipse (a 2D particle of aspect ratio a/b), built with gmsh: the
// first of the irregular shapes (issue 25).
#pragma once

#include <string>
#include <tuple>

#include "meshing/Mesher.hh"
#include "meshing/RawMesh.hh"
#include "meshing/TemplateMesh.hh"

namespace compax {

// Parameters of one ellipse mesh: semi-axes a >= b along x and y (a particle's orientation is
// applied where it is placed, so one mesh serves every orientation), and the sizes of
// DiscMeshParams, with b in the role of the radius.
struct EllipseMeshParams {
  double a = 1.0, b = 0.5;
  double h_surface = 0.05;
  double h_interior = 0.2;
  double grading_distance = 0.0;  // <= 0: 0.5 b
  int order = 2;
  bool symmetric = true;  // mesh the quarter and mirror it about x = 0 and y = 0
};

// Meshes ellipses centred at the origin (validate, build, get: Mesher.hh), with the conventions of
// DiscMesher: corners first, counter-clockwise cells, the boundary as one loop from (a, 0), P2
// boundary nodes on the ellipse (gmsh places them at the mid parameter of each arc), all other
// edge nodes exact midpoints.
class EllipseMesher : public Mesher<EllipseMesher, EllipseMeshParams> {
 public:
  static double gradingDistance(const EllipseMeshParams &p) { return p.grading_distance > 0 ? p.grading_distance : 0.5 * p.b; }

 private:
  friend class Mesher<EllipseMesher, EllipseMeshParams>;
  static constexpr const char *kName = "ellipse mesh";
  static std::string invalid(const EllipseMeshParams &p);
  static std::tuple<double, double, double, double, double, int, bool> key(const EllipseMeshParams &p);
  static bool meshWithGmsh(const EllipseMeshParams &p, RawMesh &raw, std::string &error);
  static bool assemble(RawMesh raw, const EllipseMeshParams &p, TemplateMesh &out, std::string &error);
};

}  // namespace compax
