#include "meshing/ContourMesher.hh"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "meshing/ClosedSpline.hh"
#include "meshing/GmshSession.hh"
#include "meshing/ShapeMeshSteps.hh"

namespace compax {

namespace {

constexpr char kOnSpline = 1;

// Farthest sampled point of the spline from the origin, and the spline's length (sampled).
void Extent(const ClosedSpline &s, double &far, double &length)
{
  const auto pts = s.sample(64);
  far = length = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto &a = pts[i], &b = pts[(i + 1) % pts.size()];
    far = std::max(far, std::hypot(a[0], a[1]));
    length += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
}

}  // namespace

double ContourMesher::gradingDistance(const ContourMeshParams &p)
{
  if (p.grading_distance > 0) return p.grading_distance;
  return 0.5 * std::sqrt(std::abs(ClosedSpline(p.points).signedArea()) / M_PI);
}

std::tuple<std::vector<std::array<double, 2>>, double, double, double, int> ContourMesher::key(
    const ContourMeshParams &p)
{
  return {p.points, p.h_surface, p.h_interior, gradingDistance(p), p.order};
}

std::string ContourMesher::invalid(const ContourMeshParams &p)
{
  const ClosedSpline spline(p.points);
  std::string why = spline.invalid();
  if (!why.empty()) return why;
  std::ostringstream msg;
  double far, length;
  Extent(spline, far, length);
  if (!(std::isfinite(p.h_surface) && p.h_surface > 0 && p.h_surface <= far))
    msg << "h_surface must be positive and not exceed the contour's radius (got h_surface = " << p.h_surface
        << ", radius " << far << ")";
  else
    msg << InvalidSizes(p.h_surface, p.h_interior, p.grading_distance, p.order, "the default");
  return msg.str();
}

bool ContourMesher::meshWithGmsh(const ContourMeshParams &p, RawMesh &raw, std::string &error)
{
  namespace geo = gmsh::model::geo;
  // gmsh's tolerances are absolute: mesh the contour scaled to unit radius, scale back.
  double far, length;
  Extent(ClosedSpline(p.points), far, length);
  GmshSession session("compax_contour");
  gmsh::option::setNumber("Mesh.Algorithm", 6);  // Frontal-Delaunay
  gmsh::option::setNumber("Mesh.Smoothing", 1);
  gmsh::option::setNumber("Mesh.MeshSizeMax", p.h_interior / far);
  std::vector<int> tags;
  for (const auto &x : p.points) tags.push_back(geo::addPoint(x[0] / far, x[1] / far, 0));
  tags.push_back(tags.front());  // closed: gmsh makes the periodic Catmull-Rom spline
  const int spline = geo::addSpline(tags);
  const int surface = geo::addPlaneSurface({geo::addCurveLoop({spline})});
  geo::synchronize();
  SetBoundarySizeField({spline}, length / far, p.h_surface / far, p.h_interior / far, gradingDistance(p) / far);
  gmsh::model::mesh::generate(2);
  if (p.order == 2) gmsh::model::mesh::setOrder(2);

  std::vector<int> tagToLocal;
  if (!session.extractCells(2, p.order, surface, far, raw, tagToLocal, error)) return false;
  if (p.order == 2) {
    std::vector<char> flags(raw.numNodes(), 0);
    session.flagNodes(1, spline, tagToLocal, flags, kOnSpline);
    StraightenEdges(raw, flags, kOnSpline);
  }
  return true;
}

bool ContourMesher::assemble(RawMesh raw, const ContourMeshParams &p, TemplateMesh &out, std::string &error)
{
  double far, length;
  Extent(ClosedSpline(p.points), far, length);
  return AssembleLoop(p.order, std::move(raw), far, out, error);
}

}  // namespace compax
