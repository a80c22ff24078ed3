#include "meshing/RoundedPolygonMesher.hh"

#include <gmsh.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "meshing/GmshSession.hh"
#include "meshing/RoundedPolygon.hh"
#include "meshing/ShapeMeshSteps.hh"

namespace compax {

namespace {

struct Geometry {
  int surface = -1;
  std::vector<int> arcs, sides;
};

// The unit-radius outline: corner arc k about the inner polygon's vertex k, from normal angle
// φ_k − π/n to φ_k + π/n, then the straight side to the next arc.
Geometry BuildGeometry(const RoundedPolygon &shape)
{
  namespace geo = gmsh::model::geo;
  const int n = shape.sides;
  const double half = M_PI / n, r = shape.corner;
  std::vector<int> centre(n), start(n), end(n);
  for (int k = 0; k < n; ++k) {
    const auto v = shape.vertex(k);
    const double phi = 2.0 * M_PI * k / n;
    centre[k] = geo::addPoint(v[0], v[1], 0);
    start[k] = geo::addPoint(v[0] + r * std::cos(phi - half), v[1] + r * std::sin(phi - half), 0);
    end[k] = geo::addPoint(v[0] + r * std::cos(phi + half), v[1] + r * std::sin(phi + half), 0);
  }
  Geometry g;
  std::vector<int> loop;
  for (int k = 0; k < n; ++k) {
    g.arcs.push_back(geo::addCircleArc(start[k], centre[k], end[k]));
    g.sides.push_back(geo::addLine(end[k], start[(k + 1) % n]));
    loop.push_back(g.arcs.back());
    loop.push_back(g.sides.back());
  }
  g.surface = geo::addPlaneSurface({geo::addCurveLoop(loop)});
  geo::synchronize();
  return g;
}

constexpr char kOnArc = 1;

}  // namespace

double RoundedPolygonMesher::gradingDistance(const RoundedPolygonMeshParams &p)
{
  if (p.grading_distance > 0) return p.grading_distance;
  return 0.5 * std::sqrt(RoundedPolygon{p.sides, p.radius, p.corner}.area() / M_PI);
}

std::tuple<int, double, double, double, double, double, int> RoundedPolygonMesher::key(
    const RoundedPolygonMeshParams &p)
{
  return {p.sides, p.radius, p.corner, p.h_surface, p.h_interior, gradingDistance(p), p.order};
}

std::string RoundedPolygonMesher::invalid(const RoundedPolygonMeshParams &p)
{
  std::ostringstream msg;
  const double apothem = (p.radius - p.corner) * std::cos(M_PI / std::max(p.sides, 3)) + p.corner;
  if (p.sides < 3)
    msg << "a polygon needs at least 3 sides (got " << p.sides << ")";
  else if (!(std::isfinite(p.radius) && std::isfinite(p.corner) && p.corner > 0 && p.corner < p.radius))
    msg << "the corner radius must be positive and below the radius (got corner " << p.corner << ", radius "
        << p.radius << ")";
  else if (!(std::isfinite(p.h_surface) && p.h_surface > 0 && p.h_surface <= apothem))
    msg << "h_surface must be positive and not exceed the inscribed radius (got h_surface = " << p.h_surface
        << ", inscribed radius " << apothem << ")";
  else
    msg << InvalidSizes(p.h_surface, p.h_interior, p.grading_distance, p.order, "the default");
  return msg.str();
}

bool RoundedPolygonMesher::meshWithGmsh(const RoundedPolygonMeshParams &p, RawMesh &raw, std::string &error)
{
  // gmsh's tolerances are absolute: mesh the shape of unit radius, scale back by the radius.
  const double R = p.radius;
  const RoundedPolygon unit{p.sides, 1.0, p.corner / R};
  GmshSession session("compax_rounded_polygon");
  gmsh::option::setNumber("Mesh.Algorithm", 6);  // Frontal-Delaunay
  gmsh::option::setNumber("Mesh.Smoothing", 1);
  gmsh::option::setNumber("Mesh.MeshSizeMax", p.h_interior / R);
  const Geometry g = BuildGeometry(unit);
  std::vector<int> curves = g.arcs;
  curves.insert(curves.end(), g.sides.begin(), g.sides.end());
  // The largest curve is a side (2 R' sin(π/n)) or an arc (2π r / n): both below 2.
  SetBoundarySizeField(curves, 2.0, p.h_surface / R, p.h_interior / R, gradingDistance(p) / R);
  gmsh::model::mesh::generate(2);
  if (p.order == 2) gmsh::model::mesh::setOrder(2);

  std::vector<int> tagToLocal;
  if (!session.extractCells(2, p.order, g.surface, R, raw, tagToLocal, error)) return false;
  if (p.order == 2) {
    std::vector<char> flags(raw.numNodes(), 0);
    for (int arc : g.arcs) session.flagNodes(1, arc, tagToLocal, flags, kOnArc);
    StraightenEdges(raw, flags, kOnArc);
  }
  return true;
}

bool RoundedPolygonMesher::assemble(RawMesh raw, const RoundedPolygonMeshParams &p, TemplateMesh &out,
                                    std::string &error)
{
  return AssembleLoop(p.order, std::move(raw), p.radius, out, error);
}

}  // namespace compax
