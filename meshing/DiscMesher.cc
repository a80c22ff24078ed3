#include "meshing/DiscMesher.hh"

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "meshing/GmshSession.hh"
#include "meshing/ShapeMeshSteps.hh"
#include "meshing/TriangleAssembly.hh"

namespace compax {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The domain gmsh meshes: the whole disc, the quarter disc (sector between +x and +y,
// mirrored about both axes) or the octant (sector between +x and the diagonal x = y,
// mirrored about the diagonal, then about both axes).
enum class Domain { Disc, Quarter, Octant };

Domain domainOf(const DiscMeshParams &p) {
  if (!p.symmetric) return Domain::Disc;
  return p.diagonal ? Domain::Octant : Domain::Quarter;
}

struct Geometry {
  int surface = -1;
  std::vector<int> arcs;
  double arcAngle = 0.5 * kPi;  // angle spanned by each arc
  int lineOnXAxis = -1;         // y = 0 mirror line (quarter and octant)
  int lineOnYAxis = -1;         // x = 0 mirror line (quarter only)
  int lineOnDiagonal = -1;      // x = y mirror line (octant only)
};

Geometry buildGeometry(double R, Domain domain) {
  namespace geo = gmsh::model::geo;
  Geometry g;
  const int centre = geo::addPoint(0, 0, 0);
  std::vector<int> loop;
  if (domain == Domain::Octant) {
    // Both coordinates of the arc's end are the same double (sqrt is correctly rounded),
    // so the diagonal starts exactly on x = y; cos(pi/4) and sin(pi/4) differ by an ulp.
    const double s = R * std::sqrt(0.5);
    const int a = geo::addPoint(R, 0, 0);
    const int b = geo::addPoint(s, s, 0);
    g.lineOnXAxis = geo::addLine(centre, a);
    g.arcs.push_back(geo::addCircleArc(a, centre, b));
    g.lineOnDiagonal = geo::addLine(b, centre);
    g.arcAngle = 0.25 * kPi;
    loop = {g.lineOnXAxis, g.arcs[0], g.lineOnDiagonal};
  } else if (domain == Domain::Quarter) {
    const int a = geo::addPoint(R, 0, 0);
    const int b = geo::addPoint(0, R, 0);
    g.lineOnXAxis = geo::addLine(centre, a);
    g.arcs.push_back(geo::addCircleArc(a, centre, b));
    g.lineOnYAxis = geo::addLine(b, centre);
    loop = {g.lineOnXAxis, g.arcs[0], g.lineOnYAxis};
  } else {
    // Four quarter arcs: gmsh arcs must be smaller than pi.
    const std::array<int, 4> q = {geo::addPoint(R, 0, 0), geo::addPoint(0, R, 0),
                                  geo::addPoint(-R, 0, 0), geo::addPoint(0, -R, 0)};
    for (int i = 0; i < 4; ++i) g.arcs.push_back(geo::addCircleArc(q[i], centre, q[(i + 1) % 4]));
    loop = g.arcs;
  }
  g.surface = geo::addPlaneSurface({geo::addCurveLoop(loop)});
  geo::synchronize();
  return g;
}

void setSizeField(const DiscMeshParams &p, const Geometry &g) {
  SetBoundarySizeField(g.arcs, g.arcAngle * p.radius, p.h_surface, p.h_interior, DiscMesher::gradingDistance(p));
}

constexpr char kOnArc = 1, kOnXAxis = 2, kOnYAxis = 4, kOnDiagonal = 8;

// Builds the quarter disc from the octant mesh by the reflection x <-> y. Nodes on the
// diagonal (x == y exactly) are their own image and shared by both halves; swapping is
// exact, so straight edge nodes stay exact midpoints and arc nodes stay on the circle.
RawMesh mirrorOctant(const RawMesh &o) {
  RawMesh q;
  q.nodesPerCell = o.nodesPerCell;
  q.X = o.X;
  std::vector<std::int32_t> image(o.numNodes());
  for (int i = 0; i < o.numNodes(); ++i) {
    const double x = o.X[2 * i], y = o.X[2 * i + 1];
    if (x == y) {
      image[i] = i;
    } else {
      image[i] = q.numNodes();
      q.X.push_back(y);
      q.X.push_back(x);
    }
  }
  const int npc = o.nodesPerCell;
  q.cells = o.cells;
  for (int c = 0; c < o.numCells(); ++c) {
    std::int32_t n[6];
    for (int j = 0; j < npc; ++j) n[j] = image[o.cells[npc * c + j]];
    FlipTriangle(n, npc);  // one reflection reverses orientation
    q.cells.insert(q.cells.end(), n, n + npc);
  }
  return q;
}

}  // namespace

std::tuple<double, double, double, double, int, bool, bool, int> DiscMesher::key(const DiscMeshParams &p) {
  return {p.radius, p.h_surface, p.h_interior, gradingDistance(p), p.order, p.symmetric, p.diagonal, p.cut};
}

std::string DiscMesher::invalid(const DiscMeshParams &p) {
  std::string why = GradedSizesProblem(p);
  // The octant is mirrored into the quarter, which the axis mirrors complete.
  if (why.empty() && p.diagonal && !p.symmetric) why = "diagonal symmetry needs symmetric = true";
  // The part kept of a cut disc is made of whole mirrored quarters.
  if (why.empty() && p.cut && !p.symmetric) why = "a disc cut by a symmetry plane needs symmetric = true (-mesh_symmetric)";
  if (why.empty() && (p.cut < 0 || p.cut > 3)) why = "cut must be a mask of bits 0 (x = 0) and 1 (y = 0)";
  return why;
}

// Runs gmsh on the octant (p.symmetric and p.diagonal), the quarter disc (p.symmetric) or
// the whole disc and extracts the used nodes and the triangles.
bool DiscMesher::meshWithGmsh(const DiscMeshParams &p, RawMesh &raw, std::string &error) {
  // gmsh meshes the unit disc: its geometric tolerances are absolute (1e-8 by default)
  // and would break particles measured in metres. Coordinates are scaled back below.
  DiscMeshParams unit = p;
  unit.radius = 1.0;
  unit.h_surface = p.h_surface / p.radius;
  unit.h_interior = p.h_interior / p.radius;
  unit.grading_distance = gradingDistance(p) / p.radius;
  GmshSession session("compax_disc");
  gmsh::option::setNumber("Mesh.Algorithm", 6);  // Frontal-Delaunay
  gmsh::option::setNumber("Mesh.Smoothing", 1);
  gmsh::option::setNumber("Mesh.MeshSizeMax", unit.h_interior);
  const Geometry g = buildGeometry(1.0, domainOf(p));
  setSizeField(unit, g);
  gmsh::model::mesh::generate(2);
  if (p.order == 2) gmsh::model::mesh::setOrder(2);

  std::vector<int> tagToLocal;
  if (!session.extractCells(2, p.order, g.surface, p.radius, raw, tagToLocal, error)) return false;

  std::vector<char> flags(raw.numNodes(), 0);
  for (int arc : g.arcs) session.flagNodes(1, arc, tagToLocal, flags, kOnArc);
  // Tag -1 would select every curve: only the mirror lines of this domain are flagged.
  if (g.lineOnXAxis >= 0) session.flagNodes(1, g.lineOnXAxis, tagToLocal, flags, kOnXAxis);
  if (g.lineOnYAxis >= 0) session.flagNodes(1, g.lineOnYAxis, tagToLocal, flags, kOnYAxis);
  if (g.lineOnDiagonal >= 0) session.flagNodes(1, g.lineOnDiagonal, tagToLocal, flags, kOnDiagonal);
  // Nodes on the mirror lines must lie exactly on them for the mirrored copies to merge
  // bitwise. gmsh's line interpolation already gives exact zeros; snapping makes that a
  // guarantee, and a large offset would reveal a misclassified node.
  if (!SnapToAxes(raw, flags, kOnXAxis, kOnYAxis, p.radius, error)) return false;
  // Same for the diagonal: x == y exactly makes a node its own image under x <-> y. The
  // centre is on the x axis too, where y is already 0: it goes to exactly (0, 0).
  for (int i = 0; i < raw.numNodes(); ++i) {
    if (!(flags[i] & kOnDiagonal)) continue;
    double &x = raw.X[2 * i], &y = raw.X[2 * i + 1];
    if (std::abs(x - y) > 1e-12 * p.radius) {
      error = "node on the diagonal mirror line is off x = y";
      return false;
    }
    x = y = (flags[i] & kOnXAxis) ? 0.0 : 0.5 * (x + y);
  }
  // Straight edges get their edge node at the exact midpoint; only edges on the circle
  // keep gmsh's node on the arc.
  if (p.order == 2) StraightenEdges(raw, flags, kOnArc);
  return true;
}

bool DiscMesher::assemble(RawMesh raw, const DiscMeshParams &p, TemplateMesh &out, std::string &error) {
  if (p.symmetric && p.diagonal) raw = mirrorOctant(raw);
  if (p.symmetric) raw = MirrorQuarter(raw, p.cut);
  if (!AssembleLoop(p.order, std::move(raw), p.radius, out, error)) return false;
  DropFacesOnCuts(out, p.cut);
  return true;
}

}  // namespace compax
