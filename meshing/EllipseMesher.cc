#include "meshing/EllipseMesher.hh"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "meshing/GmshSession.hh"
#include "meshing/ShapeMeshSteps.hh"

namespace compax {

namespace {

struct Geometry {
  int surface = -1;
  std::vector<int> arcs;
  int lineOnXAxis = -1, lineOnYAxis = -1;  // the quarter's mirror lines
};

// The ellipse x²/a² + y²/b² = 1 (a = 1: gmsh meshes the unit-major ellipse), whole or its quarter
// x, y >= 0. gmsh's elliptic arcs must be shorter than π: the whole is four quarter arcs.
Geometry BuildGeometry(double b, bool quarter)
{
  namespace geo = gmsh::model::geo;
  Geometry g;
  const int centre = geo::addPoint(0, 0, 0);
  const int px = geo::addPoint(1, 0, 0), py = geo::addPoint(0, b, 0);
  std::vector<int> loop;
  if (quarter) {
    g.lineOnXAxis = geo::addLine(centre, px);
    g.arcs.push_back(geo::addEllipseArc(px, centre, px, py));
    g.lineOnYAxis = geo::addLine(py, centre);
    loop = {g.lineOnXAxis, g.arcs[0], g.lineOnYAxis};
  } else {
    const int mx = geo::addPoint(-1, 0, 0), my = geo::addPoint(0, -b, 0);
    const int q[4] = {px, py, mx, my};
    for (int i = 0; i < 4; ++i) g.arcs.push_back(geo::addEllipseArc(q[i], centre, px, q[(i + 1) % 4]));
    loop = g.arcs;
  }
  g.surface = geo::addPlaneSurface({geo::addCurveLoop(loop)});
  geo::synchronize();
  return g;
}

constexpr char kOnArc = 1, kOnXAxis = 2, kOnYAxis = 4;

}  // namespace

std::tuple<double, double, double, double, double, int, bool> EllipseMesher::key(const EllipseMeshParams &p)
{
  return {p.a, p.b, p.h_surface, p.h_interior, gradingDistance(p), p.order, p.symmetric};
}

std::string EllipseMesher::invalid(const EllipseMeshParams &p)
{
  std::ostringstream msg;
  if (!(std::isfinite(p.a) && std::isfinite(p.b) && p.b > 0 && p.a >= p.b))
    msg << "semi-axes must be finite with a >= b > 0 (got a = " << p.a << ", b = " << p.b << ")";
  else if (!(std::isfinite(p.h_surface) && p.h_surface > 0 && p.h_surface <= p.b))
    msg << "h_surface must be positive and not exceed the semi-minor axis (got h_surface = " << p.h_surface
        << ", b = " << p.b << ")";
  else
    msg << InvalidSizes(p.h_surface, p.h_interior, p.grading_distance, p.order, "0.5 * b");
  return msg.str();
}

bool EllipseMesher::meshWithGmsh(const EllipseMeshParams &p, RawMesh &raw, std::string &error)
{
  // gmsh's tolerances are absolute: mesh the ellipse of unit semi-major axis, scale back by a.
  EllipseMeshParams unit = p;
  unit.a = 1.0;
  unit.b = p.b / p.a;
  unit.h_surface = p.h_surface / p.a;
  unit.h_interior = p.h_interior / p.a;
  unit.grading_distance = gradingDistance(p) / p.a;
  GmshSession session("compax_ellipse");
  gmsh::option::setNumber("Mesh.Algorithm", 6);  // Frontal-Delaunay
  gmsh::option::setNumber("Mesh.Smoothing", 1);
  gmsh::option::setNumber("Mesh.MeshSizeMax", unit.h_interior);
  const Geometry g = BuildGeometry(unit.b, p.symmetric);
  // The quarter arc is at most as long as a + b.
  SetBoundarySizeField(g.arcs, 1.0 + unit.b, unit.h_surface, unit.h_interior, unit.grading_distance);
  gmsh::model::mesh::generate(2);
  if (p.order == 2) gmsh::model::mesh::setOrder(2);

  std::vector<int> tagToLocal;
  if (!session.extractCells(2, p.order, g.surface, p.a, raw, tagToLocal, error)) return false;
  std::vector<char> flags(raw.numNodes(), 0);
  for (int arc : g.arcs) session.flagNodes(1, arc, tagToLocal, flags, kOnArc);
  if (g.lineOnXAxis >= 0) session.flagNodes(1, g.lineOnXAxis, tagToLocal, flags, kOnXAxis);
  if (g.lineOnYAxis >= 0) session.flagNodes(1, g.lineOnYAxis, tagToLocal, flags, kOnYAxis);
  if (!SnapToAxes(raw, flags, kOnXAxis, kOnYAxis, p.a, error)) return false;
  // Straight edges get their edge node at the exact midpoint; edges on the ellipse keep gmsh's.
  if (p.order == 2) StraightenEdges(raw, flags, kOnArc);
  return true;
}

bool EllipseMesher::assemble(RawMesh raw, const EllipseMeshParams &p, TemplateMesh &out, std::string &error)
{
  if (p.symmetric) raw = MirrorQuarter(raw);
  return AssembleLoop(p.order, std::move(raw), p.a, out, error);
}

}  // namespace compax
